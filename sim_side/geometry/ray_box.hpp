#pragma once
// Ray against axis-aligned box (slab method), and the global sampling rule built on it.
//
// Global sampling: every rank marches the same ray at t_k = k * ds and takes the k with t_k in
// its own half-open [t_enter, t_exit). That gives each sample to exactly one rank only if
// neighbours compute bit-identical t at their shared face, so the slab times are
// t = (face - origin) / direction with an IEEE division (correctly rounded, also in OpenCL C
// for double) from the face coordinate itself: the same inputs give the same bits on every
// rank, and t is monotone in the face coordinate, so boxes that tile space give intervals
// that tile the ray.
//
// Conventions that keep that partition exact:
//  - an interval is half-open [t_enter, t_exit); t_enter is clamped to 0 (nothing behind the
//    ray origin is taken), so a box with t_exit <= t_enter is missed;
//  - a direction component of exactly 0 gives no time bound on that axis, and the ray is in
//    the slab when lo <= origin < hi (half-open like the intervals), so of two boxes sharing a
//    face, exactly one owns a ray lying in that face.
#include <cstdint>

#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio {

struct Ray {
  Vec3 origin{0.0, 0.0, 0.0};
  Vec3 dir{0.0, 0.0, 1.0};  // unit length for cameras; the slab test does not need it
};

struct RaySpan {
  bool hit = false;
  double t_enter = 0.0;  // >= 0
  double t_exit = 0.0;   // > t_enter when hit
};

RaySpan intersect_ray_box(const Ray& ray, const Box& box);

// Sample indices k in [k_begin, k_end) with t_enter <= k * ds < t_exit, decided by evaluating
// k * ds itself (no rounding of t / ds can move a sample to the wrong rank). ds > 0.
struct SampleRange {
  std::int64_t k_begin = 0;
  std::int64_t k_end = 0;
};
SampleRange sample_range(const RaySpan& span, double ds);

}  // namespace helio
