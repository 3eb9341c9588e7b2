#include "sim_side/overlay/time_label.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "sim_side/overlay/text_width.hpp"

namespace helio {

std::string time_label_text(double time) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "T = %.2f", time);
  std::string s = buf;
  if (s == "T = -0.00") s = "T = 0.00";
  return s;
}

void append_time_label(proto::DisplayList& out, const CanvasLayout& layout, double time) {
  const AnnotationStyle& s = layout.style;
  const PixelRect& r = layout.region;
  const std::string text = time_label_text(time);
  const float band = layout.time_band_y1 - static_cast<float>(r.y);
  // The label font, unless the band (small frames) or half the region's width is too narrow:
  // digits and capitals are at most 0.76 em tall in DejaVu Sans.
  const float by_height = 0.8f * band / 0.76f;
  const float by_width = 0.5f * static_cast<float>(r.width) / static_cast<float>(text_width_em(text));
  const float size = std::min({s.label_font_px, by_height, by_width});
  const float x = static_cast<float>(r.right()) - 0.8f * s.tick_font_px;
  const float y = static_cast<float>(r.y) + band / 2;
  // The band lies over the data: a backing of the background keeps the ink readable on a
  // field as light as the ink (as axis labels over a disk do).
  const float w = static_cast<float>(text_width_em(text)) * size, pad = 0.25f * size;
  // In place (as preview.cpp's seed dots): pushed as a temporary variant, a FilledRect drew
  // GCC 12 maybe-uninitialized warnings about the variant's other members.
  out.items.emplace_back(std::in_place_type<proto::FilledRect>, x - w - pad, y - 0.55f * size, x + pad,
                         y + 0.55f * size, s.backing);
  out.items.push_back(proto::Text{text, x, y, size, 0, proto::Anchor::right, s.ink});
}

}  // namespace helio
