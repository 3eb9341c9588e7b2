#include "sim_side/geometry/dome_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace helio {
namespace {


CameraConfig dome_config() {
  CameraConfig c;
  c.mode = CameraMode::dome;
  return c;
}

const Box kDomain{{-1.0, -2.0, 0.0}, {3.0, 2.0, 1.0}};

void expect_vec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

TEST(DomeCamera, DefaultsEyeAtDomainCentreZenithUpAndClip) {
  const DomeCameraBuild b = make_dome_camera(dome_config(), kDomain, 64, 64);
  ASSERT_FALSE(b.error) << b.error->message;
  const DomeCamera& c = b.camera;
  expect_vec(c.eye, {1.0, 0.0, 0.5});
  expect_vec(c.zenith, {0, 0, 1});
  expect_vec(c.up, {0, 1, 0});
  expect_vec(c.right, {-1, 0, 0});  // zenith x up, as the perspective camera's forward x up
  EXPECT_DOUBLE_EQ(c.clip_radius, 0.5);  // half of the shortest side (z: 1)
  EXPECT_DOUBLE_EQ(c.half_fov, std::numbers::pi / 2);
}

TEST(DomeCamera, UpIsMadePerpendicularToTheZenithAndPanMovesTheEye) {
  CameraConfig cfg = dome_config();
  cfg.position = std::array<double, 3>{0.0, 0.0, 0.0};
  cfg.look_at = std::array<double, 3>{2.0, 0.0, 0.0};  // zenith +x
  cfg.up = std::array<double, 3>{1.0, 0.0, 1.0};        // tilted towards the zenith
  cfg.dome_radius = 0.0;
  const DomeCameraBuild b = make_dome_camera(cfg, kDomain, 32, 32, {0.5, 0.25, 0.0});
  ASSERT_FALSE(b.error) << b.error->message;
  expect_vec(b.camera.zenith, {1, 0, 0});
  expect_vec(b.camera.up, {0, 0, 1});
  expect_vec(b.camera.right, {0, -1, 0});
  expect_vec(b.camera.eye, {0.5, 0.25, 0.0});
  EXPECT_EQ(b.camera.clip_radius, 0.0);
}

TEST(DomeCamera, DefaultUpFallsBackWhenTheZenithLiesAlongY) {
  CameraConfig cfg = dome_config();
  cfg.look_at = std::array<double, 3>{1.0, 5.0, 0.5};  // straight along +y from the centre
  const DomeCameraBuild b = make_dome_camera(cfg, kDomain, 16, 16);
  ASSERT_FALSE(b.error) << b.error->message;
  expect_vec(b.camera.up, {0, 0, 1});
}

TEST(DomeCamera, RejectsBadInputNamingTheKey) {
  auto key_of = [](const CameraConfig& c, int w, int h) {
    const DomeCameraBuild b = make_dome_camera(c, kDomain, w, h);
    return b.error ? b.error->key : std::string("none");
  };
  EXPECT_EQ(key_of(dome_config(), 64, 48), "render.camera.mode");  // not square
  {
    const DomeCameraBuild b = make_dome_camera(dome_config(), kDomain, 64, 48);
    ASSERT_TRUE(b.error);
    EXPECT_NE(b.error->message.find("square"), std::string::npos);
    EXPECT_NE(b.error->message.find("64"), std::string::npos);
    EXPECT_NE(b.error->message.find("48"), std::string::npos);
  }
  EXPECT_EQ(key_of(dome_config(), 0, 0), "render.camera.mode");
  CameraConfig c = dome_config();
  c.mode = CameraMode::perspective;
  EXPECT_EQ(key_of(c, 8, 8), "render.camera.mode");
  for (double fov : {0.0, -10.0, 360.5, std::nan("")}) {
    c = dome_config();
    c.dome_fov = fov;
    EXPECT_EQ(key_of(c, 8, 8), "render.camera.dome_fov") << fov;
  }
  c = dome_config();
  c.dome_fov = 360.0;
  EXPECT_EQ(key_of(c, 8, 8), "none");
  c = dome_config();
  c.dome_radius = -1.0;
  EXPECT_EQ(key_of(c, 8, 8), "render.camera.dome_radius");
  c.dome_radius = INFINITY;
  EXPECT_EQ(key_of(c, 8, 8), "render.camera.dome_radius");
  c = dome_config();
  c.position = std::array<double, 3>{0.0, 0.0, 0.0};
  c.look_at = std::array<double, 3>{0.0, 0.0, 0.0};
  EXPECT_EQ(key_of(c, 8, 8), "render.camera.look_at");
  c = dome_config();
  c.up = std::array<double, 3>{0.0, 0.0, -2.0};  // parallel to the default zenith
  EXPECT_EQ(key_of(c, 8, 8), "render.camera.up");
  c.up = std::array<double, 3>{0.0, 0.0, 0.0};
  EXPECT_EQ(key_of(c, 8, 8), "render.camera.up");
  c = dome_config();
  c.position = std::array<double, 3>{NAN, 0.0, 0.0};
  EXPECT_EQ(key_of(c, 8, 8), "render.camera.position");
}

TEST(DomeCamera, DirectionsFollowTheEquidistantMap) {
  CameraConfig cfg = dome_config();
  cfg.dome_fov = 360.0;
  const DomeCamera c = make_dome_camera(cfg, kDomain, 100, 100).camera;
  // Centre: the zenith. Right edge middle (u = 1, v = 0): zenith angle 180, the nadir.
  expect_vec(*dome_direction(c, 50, 50), {0, 0, 1});
  expect_vec(*dome_direction(c, 100, 50), {0, 0, -1}, 1e-12);
  // Half way to the top (v = 1/2): zenith angle 90 towards up (+y).
  expect_vec(*dome_direction(c, 50, 25), {0, 1, 0}, 1e-12);
  // Half way to the left (u = -1/2): 90 degrees towards -right = +x.
  expect_vec(*dome_direction(c, 25, 50), {1, 0, 0}, 1e-12);
  // A corner lies outside the disk.
  EXPECT_FALSE(dome_direction(c, 1, 1));
  EXPECT_FALSE(dome_pixel_ray(c, 0, 0));
  ASSERT_TRUE(dome_pixel_ray(c, 50, 50));
}

TEST(DomeCamera, ProjectInvertsDirection) {
  CameraConfig cfg = dome_config();
  cfg.dome_fov = 220.0;
  cfg.look_at = std::array<double, 3>{2.0, 1.0, 2.0};
  cfg.up = std::array<double, 3>{0.0, 0.0, 1.0};
  const DomeCamera c = make_dome_camera(cfg, kDomain, 90, 90).camera;
  for (double px : {3.3, 20.0, 45.0, 61.7, 88.0})
    for (double py : {5.5, 30.0, 45.0, 70.2}) {
      const auto d = dome_direction(c, px, py);
      if (!d) continue;
      const auto p = dome_project(c, c.eye + 2.5 * *d);
      ASSERT_TRUE(p);
      EXPECT_NEAR(p->px, px, 1e-9);
      EXPECT_NEAR(p->py, py, 1e-9);
      EXPECT_NEAR(p->distance, 2.5, 1e-12);
    }
  EXPECT_FALSE(dome_project(c, c.eye));
  EXPECT_FALSE(dome_project(c, c.eye - 3.0 * c.zenith));  // the nadir has no azimuth
}

}  // namespace
}  // namespace helio
