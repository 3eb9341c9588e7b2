#pragma once
// Which values the colorbar marks. Linear scenes: five evenly spaced values from min to max,
// unless the scene lists its own; with `nice`, the round 1-2-5 values of nice_ticks() within
// [min, max] (at most 5 intervals; even ticks where fewer than two such values fall inside). Log scenes: the powers of ten within [min, max]; with fewer
// than two of those, the 1-2-5 values, then 1..9 times powers of ten, and as a last resort
// min and max themselves. Explicit ticks outside the range (or <= 0 on a log scale) are
// dropped. Too many decades are thinned to at most six ticks.
#include <string>
#include <vector>

namespace helio {

struct ColorbarTick {
  double value = 0;
  double position = 0;  // 0 at min (the bar's bottom) .. 1 at max (its top)
  std::string label;
};

// Empty when the range is unusable (min >= max, not finite, log with min <= 0).
std::vector<ColorbarTick> colorbar_ticks(double min, double max, bool log,
                                         const std::vector<double>& explicit_ticks = {}, bool nice = false);

}  // namespace helio
