#pragma once
// Axes of a 2D Cartesian slice: a frame hugging the rendered region from outside, ticks at
// nice 1-2-5 x 10^k world values (nice_ticks.hpp) pointing out of it, tick labels, and the two
// axis names, all in the margins the canvas adds around the region.
//
// Placement (em = the style's tick font size, in pixels):
//  - world x maps to the canvas column region.x + (x - lo0) / (hi0 - lo0) * width, world y to
//    the row region.y + (hi1 - y) / (hi1 - lo1) * height, with [lo, hi] the frame's window
//    (slice_view.hpp), so a tick sits exactly over the world value it names (then snapped to
//    the nearest crisp stroke position, at most half a pixel away; a tick within a line width
//    of the region's edge moves onto the frame line, at most a line width away);
//  - x ticks below the region, labels under them (anchored at their top centre), the x name
//    centred below the labels; y ticks left of the region, labels right-aligned to them, the y
//    name reading upwards left of the widest label;
//  - the tick count is at most `target_ticks` intervals, fewer when neighbouring x labels would
//    touch; y labels shrink when the widest does not fit its margin.
#include "proto/display_list.hpp"
#include "sim_side/overlay/axes_style.hpp"
#include "sim_side/overlay/canvas_layout.hpp"
#include "sim_side/geometry/region.hpp"

namespace helio {

AxesMargins cartesian_axes_margins(const AnnotationStyle& style);

void append_cartesian_axes(proto::DisplayList& out, const CanvasLayout& layout, const Window& window,
                           const AxesSpec& spec);

}  // namespace helio
