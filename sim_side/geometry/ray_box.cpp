#include "sim_side/geometry/ray_box.hpp"

#include <cmath>
#include <limits>

namespace helio {

RaySpan intersect_ray_box(const Ray& ray, const Box& box) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double o = ray.origin[i], d = ray.dir[i];
    if (d == 0.0) {
      if (!(o >= box.lo[i] && o < box.hi[i])) return RaySpan{};
      continue;
    }
    double ta = (box.lo[i] - o) / d;
    double tb = (box.hi[i] - o) / d;
    if (ta > tb) {
      const double s = ta;
      ta = tb;
      tb = s;
    }
    // Plain comparisons (not fmin/fmax) so the result is the same expression on every rank.
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
  }
  if (!(t1 > t0)) return RaySpan{};
  return RaySpan{true, t0, t1};
}

SampleRange sample_range(const RaySpan& span, double ds) {
  if (!span.hit || !(ds > 0.0)) return SampleRange{};
  // Guesses from the quotient, then corrected against the exact predicate on k * ds.
  auto first_at_or_after = [ds](double t) {
    auto k = static_cast<std::int64_t>(std::ceil(t / ds));
    if (k < 0) k = 0;
    while (k > 0 && static_cast<double>(k - 1) * ds >= t) --k;
    while (static_cast<double>(k) * ds < t) ++k;
    return k;
  };
  SampleRange r;
  r.k_begin = first_at_or_after(span.t_enter);
  r.k_end = std::isfinite(span.t_exit) ? first_at_or_after(span.t_exit) : r.k_begin;
  if (r.k_end < r.k_begin) r.k_end = r.k_begin;
  return r;
}

}  // namespace helio
