#include "sim_side/geometry/dome_footprint.hpp"

#include <gtest/gtest.h>

#include <random>

namespace helio {
namespace {

DomeCamera camera(double fov, double clip, const Vec3& eye, const Vec3& look_at, int n = 96) {
  CameraConfig c;
  c.mode = CameraMode::dome;
  c.dome_fov = fov;
  c.dome_radius = clip;
  c.position = eye;
  c.look_at = look_at;
  const DomeCameraBuild b = make_dome_camera(c, Box{{-1, -1, -1}, {1, 1, 1}}, n, n);
  EXPECT_FALSE(b.error);
  return b.camera;
}

bool inside(const proto::PixelBox& b, int i, int j) {
  return i >= static_cast<int>(b.x0) && i < static_cast<int>(b.x1()) && j >= static_cast<int>(b.y0) &&
         j < static_cast<int>(b.y1());
}

// Every pixel whose ray meets the box before the clip lies in the footprint. Returns how many
// pixels see the box (to check the test is not vacuous).
int check_conservative(const DomeCamera& cam, const Box& box) {
  const proto::PixelBox fp = dome_footprint(cam, box);
  int seen = 0;
  for (int j = 0; j < cam.height; ++j)
    for (int i = 0; i < cam.width; ++i) {
      const auto r = dome_pixel_ray(cam, i, j);
      if (!r) continue;
      const RaySpan s = intersect_ray_box(*r, box);
      if (!s.hit || (cam.clip_radius > 0 && s.t_enter >= cam.clip_radius)) continue;
      ++seen;
      EXPECT_TRUE(inside(fp, i, j)) << "pixel (" << i << ", " << j << ") sees the box but lies outside ["
                                    << fp.x0 << ", " << fp.x1() << ") x [" << fp.y0 << ", " << fp.y1() << ")";
    }
  return seen;
}

TEST(DomeFootprint, HoldsEveryPixelThatSeesTheBox) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0), S(0.05, 0.8);
  int non_vacuous = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double fov = trial % 3 == 0 ? 360.0 : trial % 3 == 1 ? 180.0 : 100.0;
    const Vec3 eye{0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng)};
    const Vec3 look = eye + Vec3{U(rng), U(rng), U(rng) + 0.2};
    const DomeCamera cam = camera(fov, trial % 2 ? 0.0 : 1.2, eye, look, 64);
    const Vec3 c{1.5 * U(rng), 1.5 * U(rng), 1.5 * U(rng)};
    const Vec3 h{S(rng), S(rng), S(rng)};
    const Box box{c - h, c + h};
    if (::testing::Test::HasFailure()) break;
    non_vacuous += check_conservative(cam, box) > 0;
  }
  EXPECT_GT(non_vacuous, 20);
}

TEST(DomeFootprint, WholeFrameWithTheEyeInsideAndNothingBeyondTheClip) {
  const DomeCamera cam = camera(180, 0.5, {0, 0, 0}, {0, 0, 1});
  const proto::PixelBox all = dome_footprint(cam, Box{{-0.2, -0.2, -0.2}, {0.3, 0.3, 0.3}});
  EXPECT_EQ(all, (proto::PixelBox{0, 0, 96, 96}));
  // The eye on the box's face counts as inside.
  EXPECT_EQ(dome_footprint(cam, Box{{0, 0, 0}, {0.3, 0.3, 0.3}}), (proto::PixelBox{0, 0, 96, 96}));
  // Nearest point at distance 0.6 > clip 0.5.
  EXPECT_TRUE(dome_footprint(cam, Box{{0.6, -0.1, -0.1}, {0.9, 0.1, 0.1}}).empty());
}

TEST(DomeFootprint, NothingOutsideTheFieldOfView) {
  // fov 180: a box straight below the eye is behind the horizon.
  const DomeCamera cam = camera(180, 0.0, {0, 0, 0}, {0, 0, 1});
  EXPECT_TRUE(dome_footprint(cam, Box{{-0.1, -0.1, -0.9}, {0.1, 0.1, -0.5}}).empty());
  // With fov 360 the same box wraps around the nadir: the centred square of the rim.
  const DomeCamera full = camera(360, 0.0, {0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(dome_footprint(full, Box{{-0.1, -0.1, -0.9}, {0.1, 0.1, -0.5}}), (proto::PixelBox{0, 0, 96, 96}));
  check_conservative(full, Box{{-0.1, -0.1, -0.9}, {0.1, 0.1, -0.5}});
}

TEST(DomeFootprint, SmallDistantBoxGetsASmallFootprint) {
  const DomeCamera cam = camera(180, 0.0, {0, 0, 0}, {0, 0, 1});
  // Around the zenith: the centred square of the cone's outer radius.
  const Box up{{-0.05, -0.05, 0.9}, {0.05, 0.05, 1.0}};
  const proto::PixelBox a = dome_footprint(cam, up);
  EXPECT_LT(a.area(), 96u * 96u / 50);
  EXPECT_GT(check_conservative(cam, up), 0);
  // Off to the side at 45 degrees towards +x (left of centre: right = -x).
  const Box side{{0.6, -0.05, 0.6}, {0.7, 0.05, 0.7}};
  const proto::PixelBox b = dome_footprint(cam, side);
  EXPECT_LT(b.area(), 96u * 96u / 50);
  EXPECT_LT(b.x1(), 48u);
  EXPECT_GT(check_conservative(cam, side), 0);
}

}  // namespace
}  // namespace helio
