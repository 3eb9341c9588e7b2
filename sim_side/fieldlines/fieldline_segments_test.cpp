#include "sim_side/fieldlines/fieldline_segments.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace helio {
namespace {

double point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return norm(p - (a + t * ab));
}

TEST(SegmentBuckets, EverySegmentNearAPointIsInThatPointsBucket) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 12.0), d(-0.7, 0.7);
  std::vector<LineSegment> segs;
  for (int i = 0; i < 400; ++i) {
    const Vec3 a{u(rng), u(rng), u(rng)};
    segs.push_back({a, a + Vec3{d(rng), d(rng), d(rng)}});
  }
  BucketGrid g;
  g.origin = {0.0, 0.0, 0.0};
  g.cell = {2.0, 2.5, 1.5};
  g.n = {5, 4, 7};
  const Vec3 margin{0.4, 0.4, 0.4};
  const SegmentBuckets b = bucket_segments(segs, g, margin);
  ASSERT_EQ(b.offsets.size(), static_cast<std::size_t>(g.buckets() + 1));
  EXPECT_TRUE(std::is_sorted(b.offsets.begin(), b.offsets.end()));
  EXPECT_EQ(b.offsets.back(), b.items.size());
  std::uniform_real_distribution<double> px(0.0, 10.0), py(0.0, 10.0), pz(0.0, 10.5);
  int checked = 0;
  for (int t = 0; t < 3000; ++t) {
    const Vec3 p{px(rng), py(rng), pz(rng)};
    const int bi = static_cast<int>(p[0] / g.cell[0]), bj = static_cast<int>(p[1] / g.cell[1]),
              bk = static_cast<int>(p[2] / g.cell[2]);
    const std::size_t cell = static_cast<std::size_t>(bi + g.n[0] * (bj + g.n[1] * bk));
    for (const LineSegment& s : segs) {
      if (point_segment(p, s.a, s.b) > 0.4) continue;
      ++checked;
      bool found = false;
      for (std::uint32_t it = b.offsets[cell]; it < b.offsets[cell + 1] && !found; ++it) {
        const float* f = b.segments.data() + 8 * b.items[it];
        found = f[0] == static_cast<float>(s.a[0]) && f[1] == static_cast<float>(s.a[1]) &&
                f[6] == static_cast<float>(s.b[2]);
      }
      EXPECT_TRUE(found);
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(SegmentBuckets, NonFiniteAndFarSegmentsAreLeftOut) {
  BucketGrid g;
  g.n = {4, 4, 1};
  const std::vector<LineSegment> segs{{{NAN, 0, 0}, {1, 1, 0}}, {{50, 50, 0}, {51, 51, 0}}, {{1, 1, 0}, {2, 2, 0}}};
  const SegmentBuckets b = bucket_segments(segs, g, {0.1, 0.1, 0.1});
  EXPECT_EQ(b.segment_count(), 1u);
  EXPECT_EQ(b.segments[0], 1.0f);
}

}  // namespace
}  // namespace helio
