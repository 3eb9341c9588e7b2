// The slice kernel against the double-precision reference, one block, every 2D mode: within
// 1 LSB per channel except at domain edges, where a pixel centre within 1e-4 px of the edge
// may fall on the other side in float.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/slice_support.hpp"

namespace helio::test {
namespace {


// Two Gaussian blobs on a smooth Fourier background, values in about [0, 1.4].
double blobs(double x, double y) {
  const double b1 = std::exp(-((x - 0.3) * (x - 0.3) + (y - 0.8) * (y - 0.8)) / (2 * 0.15 * 0.15));
  const double b2 = 0.7 * std::exp(-((x + 0.4) * (x + 0.4) + (y - 0.4) * (y - 0.4)) / (2 * 0.3 * 0.3));
  return 0.3 + 0.2 * std::sin(2.1 * x + 0.4) * std::cos(3.3 * y - 0.2) + 0.1 * std::cos(5.0 * x + 2.0 * y) + b1 + b2;
}

// A field given in (r, theta): lobes in theta, rings in r; about [0, 1].
double lobes(double r, double theta) {
  return 0.5 + 0.3 * std::cos(2.0 * theta) * std::exp(-(r - 2.0) * (r - 2.0)) + 0.2 * std::sin(3.0 * r) * std::sin(theta);
}

SliceCase flat_case() {
  SliceCase c;
  c.grid.resolution = {96, 64};
  c.grid.extent = {{-1.0, 2.0}, {0.0, 1.5}};
  c.render.width = 200;
  c.render.height = 160;
  c.field = blobs;
  c.min = 0.0;
  c.max = 1.4;
  return c;
}

SliceCase spherical_case(Metric m, double r_lo, double r_hi, int size) {
  SliceCase c;
  c.grid.metric = m;
  c.grid.resolution = {64, 48};
  c.grid.extent = {{r_lo, r_hi}};
  c.render.width = size;
  c.render.height = size;
  c.field = lobes;
  c.min = 0.0;
  c.max = 1.0;
  return c;
}

TEST(SliceAccuracy, Cartesian) { expect_matches_reference(flat_case(), "cartesian"); }

TEST(SliceAccuracy, CartesianCroppedLogDiverging) {
  SliceCase c = flat_case();
  c.render.extent.axis[0] = std::array<double, 2>{-0.5, 0.7};
  c.render.extent.axis[1] = std::array<double, 2>{0.2, 1.4};
  c.colormap = "cool2warm";  // 33 anchors: the 256-entry LUT is not the table itself
  c.log = true;
  c.min = 0.05;
  c.max = 1.5;
  c.render.width = 150;
  c.render.height = 210;
  expect_matches_reference(c, "cartesian cropped, log, cool2warm");
}

TEST(SliceAccuracy, CartesianRgba16f) {
  SliceCase c = flat_case();
  c.render.wire = WireFormat::rgba16f;
  c.colormap = "cmr.fusion";
  // fusion has 511 entries: a LUT of 1021 = 2 * 510 + 1 holds every one of them, so the LUT
  // adds no error of its own. (At the default 256 the LUT's straight segments cut the
  // table's corners by up to ~1 LSB, which is the transfer function's tabulation, not the
  // kernel: measured 11 px at 2 LSB of 20000 with rgba8.)
  c.render.n_lut = 1021;
  expect_matches_reference(c, "cartesian rgba16f, fusion");
}

TEST(SliceAccuracy, SphericalMirror) {
  expect_matches_reference(spherical_case(Metric::spherical, 0.5, 4.0, 192), "spherical mirror");
}

TEST(SliceAccuracy, SphericalHalfDisk) {
  SliceCase c = spherical_case(Metric::spherical, 0.5, 4.0, 0);
  c.render.mirror = false;
  c.render.width = 120;
  c.render.height = 240;
  expect_matches_reference(c, "spherical half disk");
}

TEST(SliceAccuracy, SphericalFromTheOriginOddWidth) {
  // r_min = 0 and an odd width: a column of pixel centres lies exactly on the axis X = 0.
  SliceCase c = spherical_case(Metric::spherical, 0.0, 3.0, 0);
  c.render.width = 181;
  c.render.height = 181;
  expect_matches_reference(c, "spherical r from 0, odd width");
}

TEST(SliceAccuracy, SphericalPartialThetaAndCrop) {
  SliceCase c = spherical_case(Metric::spherical, 0.5, 4.0, 0);
  c.grid.extent = {{0.5, 4.0}, {0.2, 2.9}};  // the grid leaves out cones around both poles
  c.render.extent.axis[0] = std::array<double, 2>{1.0, 3.5};
  c.render.extent.axis[1] = std::array<double, 2>{0.3, 1.2};
  c.render.width = 200;
  c.render.height = 150;
  expect_matches_reference(c, "spherical partial theta, cropped");
}

TEST(SliceAccuracy, QSpherical) {
  SliceCase c = spherical_case(Metric::qspherical, 1.0, 30.0, 200);
  c.grid.qsph_h = 0.3;
  c.grid.qsph_r0 = 0.0;
  c.field = [](double r, double th) { return lobes(0.25 * r, th); };
  expect_matches_reference(c, "qspherical h=0.3");
}

TEST(SliceAccuracy, KerrSchildGridInsideHorizon) {
  SliceCase c = spherical_case(Metric::kerr_schild, 1.0, 8.0, 192);  // r_h = 1.436 at a = 0.9
  c.grid.ks_a = 0.9;
  const Accuracy a = expect_matches_reference(c, "kerr_schild a=0.9, r from 1.0");
  EXPECT_GT(a.drawn, 0);
}

TEST(SliceAccuracy, KerrSchildOutsideHorizon) {
  SliceCase c = spherical_case(Metric::kerr_schild, 2.0, 8.0, 192);
  c.grid.ks_a = 0.9;
  expect_matches_reference(c, "kerr_schild a=0.9, r from 2.0");
}

TEST(SliceAccuracy, QKerrSchild) {
  SliceCase c = spherical_case(Metric::qkerr_schild, 1.2, 20.0, 192);
  c.grid.ks_a = 0.9;
  c.grid.qsph_h = 0.3;
  c.field = [](double r, double th) { return lobes(0.3 * r, th); };
  expect_matches_reference(c, "qkerr_schild a=0.9 h=0.3");
}

TEST(SliceAccuracy, KerrSchild0) {
  expect_matches_reference(spherical_case(Metric::kerr_schild_0, 0.5, 6.0, 160), "kerr_schild_0");
}

SliceCase dome_case(DomeProjection p, double fov) {
  SliceCase c;
  c.grid.resolution = {64, 96};
  c.grid.extent = {{-1.0, 1.0}, {-1.5, 1.5}};
  c.render.width = 192;
  c.render.height = 192;
  c.render.dome.enable = true;
  c.render.dome.projection = p;
  c.render.dome.fov = fov;
  c.field = [](double x, double y) { return blobs(0.8 * x, 0.5 * y + 0.6); };
  c.min = 0.0;
  c.max = 1.4;
  return c;
}

TEST(SliceAccuracy, DomeEquidistant) { expect_matches_reference(dome_case(DomeProjection::equidistant, 180.0), "dome equidistant 180"); }
TEST(SliceAccuracy, DomeGnomonic) { expect_matches_reference(dome_case(DomeProjection::gnomonic, 120.0), "dome gnomonic 120"); }
TEST(SliceAccuracy, DomeStereographic) { expect_matches_reference(dome_case(DomeProjection::stereographic, 180.0), "dome stereographic 180"); }
TEST(SliceAccuracy, DomeOrthographic) { expect_matches_reference(dome_case(DomeProjection::orthographic, 150.0), "dome orthographic 150"); }

TEST(SliceAccuracy, DomeOffCentreCutoutLeavingTheDomain) {
  SliceCase c = dome_case(DomeProjection::stereographic, 140.0);
  c.render.dome.center = std::array<double, 2>{0.4, -0.9};
  c.render.dome.radius = 0.9;  // reaches past x = 1 and y = -1.5: those parts stay background
  expect_matches_reference(c, "dome off-centre, past the edges");
}

TEST(SliceAccuracy, SphericalDome) {
  SliceCase c = spherical_case(Metric::spherical, 0.2, 3.0, 160);
  c.render.dome.enable = true;
  expect_matches_reference(c, "spherical dome");
}

TEST(SliceAccuracy, QSphericalDomeWithoutMirrorStillFullDisk) {
  SliceCase c = spherical_case(Metric::qspherical, 1.0, 30.0, 160);
  c.grid.qsph_h = 0.3;
  c.render.mirror = false;
  c.render.dome.enable = true;
  c.field = [](double r, double th) { return lobes(0.25 * r, th); };
  const Prepared p = prepare(c);
  EXPECT_TRUE(p.view.mirror);
  expect_matches_reference(c, "qspherical dome");
}

}  // namespace
}  // namespace helio::test
