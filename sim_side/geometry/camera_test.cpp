#include "sim_side/geometry/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace helio {
namespace {


void expect_vec(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

Camera ok(const CameraConfig& cfg, const Box& region, int w, int h, const Vec3& pan = {0, 0, 0}) {
  const CameraBuild b = make_camera(cfg, region, w, h, pan);
  EXPECT_FALSE(b.error) << (b.error ? b.error->key + ": " + b.error->message : "");
  return b.camera;
}

const Box kRegion{{0, 0, 0}, {2, 4, 4}};  // centre (1, 2, 2), diagonal sqrt(4 + 16 + 16) = 6

TEST(Camera, DefaultsByHand) {
  const Camera c = ok(CameraConfig{}, kRegion, 128, 64);
  // eye = centre + 1.7 * 6 * (1, 1, 1) / sqrt(3) = centre + 10.2 / sqrt(3) per axis.
  const double push = 10.2 / std::sqrt(3.0);
  expect_vec(c.eye, {1 + push, 2 + push, 2 + push}, 1e-14);
  expect_vec(c.look_at, {1, 2, 2}, 0);
  EXPECT_EQ(c.mode, CameraMode::orthographic);
  EXPECT_DOUBLE_EQ(c.ortho_height, 6.0);
  EXPECT_EQ(c.fov_deg, 35.0);
  // forward = -(1,1,1)/sqrt3; right = forward x z = (-1, 1, 0)/sqrt2; up = right x forward
  // = (-1, -1, 2)/sqrt6.
  const double r2 = 1 / std::sqrt(2.0), r3 = 1 / std::sqrt(3.0), r6 = 1 / std::sqrt(6.0);
  expect_vec(c.forward, {-r3, -r3, -r3}, 1e-15);
  expect_vec(c.right, {-r2, r2, 0}, 1e-15);
  expect_vec(c.up, {-r6, -r6, 2 * r6}, 1e-15);
}

TEST(Camera, OrthographicPixelGeometry) {
  const Camera c = ok(CameraConfig{}, kRegion, 128, 64);
  // Image centre (64, 32): the ray through the eye along forward.
  const Ray mid = camera_ray(c, 64, 32);
  expect_vec(mid.origin, c.eye, 1e-14);
  expect_vec(mid.dir, c.forward, 0);
  // Top-left corner: half the height (3) up and half the width (6 * 2 / 2 = 6) left.
  const Ray tl = camera_ray(c, 0, 0);
  expect_vec(tl.origin, c.eye + 3.0 * c.up - 6.0 * c.right, 1e-13);
  // Pixel (0, 0) centre is half a pixel (6 / 64 world units) in from that corner.
  const Ray p00 = pixel_ray(c, 0, 0);
  const double px = 6.0 / 64;
  expect_vec(p00.origin, tl.origin + 0.5 * px * c.right - 0.5 * px * c.up, 1e-13);
  // Parallel rays, perpendicular to the image plane.
  for (int j = 0; j < 64; j += 9)
    for (int i = 0; i < 128; i += 13) {
      const Ray r = pixel_ray(c, i, j);
      expect_vec(r.dir, c.forward, 0);
      EXPECT_NEAR(dot(r.origin - c.eye, c.forward), 0.0, 1e-13);
    }
  // The region centre is at the image centre.
  const Projection p = project(c, c.look_at);
  EXPECT_NEAR(p.px, 64, 1e-12);
  EXPECT_NEAR(p.py, 32, 1e-12);
  EXPECT_NEAR(p.t, 10.2, 1e-13);  // 1.7 diagonals
}

TEST(Camera, ProjectionInvertsTheRay) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (CameraMode mode : {CameraMode::orthographic, CameraMode::perspective}) {
    CameraConfig cfg;
    cfg.mode = mode;
    cfg.fov = 50;
    cfg.position = Vec3{-7, 3, 9};
    cfg.up = Vec3{0.3, 1, 0.2};
    const Camera c = ok(cfg, kRegion, 200, 120);
    for (int k = 0; k < 500; ++k) {
      const double px = 200 * u(rng), py = 120 * u(rng), t = 0.1 + 20 * u(rng);
      const Ray r = camera_ray(c, px, py);
      EXPECT_NEAR(norm(r.dir), 1.0, 1e-15);
      const Projection p = project(c, r.origin + t * r.dir);
      EXPECT_TRUE(p.in_front);
      EXPECT_NEAR(p.px, px, 1e-9);
      EXPECT_NEAR(p.py, py, 1e-9);
      EXPECT_NEAR(p.t, t, 1e-12 * (1 + t));
    }
  }
}

TEST(Camera, PerspectiveFieldOfView) {
  CameraConfig cfg;
  cfg.mode = CameraMode::perspective;
  cfg.fov = 60;
  const Camera c = ok(cfg, kRegion, 160, 80);
  // The ray through the top edge centre is fov/2 off the axis; the left edge centre is
  // atan(tan(30 deg) * aspect) off it.
  const Ray top = camera_ray(c, 80, 0);
  EXPECT_NEAR(std::acos(dot(top.dir, c.forward)), std::numbers::pi / 6, 1e-12);
  EXPECT_GT(dot(top.dir, c.up), 0.0);
  const Ray left = camera_ray(c, 0, 40);
  EXPECT_NEAR(std::acos(dot(left.dir, c.forward)), std::atan(std::tan(std::numbers::pi / 6) * 2), 1e-12);
  EXPECT_LT(dot(left.dir, c.right), 0.0);
  expect_vec(camera_ray(c, 80, 40).origin, c.eye, 0);
  // A point 1 unit ahead and tan(30 deg) up sits on the top edge.
  const Projection p = project(c, c.eye + c.forward + std::tan(std::numbers::pi / 6) * c.up);
  EXPECT_NEAR(p.py, 0.0, 1e-12);
  EXPECT_NEAR(p.px, 80.0, 1e-12);
  // Behind the eye nothing is drawn.
  EXPECT_FALSE(project(c, c.eye - c.forward).in_front);
  for (double bad : {0.0, 180.0, -5.0, 200.0}) {
    cfg.fov = bad;
    const CameraBuild b = make_camera(cfg, kRegion, 16, 16);
    ASSERT_TRUE(b.error) << bad;
    EXPECT_EQ(b.error->key, "render.camera.fov");
  }
  cfg.fov = 179;
  EXPECT_FALSE(make_camera(cfg, kRegion, 16, 16).error);
}

TEST(Camera, UpParallelToTheViewIsAnError) {
  CameraConfig cfg;
  for (Vec3 up : {Vec3{1, 1, 1}, Vec3{-2, -2, -2}, Vec3{1, 1, 1 + 1e-8}, Vec3{0, 0, 0}}) {
    cfg.up = up;
    const CameraBuild b = make_camera(cfg, kRegion, 16, 16);
    ASSERT_TRUE(b.error);
    EXPECT_EQ(b.error->key, "render.camera.up");
  }
  cfg.up = Vec3{1, 1, 1 + 1e-4};  // ~5e-5 rad away: fine
  EXPECT_FALSE(make_camera(cfg, kRegion, 16, 16).error);
}

TEST(Camera, OtherErrorsNameTheirKey) {
  CameraConfig cfg;
  cfg.position = Vec3{1, 2, 2};  // the default look_at
  EXPECT_EQ(make_camera(cfg, kRegion, 16, 16).error->key, "render.camera.position");
  cfg = CameraConfig{};
  cfg.ortho_height = 0.0;
  EXPECT_EQ(make_camera(cfg, kRegion, 16, 16).error->key, "render.camera.ortho_height");
  cfg = CameraConfig{};
  cfg.mode = CameraMode::dome;
  EXPECT_EQ(make_camera(cfg, kRegion, 16, 16).error->key, "render.camera.mode");
  EXPECT_EQ(make_camera(CameraConfig{}, kRegion, 0, 16).error->key, "render.width");
  EXPECT_EQ(make_camera(CameraConfig{}, kRegion, 16, -1).error->key, "render.height");
}

TEST(Camera, MovingViewIsAPurePan) {
  CameraConfig cfg;
  cfg.mode = CameraMode::perspective;
  const Vec3 pan{3, -1, 0.5};
  const Camera a = ok(cfg, kRegion, 64, 64);
  const Camera b = ok(cfg, kRegion, 64, 64, pan);
  expect_vec(b.eye, a.eye + pan, 1e-14);
  expect_vec(b.look_at, a.look_at + pan, 1e-14);
  expect_vec(b.forward, a.forward, 0);
  expect_vec(b.up, a.up, 0);
  // A point carried along with the view stays on the same pixel.
  const Vec3 q{0.3, 3.1, 1.7};
  const Projection pa = project(a, q), pb = project(b, q + pan);
  EXPECT_NEAR(pa.px, pb.px, 1e-10);
  EXPECT_NEAR(pa.py, pb.py, 1e-10);
  // Explicit positions pan too.
  cfg.position = Vec3{10, 0, 0};
  cfg.look_at = Vec3{0, 0, 0};
  expect_vec(ok(cfg, kRegion, 8, 8, pan).eye, Vec3{13, -1, 0.5}, 0);
}

TEST(Camera, OrthographicEyeInsideTheBoxDrawsOnlyAhead) {
  // Box [0,1]^3, eye at x = 0.25 looking +x: rays start on the plane x = 0.25, so each ray
  // through the box covers x in [0.25, 1] only (t in [0, 0.75)); the slab x < 0.25 is not drawn.
  const Box box{{0, 0, 0}, {1, 1, 1}};
  CameraConfig cfg;
  cfg.position = Vec3{0.25, 0.5, 0.5};
  cfg.look_at = Vec3{1, 0.5, 0.5};
  cfg.ortho_height = 0.5;
  const Camera c = ok(cfg, box, 32, 32);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const Ray r = pixel_ray(c, i, j);
      EXPECT_EQ(r.origin[0], 0.25);
      const RaySpan s = intersect_ray_box(r, box);
      ASSERT_TRUE(s.hit);
      EXPECT_EQ(s.t_enter, 0.0);
      EXPECT_NEAR(s.t_exit, 0.75, 1e-15);
    }
  EXPECT_FALSE(project(c, {0.1, 0.5, 0.5}).in_front);
  const Projection ahead = project(c, {0.9, 0.6, 0.5});
  EXPECT_TRUE(ahead.in_front);
  EXPECT_NEAR(ahead.t, 0.65, 1e-15);
}

}  // namespace
}  // namespace helio
