#pragma once
// How field lines are coloured, in every mode: by |field| through the [render.fieldlines]
// colormap (an opaque LUT over [min, max], linear or log), or in one colour (color = [r, g, b]).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim_side/config/config.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

struct LineStyle {
  std::vector<Rgba> lut;   // the line colormap (alpha ignored); unused with mono
  ValueNormalization norm;
  std::optional<std::array<float, 3>> mono;  // one colour for every line
  double half_width = 0.75;                  // 2D: half the line width, pixels
};

// The style from the config and a colour range; half_width = tube_px / 2 (2D line width).
// An unknown colormap (config validation rejects those) sets `error` and draws white.
LineStyle make_line_style(const FieldLinesConfig& config, double color_min, double color_max, int n_lut,
                          std::string* error);

}  // namespace helio
