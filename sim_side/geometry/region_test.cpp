#include "sim_side/geometry/region.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace helio {
namespace {


Box cube(double lo, double hi) { return Box{{lo, lo, lo}, {hi, hi, hi}}; }

TEST(Region, UnsetAxesSpanTheDomain) {
  const RegionResult r = resolve_region(ExtentConfig{}, cube(-1, 1), 3);
  ASSERT_FALSE(r.error);
  EXPECT_EQ(r.box, cube(-1, 1));
}

TEST(Region, ClampsToTheDomain) {
  ExtentConfig e;
  e.axis[0] = std::array<double, 2>{-100.0, 0.5};
  e.axis[2] = std::array<double, 2>{0.25, 0.75};
  const RegionResult r = resolve_region(e, cube(-1, 1), 3);
  ASSERT_FALSE(r.error);
  EXPECT_EQ(r.box.lo, (Vec3{-1.0, -1.0, 0.25}));
  EXPECT_EQ(r.box.hi, (Vec3{0.5, 1.0, 0.75}));
}

TEST(Region, NoWidthAfterClampingNamesTheKey) {
  const std::pair<int, std::array<double, 2>> bad[] = {
      {0, {2.0, 3.0}},    // entirely outside
      {1, {0.5, 0.5}},    // zero width
      {2, {0.7, 0.2}},    // negative width
      {1, {1.0, 5.0}},    // touches the domain at one face only
  };
  for (const auto& [axis, range] : bad) {
    ExtentConfig e;
    e.axis[axis] = range;
    const RegionResult r = resolve_region(e, cube(-1, 1), 3);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->key, "render.extent.x" + std::to_string(axis + 1));
    EXPECT_NE(r.error->message.find("clamping"), std::string::npos) << r.error->message;
  }
  ExtentConfig e;
  e.axis[0] = std::array<double, 2>{0.0, INFINITY};
  ASSERT_TRUE(resolve_region(e, cube(-1, 1), 3).error);
}

TEST(Region, AxesBeyondTheDimensionWarn) {
  ExtentConfig e;
  e.axis[2] = std::array<double, 2>{0.0, 1.0};
  const Box d{{0, 0, 0}, {4, 2, 0}};
  const RegionResult r = resolve_region(e, d, 2);
  ASSERT_FALSE(r.error);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].key, "render.extent.x3");
  EXPECT_EQ(r.box, d);
}

TEST(Region, SphericalAxesCropRadiusAndTheta) {
  MetricGeometry g;
  g.dim = 2;
  g.lo = {1.0, 0.0, 0.0};
  g.hi = {50.0, std::numbers::pi, 0.0};
  ExtentConfig e;
  e.axis[0] = std::array<double, 2>{0.0, 10.0};
  e.axis[1] = std::array<double, 2>{0.5, 4.0};
  const RegionResult r = resolve_region(e, domain_box(g), 2);
  ASSERT_FALSE(r.error);
  EXPECT_EQ(r.box.lo[0], 1.0);
  EXPECT_EQ(r.box.hi[0], 10.0);
  EXPECT_EQ(r.box.lo[1], 0.5);
  EXPECT_EQ(r.box.hi[1], std::numbers::pi);
}

TEST(MovingView, ShiftsOnlyAfterStartTime) {
  MovingViewConfig v;
  v.velocity = {0.9, -0.5};
  v.start_time = 200.0;
  for (double t : {0.0, 100.0, 200.0}) {
    const PanResult p = moving_view_offset(v, 2, t);
    ASSERT_FALSE(p.error);
    EXPECT_EQ(p.offset, (Vec3{0.0, 0.0, 0.0})) << t;
  }
  const PanResult p = moving_view_offset(v, 2, 300.0);
  ASSERT_FALSE(p.error);
  EXPECT_DOUBLE_EQ(p.offset[0], 90.0);
  EXPECT_DOUBLE_EQ(p.offset[1], -50.0);
  EXPECT_EQ(p.offset[2], 0.0);
  v.velocity = {1.0, 2.0, 3.0};
  v.start_time = 0.0;
  const PanResult p3 = moving_view_offset(v, 3, 2.0);
  EXPECT_EQ(p3.offset, (Vec3{2.0, 4.0, 6.0}));
  EXPECT_EQ(moving_view_offset(MovingViewConfig{}, 3, 1e9).offset, (Vec3{0.0, 0.0, 0.0}));
  // The region keeps its size and slides (no clamping).
  const Box moved = box_shifted(cube(0, 1), p3.offset);
  EXPECT_EQ(moved.lo, (Vec3{2.0, 4.0, 6.0}));
  EXPECT_EQ(moved.hi, (Vec3{3.0, 5.0, 7.0}));
}

