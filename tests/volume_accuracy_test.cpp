// The OpenCL ray-march against the double-precision reference (tests/reference/volume_reference):
// every pixel within 1 LSB, except the few the reference marks as float-vs-double ties
// (a lattice sample within rounding of a boundary, a ray on the spine's edge), whose count
// is bounded and printed.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/volume_scene.hpp"

namespace helio::test {
namespace {

// Ties must stay rare: well under 1% of the image.
void expect_matches_reference(const VolumeScene& sc, WireFormat wire, const char* name) {
  const KernelImage k = render_kernel_whole(sc, wire);
  ASSERT_TRUE(k.error.empty()) << k.error;
  const reference::VolumeRefImage r = render_reference(sc);
  const RefDiff d = compare_to_reference(k.frame, r);
  std::printf("[volume vs reference] %-28s %s, %lld samples\n", name, d.summary().c_str(),
              static_cast<long long>(r.samples_taken));
  EXPECT_LE(d.max_lsb, 1) << name << ": " << d.summary();
  EXPECT_LE(d.flagged, sc.width * sc.height / 200) << name;
}

VolumeScene blobs() {
  VolumeScene sc;
  sc.field = gaussian_blobs(48);
  return sc;
}

TEST(VolumeAccuracy, BlobsOrthographicDefaultView) {
  expect_matches_reference(blobs(), WireFormat::rgba8, "blobs ortho");
}

TEST(VolumeAccuracy, BlobsOrthographicFloatWire) {
  VolumeScene sc = blobs();
  sc.camera.position = std::array<double, 3>{3.0, -1.0, 1.5};
  sc.width = 160;
  expect_matches_reference(sc, WireFormat::rgba16f, "blobs ortho 160x128 rgba16f");
}

TEST(VolumeAccuracy, BlobsPerspectiveEyeOutside) {
  VolumeScene sc = blobs();
  sc.camera.mode = CameraMode::perspective;
  sc.camera.fov = 40.0;
  expect_matches_reference(sc, WireFormat::rgba8, "blobs perspective");
}

TEST(VolumeAccuracy, BlobsPerspectiveEyeInside) {
  VolumeScene sc = blobs();
  sc.camera.mode = CameraMode::perspective;
  sc.camera.position = std::array<double, 3>{0.1, -0.2, 0.05};
  sc.camera.look_at = std::array<double, 3>{-1.0, 0.3, 0.1};
  sc.camera.fov = 70.0;
  sc.ramp = {{0.0, 0.0}, {0.1, 0.0}, {1.0, 0.1}};
  expect_matches_reference(sc, WireFormat::rgba8, "blobs perspective eye inside");
}

TEST(VolumeAccuracy, FourierFieldOrthographic) {
  VolumeScene sc;
  sc.field = fourier_field(40);
  sc.min = -1.0;
  sc.max = 1.0;
  sc.colormap = "inferno";
  sc.ramp = {{0.0, 0.002}, {0.5, 0.004}, {1.0, 0.03}};
  sc.samples = 300;
  expect_matches_reference(sc, WireFormat::rgba8, "fourier ortho");
}

TEST(VolumeAccuracy, FourierFieldPerspectiveCroppedWithSpine) {
  VolumeScene sc;
  sc.field = fourier_field(40);
  sc.min = -1.0;
  sc.max = 1.0;
  sc.colormap = "cmr.ocean";
  sc.ramp = {{0.0, 0.0}, {0.4, 0.003}, {1.0, 0.03}};
  sc.extent.axis[0] = std::array<double, 2>{-0.6, 0.8};
  sc.extent.axis[2] = std::array<double, 2>{-1.0, 0.3};
  sc.camera.mode = CameraMode::perspective;
  sc.spine = true;
  sc.spine_width = 2.5;
  sc.background = {0.15, 0.15, 0.2};
  expect_matches_reference(sc, WireFormat::rgba8, "fourier persp crop spine");
}

TEST(VolumeAccuracy, BlobsSpineOnLightBackground) {
  VolumeScene sc = blobs();
  sc.spine = true;
  sc.spine_width = 3.0;
  sc.background = {0.9, 0.9, 0.85};
  sc.camera.position = std::array<double, 3>{-2.0, 3.0, 1.0};
  expect_matches_reference(sc, WireFormat::rgba8, "blobs ortho spine light bg");
}

}  // namespace
}  // namespace helio::test
