#pragma once
// The axes of a frame, whichever the mode ([render] axes = true): the 2D Cartesian frame and
// ticks (axes_cartesian.hpp), the polar axes of a meridional slice (axes_polar.hpp), or the
// 3D ticks on the box outline (axes_3d.hpp). Dome masters (FrameKind::dome) have none, so the
// PNG stays exactly width x height.
#include "proto/display_list.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/overlay/axes_style.hpp"
#include "sim_side/overlay/canvas_layout.hpp"

namespace helio {

// The room the axes need around the region (all zero without axes and for domes).
AxesMargins frame_axes_margins(const FrameKind& kind, const RenderConfig& render, const AnnotationStyle& style);

// Appends the axes of `frame` (they follow its moving view) when its kind has axes.
void append_frame_axes(proto::DisplayList& out, const CanvasLayout& layout, const FrameSetup& frame,
                       const RenderConfig& render);

}  // namespace helio
