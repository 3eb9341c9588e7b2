#include "sim_side/fieldlines/line_style.hpp"

#include <algorithm>

#include "sim_side/color/colormap.hpp"

namespace helio {

LineStyle make_line_style(const FieldLinesConfig& config, double color_min, double color_max, int n_lut,
                          std::string* error) {
  LineStyle style;
  style.half_width = 0.5 * config.tube_px;
  if (config.color) {
    style.mono = std::array<float, 3>{static_cast<float>((*config.color)[0]), static_cast<float>((*config.color)[1]),
                                      static_cast<float>((*config.color)[2])};
    return style;
  }
  const Colormap* map = find_colormap(config.colormap);
  if (!map) {
    if (error) *error = "render.fieldlines.colormap: unknown colormap " + config.colormap;
    style.mono = std::array<float, 3>{1.0f, 1.0f, 1.0f};
    return style;
  }
  style.lut = build_slice_lut(*map, std::max(2, n_lut));
  style.norm = make_normalization(color_min, color_max, config.log);
  return style;
}

}  // namespace helio
