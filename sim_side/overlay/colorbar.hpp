#pragma once
// The colorbar as overlay primitives: the scene's LUT as a vertical gradient (min at the
// bottom), a frame, ticks with labels (colorbar_ticks.hpp) and the scene label reading
// upwards beside them, all placed by the canvas layout. Over the data (inside placement) a
// translucent box of the background colour goes underneath so it stays readable.
#include <string>
#include <vector>

#include "proto/display_list.hpp"
#include "sim_side/overlay/canvas_layout.hpp"

namespace helio {

struct ColorbarSpec {
  std::vector<proto::Rgba> lut;  // colours from min to max; drawn opaque (alpha ignored)
  double min = 0, max = 1;
  bool log = false;
  std::vector<double> ticks;  // explicit tick values; empty = automatic
  std::string label;          // the title
  bool nice_ticks = false;    // automatic linear ticks at round 1-2-5 values
};

// Appends the colorbar when layout.colorbar is set. Returns "" or a warning naming what could
// not be drawn (an empty LUT, a range without ticks); the rest is still drawn.
std::string append_colorbar(proto::DisplayList& out, const CanvasLayout& layout, const ColorbarSpec& spec);

}  // namespace helio
