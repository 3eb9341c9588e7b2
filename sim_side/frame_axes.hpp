#pragma once
// The axes of a frame, whichever the mode ([render] axes = true): the 2D Cartesian frame and
// ticks (axes_cartesian.hpp), the polar axes of a meridional slice (axes_polar.hpp), or the
// 3D ticks on the box outline (axes_3d.hpp). Dome masters (2D [render.dome] and the 3D dome
// camera) have none, so the PNG stays exactly width x height.
#include <string>

#include "proto/display_list.hpp"
#include "sim_side/axes_style.hpp"
#include "sim_side/canvas_layout.hpp"
#include "sim_side/config.hpp"

namespace helio {

// The room the axes need around the region (all zero without axes and for domes).
AxesMargins frame_axes_margins(const Config& config, const AnnotationStyle& style);

// Appends the axes of the frame at sim time `time` (the moving view moves them). Returns "" or
// a warning naming the key that kept them from being drawn.
std::string append_frame_axes(proto::DisplayList& out, const CanvasLayout& layout, const Config& config,
                              double time);

}  // namespace helio
