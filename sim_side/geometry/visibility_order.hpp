#pragma once
// Front-to-back visibility order of the ranks' subdomains, from the k-d tree of planes that
// separate them. At every split the eye's side comes first. A ray crosses a plane at most
// once, from the eye's side to the other, so along any ray the boxes it passes through come
// in increasing order: valid for perspective and orthographic views, and for an eye inside
// the domain. 2D slices use boxes with a zero-depth third axis (lo == hi there).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim_side/geometry/box.hpp"

namespace helio {

struct Eye {
  enum class Kind : std::uint8_t { point, direction };
  Kind kind = Kind::point;
  std::array<double, 3> v{};  // point: the eye position; direction: where the view looks

  static Eye perspective(const std::array<double, 3>& position) { return {Kind::point, position}; }
  // The eye sits at infinity behind `view_direction`; rays travel along it.
  static Eye orthographic(const std::array<double, 3>& view_direction) {
    return {Kind::direction, view_direction};
  }
};

struct VisibilityOrder {
  std::vector<std::uint32_t> position;  // position[i]: place of box i, 0 = front
  std::string error;                    // non-empty: the boxes are not usable (position empty)
};

// `boxes` must be separable recursively by axis-aligned planes (any grid decomposition,
// even or uneven, or any k-d tree); overlapping boxes or a layout without such planes
// (e.g. a pinwheel) are reported in `error`. Where the eye lies exactly on a plane, or
// the direction runs parallel to it, the lower side goes first.
VisibilityOrder visibility_order(const std::vector<Box>& boxes, const Eye& eye);

}  // namespace helio
