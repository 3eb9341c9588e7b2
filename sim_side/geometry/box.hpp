#pragma once
// An axis-aligned box [lo, hi] in world (physical) coordinates. 2D uses axes 0 and 1 only;
// the third axis is then left at [0, 0] and ignored.
#include <algorithm>

#include "sim_side/geometry/vec3.hpp"

namespace helio {

struct Box {
  Vec3 lo{0.0, 0.0, 0.0};
  Vec3 hi{0.0, 0.0, 0.0};
  bool operator==(const Box&) const = default;
};

inline Vec3 box_center(const Box& b) { return 0.5 * (b.lo + b.hi); }
inline Vec3 box_size(const Box& b) { return b.hi - b.lo; }
inline double box_diagonal(const Box& b) { return norm(b.hi - b.lo); }
inline Box box_shifted(const Box& b, const Vec3& offset) { return {b.lo + offset, b.hi + offset}; }

// The distance from `eye` to the farthest corner of `b`: the deepest any ray from the eye
// reaches into the box.
inline double farthest_corner(const Box& b, const Vec3& eye) {
  double far = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 q{(c & 1) ? b.hi[0] : b.lo[0], (c & 2) ? b.hi[1] : b.lo[1], (c & 4) ? b.hi[2] : b.lo[2]};
    far = std::max(far, norm(q - eye));
  }
  return far;
}

}  // namespace helio
