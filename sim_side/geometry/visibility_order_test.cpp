#include "sim_side/geometry/visibility_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace helio {
namespace {

using V3 = std::array<double, 3>;

// Boxes of a grid decomposition: cells between consecutive planes on each axis.
std::vector<Box> grid(const std::vector<double>& xs, const std::vector<double>& ys,
                       const std::vector<double>& zs) {
  std::vector<Box> out;
  for (std::size_t k = 0; k + 1 < zs.size(); ++k)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j)
      for (std::size_t i = 0; i + 1 < xs.size(); ++i)
        out.push_back({{xs[i], ys[j], zs[k]}, {xs[i + 1], ys[j + 1], zs[k + 1]}});
  return out;
}

// A k-d tree that is not a grid: x split at 0.4; the left half split in y at 0.3, the right
// half in y at 0.7; the top-right quarter split again in z at 0.2, the bottom-left in x at 0.1.
std::vector<Box> kd_not_grid() {
  return {{{0.0, 0.0, 0.0}, {0.1, 0.3, 1.0}}, {{0.1, 0.0, 0.0}, {0.4, 0.3, 1.0}},
          {{0.0, 0.3, 0.0}, {0.4, 1.0, 1.0}}, {{0.4, 0.0, 0.0}, {1.0, 0.7, 1.0}},
          {{0.4, 0.7, 0.0}, {1.0, 1.0, 0.2}}, {{0.4, 0.7, 0.2}, {1.0, 1.0, 1.0}}};
}

bool is_permutation(const std::vector<std::uint32_t>& pos) {
  std::vector<std::uint32_t> s = pos;
  std::sort(s.begin(), s.end());
  for (std::uint32_t i = 0; i < s.size(); ++i)
    if (s[i] != i) return false;
  return true;
}

// Parameter interval [t0, t1] where the line o + t d is inside the box (slab method); empty
// when t0 >= t1. Axes where the box has no thickness are skipped (2D boxes, in-plane rays).
std::pair<double, double> slab(const Box& b, const V3& o, const V3& d) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
  for (int a = 0; a < 3; ++a) {
    if (b.lo[a] == b.hi[a]) continue;
    if (d[a] == 0) {
      if (o[a] < b.lo[a] || o[a] >= b.hi[a]) return {1, 0};
      continue;
    }
    double u = (b.lo[a] - o[a]) / d[a], v = (b.hi[a] - o[a]) / d[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return {t0, t1};
}

// Walks the ray (from the eye for perspective, from minus infinity for orthographic) and
// checks that the boxes it crosses, by entry distance, have increasing positions. Returns
// the number of neighbouring pairs compared, so callers can make sure the check did work.
std::size_t check_ray(const std::vector<Box>& boxes, const std::vector<std::uint32_t>& pos,
                      const V3& o, const V3& d, bool from_origin) {
  std::vector<std::pair<double, std::uint32_t>> hits;  // (entry t, position)
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    auto [t0, t1] = slab(boxes[i], o, d);
    if (from_origin) t0 = std::max(t0, 0.0);
    if (t1 - t0 > 1e-9) hits.push_back({(t0 + t1) / 2, pos[i]});
  }
  std::sort(hits.begin(), hits.end());
  for (std::size_t k = 1; k < hits.size(); ++k)
    EXPECT_LT(hits[k - 1].second, hits[k].second)
        << "ray o=(" << o[0] << "," << o[1] << "," << o[2] << ") d=(" << d[0] << "," << d[1]
        << "," << d[2] << ")";
  return hits.empty() ? 0 : hits.size() - 1;
}

V3 random_point(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

V3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return {n(rng), n(rng), n(rng)};
}

