#pragma once
// "T = <time>" in the top-right corner of the render region, centred vertically in the band
// between the region's top and the colorbar's top, in white or black by the background's
// luminance.
#include <string>

#include "proto/display_list.hpp"
#include "sim_side/overlay/canvas_layout.hpp"

namespace helio {

// Two decimals, never "-0.00": 12.345 -> "T = 12.35" (printf rounding).
std::string time_label_text(double time);

void append_time_label(proto::DisplayList& out, const CanvasLayout& layout, double time);

}  // namespace helio
