#include "sim_side/overlay/nice_ticks.hpp"

#include <cmath>

namespace helio {

NiceTicks nice_ticks(double lo, double hi, int target) {
  NiceTicks out;
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span) || target < 1) return out;
  const double raw = span / target;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * decade;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw * (1.0 - 1e-9)) {
      step = m * decade;
      break;
    }
  out.step = step;
  const double slack = 1e-9 * span;
  const double first = std::ceil((lo - slack) / step);
  for (double k = first;; k += 1.0) {
    double v = k * step;
    if (v > hi + slack) break;
    if (std::fabs(v) < slack) v = 0.0;
    out.values.push_back(v);
  }
  return out;
}

}  // namespace helio
