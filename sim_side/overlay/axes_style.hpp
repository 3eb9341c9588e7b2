#pragma once
// What every axes builder shares: the [render] settings they read, the margins they ask the
// canvas for, and small helpers for crisp strokes and tick-label thinning.
#include <array>
#include <string>
#include <vector>

#include "proto/display_list.hpp"
#include "sim_side/overlay/annotation_style.hpp"

namespace helio {

struct AxesSpec {
  std::array<std::string, 3> names{"x", "y", "z"};  // [render] axis_labels
  int target_ticks = 5;                             // [render] axis_ticks: at most this many intervals
};

// Room (pixels) an axes kind needs around the region; fixed for a session, because the canvas
// size is. Derived from the style alone, so it scales with the region's height.
struct AxesMargins {
  int left = 0, right = 0, top = 0, bottom = 0;
};

// A stroke of whole-pixel width w is crisp when its centre sits on a pixel edge (even w) or a
// pixel centre (odd w).
float crisp_coordinate(float v, float width);

// The largest advance width among `labels` at size 1 (em).
double widest_em(const std::vector<std::string>& labels);

// Nice tick values over [lo, hi] and their labels: at most `target` intervals, fewer while
// neighbouring labels (their extent along the axis, pixels: the widest label's width at
// `size_px` when `along_is_width`, else `size_px`) would come closer than `clearance`.
struct Ticks {
  std::vector<double> values;
  std::vector<std::string> labels;
};
Ticks thinned(double lo, double hi, int target, double px_per_unit, double clearance, bool along_is_width,
              double size_px);

// Anchor that puts a label's box on the far side of its reference point along the screen
// direction (dx, dy) (y down): pointing right gives `left`, pointing down gives `top`, and so on.
proto::Anchor anchor_away_from(double dx, double dy);

}  // namespace helio