// Many perspective eyes (outside, inside, and on split planes) and orthographic
// directions; for each, rays through random points of the domain [0, 1]^3.
void check_many_views(const std::vector<Box>& boxes, unsigned seed) {
  std::mt19937 rng(seed);
  std::size_t compared = 0;
  std::vector<V3> eyes;
  for (int i = 0; i < 12; ++i) eyes.push_back(random_point(rng, -3.0, 4.0));   // mostly outside
  for (int i = 0; i < 6; ++i) eyes.push_back(random_point(rng, 0.0, 1.0));     // inside
  for (const Box& b : boxes) eyes.push_back({b.lo[0], 0.5 * (b.lo[1] + b.hi[1]), b.hi[2]});  // on planes
  for (const V3& eye : eyes) {
    const VisibilityOrder order = visibility_order(boxes, Eye::perspective(eye));
    ASSERT_TRUE(order.error.empty()) << order.error;
    ASSERT_TRUE(is_permutation(order.position));
    for (int r = 0; r < 60; ++r) {
      const V3 target = random_point(rng, 0.0, 1.0);
      const V3 d = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
      compared += check_ray(boxes, order.position, eye, d, true);
    }
  }
  std::vector<V3> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 0, -1}, {1, -1, 0}};
  for (int i = 0; i < 12; ++i) dirs.push_back(random_direction(rng));
  for (const V3& d : dirs) {
    const VisibilityOrder order = visibility_order(boxes, Eye::orthographic(d));
    ASSERT_TRUE(order.error.empty()) << order.error;
    ASSERT_TRUE(is_permutation(order.position));
    for (int r = 0; r < 60; ++r)
      compared += check_ray(boxes, order.position, random_point(rng, 0.0, 1.0), d, false);
  }
  EXPECT_GT(compared, (eyes.size() + dirs.size()) * 60);  // > 1 ordered pair per ray
}

