#pragma once
// How far a display list reaches: the box around every item, a text's taken from its width
// estimate (text_width.hpp) and one em of height, turned about its anchor as it is drawn, a
// line's widened by half its width. For sizing the canvas to what the axes draw.
#include "proto/display_list.hpp"
#include "sim_side/overlay/canvas_layout.hpp"

namespace helio {

// Empty list: x0 > x1.
BoxF overlay_extent(const proto::DisplayList& list);

}  // namespace helio
