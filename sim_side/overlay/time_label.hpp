#pragma once
// "T = <time>" in the top-right corner of the render region, centred vertically in the band
// from the region's top to CanvasLayout::time_band_y1 (the colorbar's top, or on a dome
// master with a corner colorbar the disk's edge), in white or black by the background's
// luminance.
#include <string>

#include "proto/display_list.hpp"
#include "sim_side/overlay/canvas_layout.hpp"

namespace helio {

// Two decimals, never "-0.00": 12.345 -> "T = 12.35" (printf rounding).
std::string time_label_text(double time);

void append_time_label(proto::DisplayList& out, const CanvasLayout& layout, double time);

}  // namespace helio
