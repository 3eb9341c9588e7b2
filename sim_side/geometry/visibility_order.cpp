#include "sim_side/geometry/visibility_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace helio {
namespace {

struct Split {
  int axis = -1;
  std::size_t left_count = 0;  // boxes [0, left_count) of the lo-sorted group lie below
  double plane = 0;
};

// Orders by lo, then hi, along one axis. Among boxes starting on a plane, those of zero
// thickness there come first, so they can still join the side below it.
struct ByInterval {
  const std::vector<Box>* boxes;
  int axis;
  bool operator()(std::uint32_t a, std::uint32_t b) const {
    const Box &p = (*boxes)[a], &q = (*boxes)[b];
    if (p.lo[axis] != q.lo[axis]) return p.lo[axis] < q.lo[axis];
    return p.hi[axis] < q.hi[axis];
  }
};

// Finds the most balanced axis-aligned plane separating `group` into two non-empty sets
// (every box of one side has hi <= plane, every box of the other lo >= plane). In lo order
// each side is a prefix: a box below the plane has lo < hi <= plane <= lo of any box above
// it. Only planes strictly above the group's lowest lo count, so a zero-depth axis (2D)
// never splits. On success `group` is left sorted along the chosen axis.
Split find_split(const std::vector<Box>& boxes, std::vector<std::uint32_t>& group) {
  Split best;
  std::size_t best_imbalance = group.size();
  std::vector<std::uint32_t> sorted = group;
  for (int axis = 0; axis < 3; ++axis) {
    std::stable_sort(sorted.begin(), sorted.end(), ByInterval{&boxes, axis});
    const double lowest = boxes[sorted[0]].lo[axis];
    double max_hi = boxes[sorted[0]].hi[axis];
    for (std::size_t k = 1; k < sorted.size(); ++k) {
      const double next_lo = boxes[sorted[k]].lo[axis];
      if (max_hi <= next_lo && next_lo > lowest) {
        const std::size_t above = sorted.size() - k;
        const std::size_t imbalance = k > above ? k - above : above - k;
        if (imbalance < best_imbalance) {
          best = {axis, k, next_lo};
          best_imbalance = imbalance;
        }
      }
      max_hi = std::max(max_hi, boxes[sorted[k]].hi[axis]);
    }
  }
  if (best.axis >= 0) std::stable_sort(group.begin(), group.end(), ByInterval{&boxes, best.axis});
  return best;
}

// Which side a view sees first: true for the lower side (the deterministic choice on ties).
bool lower_side_first(const Eye& eye, int axis, double plane) {
  if (eye.kind == Eye::Kind::point) return !(eye.v[axis] > plane);
  return !(eye.v[axis] < 0);  // rays moving up the axis meet the lower side first
}

std::string box_list(const std::vector<std::uint32_t>& group) {
  std::string s;
  for (std::size_t i = 0; i < group.size() && i < 8; ++i)
    s += (i ? ", " : "") + std::to_string(group[i]);
  if (group.size() > 8) s += ", ... (" + std::to_string(group.size()) + " boxes)";
  return s;
}

// Depth-first over the k-d tree, eye side first, numbering the leaves as they are reached.
// An explicit stack keeps deep (unbalanced) trees off the call stack.
std::string assign(const std::vector<Box>& boxes, const Eye& eye,
                   std::vector<std::uint32_t>& position) {
  std::vector<std::vector<std::uint32_t>> stack;
  std::vector<std::uint32_t> all(boxes.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  stack.push_back(std::move(all));
  std::uint32_t next = 0;
  while (!stack.empty()) {
    std::vector<std::uint32_t> group = std::move(stack.back());
    stack.pop_back();
    if (group.size() == 1) {
      position[group[0]] = next++;
      continue;
    }
    const Split s = find_split(boxes, group);
    if (s.axis < 0)
      return "boxes " + box_list(group) +
             " overlap or cannot be separated by an axis-aligned plane (not a k-d "
             "decomposition)";
    std::vector<std::uint32_t> lower(group.begin(), group.begin() + s.left_count);
    std::vector<std::uint32_t> upper(group.begin() + s.left_count, group.end());
    // The stack pops last-in first: push the side to visit second first.
    if (lower_side_first(eye, s.axis, s.plane)) {
      stack.push_back(std::move(upper));
      stack.push_back(std::move(lower));
    } else {
      stack.push_back(std::move(lower));
      stack.push_back(std::move(upper));
    }
  }
  return {};
}

}  // namespace

VisibilityOrder visibility_order(const std::vector<Box>& boxes, const Eye& eye) {
  VisibilityOrder out;
  for (double v : eye.v)
    if (!std::isfinite(v)) {
      out.error = "eye has a non-finite coordinate";
      return out;
    }
  if (eye.kind == Eye::Kind::direction && eye.v == std::array<double, 3>{0, 0, 0}) {
    out.error = "orthographic view direction is zero";
    return out;
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(boxes[i].lo[a]) || !std::isfinite(boxes[i].hi[a]) ||
          boxes[i].lo[a] > boxes[i].hi[a]) {
        out.error = "box " + std::to_string(i) + " has lo > hi or a non-finite bound on axis " +
                    std::to_string(a);
        return out;
      }
  if (boxes.empty()) return out;
  out.position.assign(boxes.size(), 0);
  out.error = assign(boxes, eye, out.position);
  if (!out.error.empty()) out.position.clear();
  return out;
}

}  // namespace helio
