// The OpenCL dome against independent truths:
//  - the double-precision reference (tests/reference/dome_reference) on the same grid: every
//    pixel within 1 LSB except the float-vs-double ties the reference flags (counted, < 1%);
//  - a Gaussian shell centred on the eye, seen the same in every direction: the disk is one
//    colour, the one a 1D front-to-back sum of the analytic profile along a single ray gives;
//  - where a point is seen: a small blob placed in a hand-chosen direction lands on the pixel
//    the azimuthal-equidistant map puts it at, for an upright and a tilted dome;
//  - the clip radius: inside the shell nothing is seen; with the clip off, rays run on to the
//    box and show what lies beyond the clip radius only towards the box corners.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/dome_scene.hpp"

namespace helio::test {
namespace {


void expect_matches_reference(const DomeScene& sc, const char* name) {
  const DomeImage k = render_dome(sc, {sc.field.box});
  ASSERT_TRUE(k.error.empty()) << k.error;
  const reference::DomeRefImage r = render_dome_reference(sc);
  const RefDiff d = compare_dome(k.frame, r);
  std::printf("[dome vs reference] %-36s %s\n", name, d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1) << name << ": " << d.summary();
  EXPECT_LE(d.flagged, sc.size * sc.size / 100) << name;
}

TEST(DomeAccuracy, FourierFieldHemisphere) {
  DomeScene sc;
  sc.field = fourier_field(48);
  expect_matches_reference(sc, "fourier, fov 180");
}

TEST(DomeAccuracy, FourierFieldFullSphereNoClipEyeOffCentre) {
  DomeScene sc;
  sc.field = fourier_field(48);
  sc.camera.dome_fov = 360.0;
  sc.camera.dome_radius = 0.0;
  sc.camera.position = std::array<double, 3>{-0.3, 0.2, 0.35};
  sc.camera.look_at = std::array<double, 3>{0.5, 0.6, 0.2};
  sc.early_term_alpha = 0.95;
  expect_matches_reference(sc, "fourier, fov 360, no clip, tilted");
}

TEST(DomeAccuracy, EyeOutsideTheBox) {
  DomeScene sc;
  sc.field = fourier_field(48);
  sc.camera.dome_fov = 120.0;
  sc.camera.dome_radius = 0.0;
  sc.camera.position = std::array<double, 3>{0.2, -0.1, -1.8};
  expect_matches_reference(sc, "fourier, eye below the box, fov 120");
}

// --- the Gaussian shell around the eye -------------------------------------------------------

constexpr double kShellR = 0.5, kShellW = 0.2;

double shell(double r) { return std::exp(-(r - kShellR) * (r - kShellR) / (kShellW * kShellW)); }

DomeScene shell_scene(std::int64_t n = 64) {
  DomeScene sc;
  const double s = static_cast<double>(n);
  // Cell-centre code coordinates -> world [-1, 1]^3; the eye at the origin.
  sc.field = make_field(CellBox{{0, 0, 0}, {n, n, n}}, 3, [s](double x, double y, double z) {
    const double X = 2 * x / s - 1, Y = 2 * y / s - 1, Z = 2 * z / s - 1;
    return shell(std::sqrt(X * X + Y * Y + Z * Z));
  });
  sc.min = 0.0;
  sc.max = 1.0;
  sc.colormap = "viridis";
  sc.ramp = {{0.0, 0.0}, {0.3, 0.0}, {1.0, 0.08}};  // values below 0.3 are transparent
  sc.samples = 160;
  sc.background = {0.0, 0.0, 0.0};
  return sc;
}

// One ray of the shell, front to back over the lattice k ds < stop, from the analytic profile.
std::array<int, 3> shell_ray_colour(const DomeScene& sc, double ds, double stop) {
  const Colormap* map = find_colormap(sc.colormap);
  const double ds0 = std::sqrt(12.0) / 400.0;  // domain diagonal / 400
  double C[3] = {0, 0, 0}, A = 0;
  for (int k = 0; k * ds < stop; ++k) {
    const double t = std::clamp((shell(k * ds) - sc.min) / (sc.max - sc.min), 0.0, 1.0);
    const Rgb c = evaluate(*map, t);
    const double a = 1.0 - std::pow(1.0 - ramp_alpha(sc.ramp, t), ds / ds0);
    const double w = (1 - A) * a;
    C[0] += w * c.r;
    C[1] += w * c.g;
    C[2] += w * c.b;
    A += w;
  }
  std::array<int, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = static_cast<int>(std::floor(std::clamp(C[c], 0.0, 1.0) * 255 + 0.5));
  return out;
}

// Largest channel difference between the disk's pixels and `rgb`, and between outside pixels
// and the background (which must match exactly).
struct DiskSpread {
  int inside_max = 0, outside_max = 0;
};

DiskSpread disk_spread(const Rgb8Image& img, const std::array<int, 3>& rgb, const std::array<double, 3>& bg) {
  DiskSpread s;
  const int n = static_cast<int>(img.width);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 2.0 * (i + 0.5) / n - 1, v = 1 - 2.0 * (j + 0.5) / n;
      const double q = std::hypot(u, v);
      if (std::abs(q - 1) < 2.0 / n) continue;  // rim pixels straddle the edge
      const std::uint8_t* p = img.pixels.data() + 3 * (static_cast<std::size_t>(j) * n + i);
      for (int c = 0; c < 3; ++c) {
        if (q < 1)
          s.inside_max = std::max(s.inside_max, std::abs(int(p[c]) - rgb[c]));
        else
          s.outside_max = std::max(s.outside_max, std::abs(int(p[c]) - int(std::floor(bg[c] * 255 + 0.5))));
      }
    }
  return s;
}

TEST(DomeAccuracy, GaussianShellIsOneColourMatchingTheAnalyticRay) {
  for (double fov : {180.0, 360.0}) {
    DomeScene sc = shell_scene();
    sc.camera.dome_fov = fov;
    const DomeImage k = render_dome(sc, {sc.field.box});
    ASSERT_TRUE(k.error.empty()) << k.error;
    // Default clip: half the shortest side = 1, so ds = 1 / samples on every ray.
    const std::array<int, 3> expected = shell_ray_colour(sc, 1.0 / sc.samples, 1.0);
    ASSERT_GT(expected[0] + expected[1] + expected[2], 150) << "the shell must be clearly visible";
    const DiskSpread s = disk_spread(k.frame, expected, sc.background);
    std::printf("[dome shell] fov %.0f: analytic ray (%d, %d, %d), disk within %d LSB, outside %d LSB\n", fov,
                expected[0], expected[1], expected[2], s.inside_max, s.outside_max);
    // The kernel samples the trilinear interpolant of a 64^3 grid, the ray the exact profile:
    // their values differ by up to h^2 / 8 * |f''| ~ 6e-3, about 1.5 LSB through the colormap.
    EXPECT_LE(s.inside_max, 2) << "fov " << fov;
    EXPECT_EQ(s.outside_max, 0) << "fov " << fov;

    // The reference on the same grid, and on the analytic field itself.
    const reference::DomeRefImage r = render_dome_reference(sc);
    const RefDiff d = compare_dome(k.frame, r);
    std::printf("[dome shell vs reference] fov %.0f: %s\n", fov, d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << d.summary();
  }
}

TEST(DomeAccuracy, ClipRadiusInsideTheShellShowsNothing) {
  DomeScene sc = shell_scene(32);
  sc.camera.dome_radius = kShellR - 1.5 * kShellW;  // the profile stays below 0.3 (transparent) there
  const DomeImage k = render_dome(sc, {sc.field.box});
  ASSERT_TRUE(k.error.empty()) << k.error;
  const DiskSpread s = disk_spread(k.frame, {0, 0, 0}, sc.background);
  EXPECT_EQ(s.inside_max, 0);
  EXPECT_EQ(s.outside_max, 0);
}

TEST(DomeAccuracy, NoClipRunsOnToTheBoxCorners) {
  // A second shell at r = 1.3: beyond the default clip (1), inside the box only towards its
  // corners (the face centres are at distance 1, the corners at sqrt 3).
  DomeScene sc = shell_scene(48);
  const double s = 48.0;
  sc.field = make_field(CellBox{{0, 0, 0}, {48, 48, 48}}, 3, [s](double x, double y, double z) {
    const double X = 2 * x / s - 1, Y = 2 * y / s - 1, Z = 2 * z / s - 1;
    const double r = std::sqrt(X * X + Y * Y + Z * Z);
    return shell(r) + std::exp(-(r - 1.3) * (r - 1.3) / 0.01);
  });
  sc.step_size = 1.0 / 160;  // one lattice for both runs
  const DomeImage clipped = render_dome(sc, {sc.field.box});
  sc.camera.dome_radius = 0.0;
  const DomeImage open = render_dome(sc, {sc.field.box});
  ASSERT_TRUE(clipped.error.empty() && open.error.empty());
  auto pixel = [](const Rgb8Image& im, double u, double v) {
    const int n = static_cast<int>(im.width);
    const int i = static_cast<int>(std::floor((u + 1) * n / 2)), j = static_cast<int>(std::floor((1 - v) * n / 2));
    const std::uint8_t* p = im.pixels.data() + 3 * (static_cast<std::size_t>(j) * n + i);
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  // Corner (1, 1, 1) from the default dome (zenith +z, up +y, right -x): zenith angle
  // acos(1/sqrt 3), azimuth atan2(up, right) = atan2(1, -1) = 135 degrees; fov 180.
  const double q = std::acos(1 / std::sqrt(3.0)) / (std::numbers::pi / 2);
  const double u = q * std::cos(0.75 * std::numbers::pi), v = q * std::sin(0.75 * std::numbers::pi);
  const auto c_clip = pixel(clipped.frame, u, v), c_open = pixel(open.frame, u, v);
  const int gain = (c_open[0] + c_open[1] + c_open[2]) - (c_clip[0] + c_clip[1] + c_clip[2]);
  std::printf("[dome clip] towards the corner: clipped (%d, %d, %d), no clip (%d, %d, %d)\n", c_clip[0], c_clip[1],
              c_clip[2], c_open[0], c_open[1], c_open[2]);
  EXPECT_GE(gain, 10) << "without the clip the outer shell shows towards the corner";
  // Straight up the ray leaves the box at distance 1, before the outer shell: no change.
  EXPECT_EQ(pixel(clipped.frame, 0.0, 0.0), pixel(open.frame, 0.0, 0.0));
  // With the clip every direction sees the same inner shell.
  const DiskSpread spread = disk_spread(clipped.frame, pixel(clipped.frame, 0.0, 0.0), sc.background);
  EXPECT_LE(spread.inside_max, 2);
}

// --- where things are seen ---------------------------------------------------------------------

// A small blob at eye + 0.6 d; returns the intensity-weighted centre of the lit pixels.
std::array<double, 2> blob_centroid(DomeScene sc, const Vec3& eye, const Vec3& d) {
  const double s = 64.0;
  const Vec3 c = eye + 0.6 * d;
  sc.field = make_field(CellBox{{0, 0, 0}, {64, 64, 64}}, 3, [s, c](double x, double y, double z) {
    const double X = 2 * x / s - 1 - c[0], Y = 2 * y / s - 1 - c[1], Z = 2 * z / s - 1 - c[2];
    return std::exp(-(X * X + Y * Y + Z * Z) / (0.06 * 0.06));
  });
  sc.min = 0.0;
  sc.max = 1.0;
  sc.ramp = {{0.0, 0.0}, {0.2, 0.0}, {1.0, 0.6}};
  sc.background = {0, 0, 0};
  const DomeImage k = render_dome(sc, {sc.field.box});
  EXPECT_TRUE(k.error.empty()) << k.error;
  double wx = 0, wy = 0, w = 0;
  for (int j = 0; j < k.frame.height; ++j)
    for (int i = 0; i < k.frame.width; ++i) {
      const std::uint8_t* p = k.frame.pixels.data() + 3 * (static_cast<std::size_t>(j) * k.frame.width + i);
      const double lum = p[0] + p[1] + p[2];
      wx += lum * (i + 0.5);
      wy += lum * (j + 0.5);
      w += lum;
    }
  EXPECT_GT(w, 0.0);
  return {wx / w, wy / w};
}

TEST(DomeAccuracy, PointsLandWhereTheEquidistantMapPutsThem) {
  DomeScene sc;
  sc.size = 128;
  sc.camera.position = std::array<double, 3>{0.0, 0.0, 0.0};
  // Upright dome (zenith +z, up +y, so right = z x y = -x). Direction at zenith angle 60
  // degrees and azimuth 30 degrees from `right` towards `up`.
  const double th = 60 * std::numbers::pi / 180, ph = 30 * std::numbers::pi / 180;
  const Vec3 right{-1, 0, 0}, up{0, 1, 0}, zen{0, 0, 1};
  const Vec3 d = std::cos(th) * zen + std::sin(th) * (std::cos(ph) * right + std::sin(ph) * up);
  const auto got = blob_centroid(sc, {0, 0, 0}, d);
  const double q = 60.0 / 90.0;  // fov 180: the rim at 90 degrees
  const double px = 64 * (1 + q * std::cos(ph)), py = 64 * (1 - q * std::sin(ph));
  std::printf("[dome map] upright: blob at (%.2f, %.2f), expected (%.2f, %.2f)\n", got[0], got[1], px, py);
  EXPECT_NEAR(got[0], px, 1.0);
  EXPECT_NEAR(got[1], py, 1.0);

  // Tilted dome, fov 240: zenith +x, up +z, so right = x x z = -y. The blob straight along -x
  // (zenith angle 180 > 120) is out of view; one along +y is at zenith angle 90, azimuth 180
  // (-right): disk radius 90 / 120 to the left of centre.
  sc.camera.look_at = std::array<double, 3>{1.0, 0.0, 0.0};
  sc.camera.up = std::array<double, 3>{0.0, 0.0, 1.0};
  sc.camera.dome_fov = 240.0;
  const auto side = blob_centroid(sc, {0, 0, 0}, {0, 1, 0});
  std::printf("[dome map] tilted: blob at (%.2f, %.2f), expected (%.2f, 64)\n", side[0], side[1], 64 * (1 - 0.75));
  EXPECT_NEAR(side[0], 64 * (1 - 0.75), 1.0);
  EXPECT_NEAR(side[1], 64.0, 1.0);
}

}  // namespace
}  // namespace helio::test
