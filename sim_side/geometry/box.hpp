#pragma once
// An axis-aligned box [lo, hi] in world (physical) coordinates. 2D uses axes 0 and 1 only;
// the third axis is then left at [0, 0] and ignored.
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

}  // namespace helio
