// resolve_slice_view: which window or dome a 2D frame gets, and the errors a user can cause.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_side/geometry/slice_view.hpp"

namespace helio {
namespace {


MetricGeometry grid(Metric m, std::vector<std::array<double, 2>> extent) {
  GridConfig g;
  g.metric = m;
  g.resolution = {32, 16};
  g.extent = std::move(extent);
  g.qsph_h = 0.3;
  const MetricBuild b = make_metric_geometry(g);
  EXPECT_FALSE(b.error.has_value());
  return b.geometry;
}

RenderConfig frame(int w, int h) {
  RenderConfig r;
  r.width = w;
  r.height = h;
  return r;
}

TEST(SliceView, FlatWindowIsTheRegionWidenedToSquarePixels) {
  const MetricGeometry g = grid(Metric::minkowski, {{0.0, 4.0}, {-1.0, 1.0}});
  RenderConfig r = frame(100, 100);
  SliceViewResult v = resolve_slice_view(r, g, 0.0);
  ASSERT_FALSE(v.error);
  EXPECT_EQ(v.view.kind, SliceKind::flat);
  // 4 x 2 into a square frame: y widened about its centre to [-2, 2].
  EXPECT_DOUBLE_EQ(v.view.window.lo[0], 0.0);
  EXPECT_DOUBLE_EQ(v.view.window.hi[0], 4.0);
  EXPECT_DOUBLE_EQ(v.view.window.lo[1], -2.0);
  EXPECT_DOUBLE_EQ(v.view.window.hi[1], 2.0);
  // A crop, then the moving view: 0.5 per unit time from t = 1, seen at t = 3.
  r.extent.axis[0] = std::array<double, 2>{1.0, 9.0};  // clamped to [1, 4]
  r.moving_view.velocity = {0.5, 0.0};
  r.moving_view.start_time = 1.0;
  v = resolve_slice_view(r, g, 3.0);
  ASSERT_FALSE(v.error);
  // [1, 4] x [-1, 1] keeps its x in a square frame (y widens to [-1.5, 1.5]); panned by 1.
  EXPECT_DOUBLE_EQ(v.view.window.lo[0], 2.0);
  EXPECT_DOUBLE_EQ(v.view.window.hi[0], 5.0);
  EXPECT_DOUBLE_EQ(v.view.window.lo[1], -1.5);
  EXPECT_DOUBLE_EQ(v.view.window.hi[1], 1.5);
}

TEST(SliceView, MeridionalWindowIsTheWedgeBoundingBox) {
  const MetricGeometry g = grid(Metric::spherical, {{1.0, 3.0}});
  RenderConfig r = frame(50, 100);
  r.mirror = false;
  SliceViewResult v = resolve_slice_view(r, g, 0.0);
  ASSERT_FALSE(v.error);
  EXPECT_EQ(v.view.kind, SliceKind::meridional);
  EXPECT_FALSE(v.view.mirror);
  // Half disk: X in [0, 3], Z in [-3, 3]; a 1:2 frame fits it exactly.
  EXPECT_NEAR(v.view.window.lo[0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(v.view.window.hi[0], 3.0);
  EXPECT_DOUBLE_EQ(v.view.window.lo[1], -3.0);
  EXPECT_DOUBLE_EQ(v.view.window.hi[1], 3.0);
  // Theta cropped to [0, pi/2] with mirror: X in [-3, 3], Z in [0, 3], widened to a 1:2 frame.
  r.mirror = true;
  r.extent.axis[1] = std::array<double, 2>{0.0, std::numbers::pi / 2};
  v = resolve_slice_view(r, g, 0.0);
  ASSERT_FALSE(v.error);
  EXPECT_DOUBLE_EQ(v.view.window.lo[0], -3.0);
  EXPECT_DOUBLE_EQ(v.view.window.hi[0], 3.0);
  EXPECT_NEAR(v.view.window.lo[1], 1.5 - 6.0, 1e-12);
  EXPECT_NEAR(v.view.window.hi[1], 1.5 + 6.0, 1e-12);
}

TEST(SliceView, FlatDomeDefaults) {
  const MetricGeometry g = grid(Metric::minkowski, {{0.0, 4.0}, {-1.0, 2.0}});
  RenderConfig r = frame(64, 64);
  r.dome.enable = true;
  SliceViewResult v = resolve_slice_view(r, g, 0.0);
  ASSERT_FALSE(v.error);
  EXPECT_EQ(v.view.kind, SliceKind::flat_dome);
  EXPECT_DOUBLE_EQ(v.view.dome_radius, 1.5);  // half the shorter side (3)
  EXPECT_DOUBLE_EQ(v.view.dome_center[0], 2.0);
  EXPECT_DOUBLE_EQ(v.view.dome_center[1], 0.5);
  EXPECT_DOUBLE_EQ(v.view.dome_fov, 180.0);
  r.dome.radius = 0.7;
  r.dome.center = std::array<double, 2>{1.0, 1.0};
  r.dome.projection = DomeProjection::orthographic;
  v = resolve_slice_view(r, g, 0.0);
  ASSERT_FALSE(v.error);
  EXPECT_DOUBLE_EQ(v.view.dome_radius, 0.7);
  EXPECT_DOUBLE_EQ(v.view.dome_center[0], 1.0);
  EXPECT_EQ(v.view.projection, DomeProjection::orthographic);
}

TEST(SliceView, DomeProfilesFollowTheirDefinitions) {
  const double psi = 0.6;
  EXPECT_DOUBLE_EQ(dome_profile(DomeProjection::equidistant, psi), 0.6);
  EXPECT_DOUBLE_EQ(dome_profile(DomeProjection::gnomonic, psi), std::tan(0.6));
  EXPECT_DOUBLE_EQ(dome_profile(DomeProjection::stereographic, psi), std::tan(0.3));
  EXPECT_DOUBLE_EQ(dome_profile(DomeProjection::orthographic, psi), std::sin(0.6));
}

TEST(SliceView, MeridionalDomeFitsTheOuterRadiusAndAlwaysMirrors) {
  const MetricGeometry g = grid(Metric::qspherical, {{1.0, 20.0}});
  RenderConfig r = frame(80, 80);
  r.dome.enable = true;
  r.mirror = false;
  SliceViewResult v = resolve_slice_view(r, g, 0.0);
  ASSERT_FALSE(v.error);
  EXPECT_EQ(v.view.kind, SliceKind::meridional_dome);
  EXPECT_TRUE(v.view.mirror);
  EXPECT_DOUBLE_EQ(v.view.rim_radius, 20.0);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_EQ(v.warnings[0].key, "render.mirror");
  r.extent.axis[0] = std::array<double, 2>{0.0, 12.0};
  v = resolve_slice_view(r, g, 0.0);
  EXPECT_DOUBLE_EQ(v.view.rim_radius, 12.0);
}

TEST(SliceView, DomeNeedsASquareFrame) {
  const MetricGeometry g = grid(Metric::minkowski, {{0.0, 1.0}, {0.0, 1.0}});
  RenderConfig r = frame(64, 48);
  r.dome.enable = true;
  const SliceViewResult v = resolve_slice_view(r, g, 0.0);
  ASSERT_TRUE(v.error);
  EXPECT_EQ(v.error->key, "render.dome.enable");
  EXPECT_NE(v.error->message.find("render.width = 64"), std::string::npos) << v.error->message;
  EXPECT_NE(v.error->message.find("render.height = 48"), std::string::npos) << v.error->message;
}

TEST(SliceView, DomeFieldOfViewAndRadiusAreChecked) {
  const MetricGeometry g = grid(Metric::minkowski, {{0.0, 1.0}, {0.0, 1.0}});
  RenderConfig r = frame(64, 64);
  r.dome.enable = true;
  r.dome.projection = DomeProjection::gnomonic;  // fov 180 by default: tan(90 deg) has no rim
  SliceViewResult v = resolve_slice_view(r, g, 0.0);
  ASSERT_TRUE(v.error);
  EXPECT_EQ(v.error->key, "render.dome.fov");
  EXPECT_NE(v.error->message.find("gnomonic"), std::string::npos);
  r.dome.fov = 179.0;
  EXPECT_FALSE(resolve_slice_view(r, g, 0.0).error);
  r.dome.projection = DomeProjection::equidistant;
  r.dome.fov = 0.0;
  v = resolve_slice_view(r, g, 0.0);
  ASSERT_TRUE(v.error);
  EXPECT_EQ(v.error->key, "render.dome.fov");
  r.dome.fov = 90.0;
  r.dome.radius = -1.0;
  v = resolve_slice_view(r, g, 0.0);
  ASSERT_TRUE(v.error);
  EXPECT_EQ(v.error->key, "render.dome.radius");
}

TEST(SliceView, RegionOfNoWidthIsAnError) {
  const MetricGeometry g = grid(Metric::minkowski, {{0.0, 1.0}, {0.0, 1.0}});
  RenderConfig r = frame(64, 64);
  r.extent.axis[1] = std::array<double, 2>{2.0, 3.0};  // entirely above the domain
  const SliceViewResult v = resolve_slice_view(r, g, 0.0);
  ASSERT_TRUE(v.error);
  EXPECT_EQ(v.error->key, "render.extent.x2");
}

TEST(SliceView, OnlyTwoDimensionalGridsHaveASlice) {
  GridConfig g3;
  g3.resolution = {8, 8, 8};
  g3.extent = {{0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}};
  const MetricBuild b = make_metric_geometry(g3);
  ASSERT_FALSE(b.error);
  const SliceViewResult v = resolve_slice_view(frame(8, 8), b.geometry, 0.0);
  ASSERT_TRUE(v.error);
  EXPECT_EQ(v.error->key, "grid.resolution");
}

}  // namespace
}  // namespace helio
