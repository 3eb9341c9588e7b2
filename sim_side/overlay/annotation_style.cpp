#include "sim_side/overlay/annotation_style.hpp"

#include <algorithm>
#include <cmath>

namespace helio {

double relative_luminance(const std::array<double, 3>& rgb) {
  auto linear = [](double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(rgb[0]) + 0.7152 * linear(rgb[1]) + 0.0722 * linear(rgb[2]);
}

proto::Rgba contrasting_ink(const std::array<double, 3>& background) {
  const double l = relative_luminance(background);
  // Contrast ratios (L1 + 0.05) / (L2 + 0.05) against white (L = 1) and black (L = 0).
  const double with_white = 1.05 / (l + 0.05), with_black = (l + 0.05) / 0.05;
  return with_white >= with_black ? proto::Rgba{1, 1, 1, 1} : proto::Rgba{0, 0, 0, 1};
}

AnnotationStyle annotation_style(int region_height, const std::array<double, 3>& background) {
  const double h = std::max(region_height, 1);
  AnnotationStyle s;
  // 2.2% of the height: 22 px labels on a 1024 px frame, 90 px on a 4096 px dome master.
  s.tick_font_px = static_cast<float>(std::max(9.0, 0.022 * h));
  s.label_font_px = 1.2f * s.tick_font_px;
  s.line_px = static_cast<float>(std::max(1.0, std::round(0.002 * h)));
  s.tick_px = 0.45f * s.tick_font_px;
  s.gap_px = 0.3f * s.tick_font_px;
  s.ink = contrasting_ink(background);
  auto channel = [](double c) { return static_cast<float>(std::clamp(c, 0.0, 1.0)); };
  s.backing = {channel(background[0]), channel(background[1]), channel(background[2]), 0.6f};
  return s;
}

}  // namespace helio
