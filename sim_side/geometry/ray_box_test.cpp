#include "sim_side/geometry/ray_box.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace helio {
namespace {

const Box kUnit{{0, 0, 0}, {1, 1, 1}};

TEST(RayBox, AxisAlignedRays) {
  RaySpan s = intersect_ray_box(Ray{{-1, 0.5, 0.5}, {1, 0, 0}}, kUnit);
  ASSERT_TRUE(s.hit);
  EXPECT_EQ(s.t_enter, 1.0);
  EXPECT_EQ(s.t_exit, 2.0);
  s = intersect_ray_box(Ray{{0.5, 0.5, 3}, {0, 0, -2}}, kUnit);  // direction need not be unit
  ASSERT_TRUE(s.hit);
  EXPECT_EQ(s.t_enter, 1.0);
  EXPECT_EQ(s.t_exit, 1.5);
  // -0.0 components count as zero.
  s = intersect_ray_box(Ray{{0.5, -2, 0.5}, {-0.0, 1, 0.0}}, kUnit);
  ASSERT_TRUE(s.hit);
  EXPECT_EQ(s.t_enter, 2.0);
}

TEST(RayBox, OriginInsideStartsAtZero) {
  const RaySpan s = intersect_ray_box(Ray{{0.25, 0.5, 0.5}, {1, 0, 0}}, kUnit);
  ASSERT_TRUE(s.hit);
  EXPECT_EQ(s.t_enter, 0.0);
  EXPECT_EQ(s.t_exit, 0.75);
  const double r3 = 1 / std::sqrt(3.0);
  const RaySpan d = intersect_ray_box(Ray{{0.5, 0.5, 0.5}, {-r3, -r3, -r3}}, kUnit);
  ASSERT_TRUE(d.hit);
  EXPECT_EQ(d.t_enter, 0.0);
  EXPECT_NEAR(d.t_exit, 0.5 * std::sqrt(3.0), 1e-15);
}

TEST(RayBox, Misses) {
  EXPECT_FALSE(intersect_ray_box(Ray{{-1, 2, 0.5}, {1, 0, 0}}, kUnit).hit);        // parallel, outside
  EXPECT_FALSE(intersect_ray_box(Ray{{2, 0.5, 0.5}, {1, 0, 0}}, kUnit).hit);       // box behind
  EXPECT_FALSE(intersect_ray_box(Ray{{-1, -1, 0.5}, {1, -1, 0}}, kUnit).hit);      // diverging
  EXPECT_FALSE(intersect_ray_box(Ray{{-1, 1.5, 0.5}, {1, 0.2, 0}}, kUnit).hit);    // passes above
  // Grazing one edge only: t_enter == t_exit, an empty half-open span.
  EXPECT_FALSE(intersect_ray_box(Ray{{-1, 2, 0.5}, {1, -1, 0}}, Box{{0, 1, 0}, {1, 2, 1}}).hit);
  EXPECT_TRUE(intersect_ray_box(Ray{{-1, 2, 0.5}, {1, -1, 0}}, kUnit).hit);  // ... and crosses its neighbour
}

TEST(RayBox, RayAlongAFaceBelongsToExactlyOneBox) {
  // The slab is half-open [lo, hi) along an axis the ray does not move on.
  const Box below{{0, 0, 0}, {1, 1, 1}}, above{{0, 1, 0}, {1, 2, 1}};
  const Ray on_shared{{-1, 1, 0.5}, {1, 0, 0}};
  EXPECT_FALSE(intersect_ray_box(on_shared, below).hit);
  const RaySpan s = intersect_ray_box(on_shared, above);
  ASSERT_TRUE(s.hit);
  EXPECT_EQ(s.t_enter, 1.0);
  EXPECT_EQ(s.t_exit, 2.0);
  EXPECT_TRUE(intersect_ray_box(Ray{{-1, 0, 0.5}, {1, 0, 0}}, below).hit);  // the lower face is in
}

TEST(RayBox, SampleRangeUsesTheExactPredicate) {
  // 3 * 0.1 = 0.30000000000000004 >= 0.3 but 9 * 0.1 = 0.9000000000000001 >= 0.9, so
  // [0.3, 0.9) holds k = 3..8.
  const SampleRange r = sample_range(RaySpan{true, 0.3, 0.9}, 0.1);
  EXPECT_EQ(r.k_begin, 3);
  EXPECT_EQ(r.k_end, 9);
  EXPECT_EQ(sample_range(RaySpan{false, 0, 1}, 0.1).k_end, 0);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 50.0);
  for (int k = 0; k < 20000; ++k) {
    double a = u(rng), b = u(rng), ds = 1e-3 + u(rng) / 100;
    if (a > b) std::swap(a, b);
    const SampleRange s = sample_range(RaySpan{true, a, b}, ds);
    for (std::int64_t i = s.k_begin; i < s.k_end; ++i) {
      ASSERT_GE(static_cast<double>(i) * ds, a);
      ASSERT_LT(static_cast<double>(i) * ds, b);
    }
    ASSERT_TRUE(s.k_begin == 0 || static_cast<double>(s.k_begin - 1) * ds < a);
    ASSERT_GE(static_cast<double>(s.k_end) * ds, b);
  }
}