TEST(MovingView, VelocitySizeMustMatchTheDimension) {
  MovingViewConfig v;
  for (auto [vel, dim] : {std::pair<std::vector<double>, int>{{1, 2, 3}, 2}, {{1, 2}, 3}, {{1}, 1}, {{1}, 2}}) {
    v.velocity = vel;
    const PanResult p = moving_view_offset(v, dim, 10.0);
    ASSERT_TRUE(p.error) << vel.size() << " in " << dim << "D";
    EXPECT_EQ(p.error->key, "render.moving_view.velocity");
  }
}

TEST(Wedge, HandComputedBoxes) {
  const double s3 = std::sqrt(3.0);
  // Full half-disk r in [1, 2]: X in [r_lo sin(pi) ~ 0, 2], Z in [-2, 2].
  Window w = wedge_bounding_box(1, 2, 0, std::numbers::pi, false);
  EXPECT_NEAR(w.lo[0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(w.hi[0], 2.0);
  EXPECT_DOUBLE_EQ(w.lo[1], -2.0);
  EXPECT_DOUBLE_EQ(w.hi[1], 2.0);
  w = wedge_bounding_box(1, 2, 0, std::numbers::pi, true);
  EXPECT_DOUBLE_EQ(w.lo[0], -2.0);
  // A wedge in the upper quadrant: X in [1 sin(pi/6), 2 sin(pi/3)], Z in [1 cos(pi/3), 2 cos(pi/6)].
  w = wedge_bounding_box(1, 2, std::numbers::pi / 6, std::numbers::pi / 3, false);
  EXPECT_NEAR(w.lo[0], 0.5, 1e-15);
  EXPECT_NEAR(w.hi[0], s3, 1e-15);
  EXPECT_NEAR(w.lo[1], 0.5, 1e-15);
  EXPECT_NEAR(w.hi[1], s3, 1e-15);
  // Across the equator: max X is r_hi at pi/2 itself, Z in [2 cos(2pi/3), 2 cos(pi/3)].
  w = wedge_bounding_box(1, 2, std::numbers::pi / 3, 2 * std::numbers::pi / 3, false);
  EXPECT_NEAR(w.lo[0], s3 / 2, 1e-15);
  EXPECT_EQ(w.hi[0], 2.0);
  EXPECT_NEAR(w.lo[1], -1.0, 1e-15);
  EXPECT_NEAR(w.hi[1], 1.0, 1e-15);
}

TEST(Wedge, MatchesBruteForceSampling) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 4>> wedges{
      {0, 1, 0, std::numbers::pi}, {0.5, 3, 0, std::numbers::pi / 2}, {0.5, 3, std::numbers::pi / 2, std::numbers::pi}, {2, 2.5, 1.0, 1.2}, {2, 2.5, 2.0, 3.0},
      {1, 10, 0.01, 0.02}, {1, 10, std::numbers::pi - 0.02, std::numbers::pi}, {3, 4, 1.4, 1.8}};
  for (int k = 0; k < 40; ++k) {
    double r0 = 5 * u(rng), r1 = r0 + 5 * u(rng) + 1e-3, a = std::numbers::pi * u(rng), b = std::numbers::pi * u(rng);
    if (a > b) std::swap(a, b);
    wedges.push_back({r0, r1, a, b + 1e-6});
  }
  for (const auto& [r_lo, r_hi, t_lo, t_hi] : wedges) {
    for (bool mirror : {false, true}) {
      const Window w = wedge_bounding_box(r_lo, r_hi, t_lo, t_hi, mirror);
      const int nr = 48, nt = 2001;
      const double dt = (t_hi - t_lo) / (nt - 1);
      Window s{{1e300, 1e300}, {-1e300, -1e300}};
      for (int i = 0; i < nr; ++i) {
        const double r = r_lo + (r_hi - r_lo) * i / (nr - 1);
        for (int j = 0; j < nt; ++j) {
          const double th = t_lo + dt * j;
          for (int side = 0; side < (mirror ? 2 : 1); ++side) {
            const double sx = side == 0 ? 1.0 : -1.0;
            const double X = sx * r * std::sin(th), Z = r * std::cos(th);
            s.lo = {std::min(s.lo[0], X), std::min(s.lo[1], Z)};
            s.hi = {std::max(s.hi[0], X), std::max(s.hi[1], Z)};
          }
        }
      }
      // Every sample inside the exact box; the box no larger than the sampling can miss
      // (the X peak between two samples rises at most r_hi dt^2 / 8 above them).
      const double tol = 1e-12 * (1 + r_hi), gap = r_hi * dt * dt / 8 + tol;
      for (int a = 0; a < 2; ++a) {
        EXPECT_LE(w.lo[a], s.lo[a] + tol);
        EXPECT_GE(w.hi[a], s.hi[a] - tol);
        EXPECT_GE(w.lo[a], s.lo[a] - gap) << r_lo << " " << r_hi << " " << t_lo << " " << t_hi;
        EXPECT_LE(w.hi[a], s.hi[a] + gap) << r_lo << " " << r_hi << " " << t_lo << " " << t_hi;
      }
    }
  }
}

TEST(Window, WidenedToSquarePixels) {
  struct Case {
    Window w;
    int width, height;
  };
  const Case cases[] = {{{{0, 0}, {2, 1}}, 100, 100}, {{{-1, -1}, {0, 0}}, 200, 100},
                        {{{0, 0}, {1, 3}}, 256, 64}, {{{5, 7}, {9, 8}}, 64, 256}, {{{0, 0}, {4, 2}}, 200, 100}};
  for (const Case& c : cases) {
    const Window out = widen_to_aspect(c.w, c.width, c.height);
    const double px = (out.hi[0] - out.lo[0]) / c.width, py = (out.hi[1] - out.lo[1]) / c.height;
    EXPECT_NEAR(px, py, 1e-14 * px);
    for (int a = 0; a < 2; ++a) {
      EXPECT_LE(out.lo[a], c.w.lo[a]);  // the region stays inside
      EXPECT_GE(out.hi[a], c.w.hi[a]);
      EXPECT_NEAR(out.lo[a] + out.hi[a], c.w.lo[a] + c.w.hi[a], 1e-14);  // centred
    }
    // Only one axis grows.
    const bool x_kept = out.lo[0] == c.w.lo[0] && out.hi[0] == c.w.hi[0];
    const bool y_kept = out.lo[1] == c.w.lo[1] && out.hi[1] == c.w.hi[1];
    EXPECT_TRUE(x_kept || y_kept);
  }
  // By hand: 2 x 1 on a square image becomes 2 x 2 about y = 0.5.
  const Window w = widen_to_aspect({{0, 0}, {2, 1}}, 100, 100);
  EXPECT_EQ(w.lo[1], -0.5);
  EXPECT_EQ(w.hi[1], 1.5);
}

TEST(Window, SliceWindowsPerMode) {
  const Box flat{{0, 0, 0}, {4, 1, 0}};
  const Window f = slice_window(RenderMode::flat_slice, flat, true, {1.0, 0.5, 0.0}, 200, 100);
  EXPECT_EQ(f.lo[0], 1.0);
  EXPECT_EQ(f.hi[0], 5.0);
  EXPECT_EQ(f.lo[1], 0.0);  // y [0.5, 1.5] after the pan, grown to height 2 about y = 1
  EXPECT_EQ(f.hi[1], 2.0);
  // A full mirrored disk of radius 3 on a 2:1 image: X in [-6, 6] to make room.
  const Box sph{{1, 0, 0}, {3, std::numbers::pi, 0}};
  const Window m = slice_window(RenderMode::meridional_slice, sph, true, {0, 0, 0}, 200, 100);
  EXPECT_DOUBLE_EQ(m.lo[0], -6.0);
  EXPECT_DOUBLE_EQ(m.hi[0], 6.0);
  EXPECT_DOUBLE_EQ(m.lo[1], -3.0);
  EXPECT_DOUBLE_EQ(m.hi[1], 3.0);
}

}  // namespace
}  // namespace helio