TEST(VisibilityOrder, TwoBoxesPutTheEyeSideFirst) {
  const std::vector<Box> two = grid({0, 0.5, 1}, {0, 1}, {0, 1});
  EXPECT_EQ(visibility_order(two, Eye::perspective({-5, 0.5, 0.5})).position,
            (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(visibility_order(two, Eye::perspective({5, 0.5, 0.5})).position,
            (std::vector<std::uint32_t>{1, 0}));
  EXPECT_EQ(visibility_order(two, Eye::perspective({0.8, 0.5, 0.5})).position,  // inside box 1
            (std::vector<std::uint32_t>{1, 0}));
  // Orthographic: rays travel along the direction, so it comes from the opposite side.
  EXPECT_EQ(visibility_order(two, Eye::orthographic({1, 0.2, 0})).position,
            (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(visibility_order(two, Eye::orthographic({-1, 0.2, 0})).position,
            (std::vector<std::uint32_t>{1, 0}));
  // On the plane or parallel to it, either order is valid: the lower side, every time.
  EXPECT_EQ(visibility_order(two, Eye::perspective({0.5, 3, 3})).position,
            (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(visibility_order(two, Eye::orthographic({0, 0, 1})).position,
            (std::vector<std::uint32_t>{0, 1}));
}

TEST(VisibilityOrder, SingleBoxAndNoBoxes) {
  const VisibilityOrder one = visibility_order({{{0, 0, 0}, {1, 1, 1}}}, Eye::perspective({2, 2, 2}));
  EXPECT_TRUE(one.error.empty());
  EXPECT_EQ(one.position, (std::vector<std::uint32_t>{0}));
  const VisibilityOrder none = visibility_order({}, Eye::perspective({2, 2, 2}));
  EXPECT_TRUE(none.error.empty());
  EXPECT_TRUE(none.position.empty());
}

TEST(VisibilityOrder, CornerEyeOn2x2x2SeesItsCornerFirstAndTheOppositeLast) {
  const std::vector<Box> boxes = grid({0, 0.5, 1}, {0, 0.5, 1}, {0, 0.5, 1});
  const VisibilityOrder o = visibility_order(boxes, Eye::perspective({1.5, -0.5, 1.5}));
  ASSERT_TRUE(o.error.empty());
  // Box index = i + 2 j + 4 k; the eye is at high x, low y, high z: box (1, 0, 1) = 5.
  EXPECT_EQ(o.position[5], 0u);
  EXPECT_EQ(o.position[2], 7u);  // (0, 1, 0)
}

TEST(VisibilityOrder, Grid2x2x2) { check_many_views(grid({0, 0.5, 1}, {0, 0.5, 1}, {0, 0.5, 1}), 1); }

TEST(VisibilityOrder, Grid3x3x3) {
  const std::vector<double> p = {0, 1.0 / 3, 2.0 / 3, 1};
  check_many_views(grid(p, p, p), 2);
}

TEST(VisibilityOrder, UnevenGrid) {
  check_many_views(grid({0, 0.1, 0.15, 0.6, 1}, {0, 0.7, 1}, {0, 0.2, 0.25, 0.3, 0.9, 1}), 3);
}

TEST(VisibilityOrder, KdTreeThatIsNotAGrid) { check_many_views(kd_not_grid(), 4); }

TEST(VisibilityOrder, RandomKdTrees) {
  // Recursively split random boxes at random planes, then shuffle the list.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<Box> boxes = {{{0, 0, 0}, {1, 1, 1}}};
    std::uniform_real_distribution<double> frac(0.2, 0.8);
    while (boxes.size() < 24) {
      const std::size_t i = rng() % boxes.size();
      const int axis = static_cast<int>(rng() % 3);
      Box a = boxes[i], b = boxes[i];
      const double cut = a.lo[axis] + frac(rng) * (a.hi[axis] - a.lo[axis]);
      a.hi[axis] = cut;
      b.lo[axis] = cut;
      boxes[i] = a;
      boxes.push_back(b);
    }
    std::shuffle(boxes.begin(), boxes.end(), rng);
    check_many_views(boxes, 100 + trial);
  }
}

TEST(VisibilityOrder, SlicesWithZeroDepthWork) {
  // 2D decomposition (z has no thickness): a 3 x 2 grid of rectangles, rays in the plane.
  const std::vector<Box> rects = grid({0, 0.3, 0.5, 1}, {0, 0.4, 1}, {0, 0});
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-2.0, 3.0), in(0.0, 1.0);
  std::size_t compared = 0;
  for (int e = 0; e < 20; ++e) {
    const V3 eye = {u(rng), u(rng), 0.0};
    const VisibilityOrder o = visibility_order(rects, Eye::perspective(eye));
    ASSERT_TRUE(o.error.empty()) << o.error;
    ASSERT_TRUE(is_permutation(o.position));
    for (int r = 0; r < 50; ++r) {
      const V3 d = {in(rng) - eye[0], in(rng) - eye[1], 0.0};
      compared += check_ray(rects, o.position, eye, d, true);
    }
  }
  const VisibilityOrder ortho = visibility_order(rects, Eye::orthographic({0, 0, 1}));
  EXPECT_TRUE(ortho.error.empty());
  EXPECT_TRUE(is_permutation(ortho.position));
  EXPECT_GT(compared, 1000u);
}

TEST(VisibilityOrder, ManyRanksStayFast) {
  // 16^3 = 4096 subdomains: the builder sorts per level, so this takes milliseconds.
  std::vector<double> p;
  for (int i = 0; i <= 16; ++i) p.push_back(i / 16.0);
  const std::vector<Box> boxes = grid(p, p, p);
  const VisibilityOrder o = visibility_order(boxes, Eye::perspective({0.3, 0.6, 2.5}));
  ASSERT_TRUE(o.error.empty());
  EXPECT_TRUE(is_permutation(o.position));
  std::mt19937 rng(8);
  for (int r = 0; r < 30; ++r) {
    const V3 t = random_point(rng, 0.0, 1.0);
    check_ray(boxes, o.position, {0.3, 0.6, 2.5}, {t[0] - 0.3, t[1] - 0.6, t[2] - 2.5}, true);
  }
}

TEST(VisibilityOrder, RejectsLayoutsWithoutSeparatingPlanes) {
  // Overlapping boxes.
  const VisibilityOrder overlap = visibility_order(
      {{{0, 0, 0}, {0.6, 1, 1}}, {{0.4, 0, 0}, {1, 1, 1}}}, Eye::perspective({2, 2, 2}));
  EXPECT_FALSE(overlap.error.empty());
  EXPECT_TRUE(overlap.position.empty());
  // A pinwheel: five rectangles tile the unit square, yet no straight cut separates them.
  const std::vector<Box> pinwheel = {
      {{0, 0, 0}, {0.6, 0.4, 1}}, {{0.6, 0, 0}, {1, 0.6, 1}}, {{0.4, 0.6, 0}, {1, 1, 1}},
      {{0, 0.4, 0}, {0.4, 1, 1}}, {{0.4, 0.4, 0}, {0.6, 0.6, 1}}};
  const VisibilityOrder pw = visibility_order(pinwheel, Eye::perspective({2, 2, 2}));
  EXPECT_NE(pw.error.find("not a k-d decomposition"), std::string::npos) << pw.error;
}

TEST(VisibilityOrder, RejectsBadInput) {
  const std::vector<Box> ok = {{{0, 0, 0}, {1, 1, 1}}};
  EXPECT_FALSE(visibility_order(ok, Eye::orthographic({0, 0, 0})).error.empty());
  EXPECT_FALSE(visibility_order(ok, Eye::perspective({NAN, 0, 0})).error.empty());
  const VisibilityOrder inverted = visibility_order({{{0, 0, 0}, {1, -1, 1}}}, Eye::perspective({2, 2, 2}));
  EXPECT_NE(inverted.error.find("box 0"), std::string::npos) << inverted.error;
}

}  // namespace
}  // namespace helio
