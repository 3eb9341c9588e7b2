#pragma once
// Tick values for a linear axis: multiples of a "nice" step s = m * 10^k with m in {1, 2, 5},
// the smallest such step that gives at most `target` intervals across [lo, hi], listed from
// the first multiple >= lo to the last <= hi (with a relative slack of 1e-9 of the span, so an
// end that is a multiple up to rounding is kept). Values within that slack of 0 are exactly 0.
// [0, 10] with target 5 -> step 2: 0, 2, 4, 6, 8, 10; [-1, 1] with target 5 -> step 0.5.
// Empty for a span that is not finite and positive, or target < 1.
#include <vector>

namespace helio {

struct NiceTicks {
  double step = 0.0;
  std::vector<double> values;
};

NiceTicks nice_ticks(double lo, double hi, int target);

}  // namespace helio