// Boxes tiling [0, 3)^3 on uneven split planes: along any ray every global sample t_k = k ds
// is taken by exactly one box, and the boxes' spans abut bit for bit.
TEST(RayBox, TiledBoxesTakeEverySampleOnce) {
  const std::vector<double> cuts{0.0, 0.7, 1.3, 3.0};
  std::vector<Box> boxes;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        boxes.push_back(Box{{cuts[i], cuts[j], cuts[k]}, {cuts[i + 1], cuts[j + 1], cuts[k + 1]}});
  const Box whole{{0, 0, 0}, {3, 3, 3}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  for (int n = 0; n < 3000; ++n) {
    Vec3 d{u(rng), u(rng), u(rng)};
    Vec3 o{1.5 + 4 * u(rng), 1.5 + 4 * u(rng), 1.5 + 4 * u(rng)};
    if (n % 3 == 0) o = Vec3{1.5 + 1.4 * u(rng), 1.5 + 1.4 * u(rng), 1.5 + 1.4 * u(rng)};  // inside
    if (n % 5 == 0) d[n % 3] = 0.0;                                                       // in a plane
    if (n % 7 == 0) o[(n + 1) % 3] = cuts[1 + n % 2];  // starting on a split plane
    rays.push_back(Ray{o, normalized(d)});
  }
  // Rays lying in split planes and through the split lines.
  rays.push_back(Ray{{-1, 0.7, 1.3}, {1, 0, 0}});
  rays.push_back(Ray{{-1, 0.7, 0.5}, {1, 0, 0}});
  rays.push_back(Ray{{-1, -1, -1}, normalized(Vec3{0.7, 0.7, 1.3})});  // through a box corner
  for (const Ray& ray : rays) {
    const double ds = 0.0123;
    const RaySpan all = intersect_ray_box(ray, whole);
    const SampleRange full = sample_range(all, ds);
    std::vector<int> count(static_cast<size_t>(std::max<std::int64_t>(full.k_end, 0)), 0);
    std::vector<RaySpan> spans;
    for (const Box& b : boxes) {
      const RaySpan s = intersect_ray_box(ray, b);
      if (!s.hit) continue;
      spans.push_back(s);
      const SampleRange r = sample_range(s, ds);
      for (std::int64_t k = r.k_begin; k < r.k_end; ++k) {
        ASSERT_LT(k, full.k_end);
        ++count[static_cast<size_t>(k)];
      }
    }
    for (std::int64_t k = full.k_begin; k < full.k_end; ++k) ASSERT_EQ(count[static_cast<size_t>(k)], 1) << k;
    for (std::int64_t k = 0; k < full.k_begin; ++k) ASSERT_EQ(count[static_cast<size_t>(k)], 0);
    std::sort(spans.begin(), spans.end(), [](const RaySpan& a, const RaySpan& b) { return a.t_enter < b.t_enter; });
    if (!all.hit) {
      ASSERT_TRUE(spans.empty());
      continue;
    }
    ASSERT_FALSE(spans.empty());
    EXPECT_EQ(spans.front().t_enter, all.t_enter);
    EXPECT_EQ(spans.back().t_exit, all.t_exit);
    for (size_t i = 1; i < spans.size(); ++i) ASSERT_EQ(spans[i].t_enter, spans[i - 1].t_exit);
  }
}

}  // namespace
}  // namespace helio
