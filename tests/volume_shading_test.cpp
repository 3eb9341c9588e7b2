// Headlight shading ([render.volume] shading): the kernel against the double reference that
// lights every sample by the same rule (kernels/shade.cl), in both cameras and with the eye
// inside the box; N blocks against one (the gradient reads the ghost layer, so the seams must
// not show); skipping against none; and that it changes the picture at all.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/volume_scene.hpp"

namespace helio::test {
namespace {

// Shells of a smooth field: bands of opacity, where shading shows what it is for. The field
// has no flat spots where the bands lie, so the gradient's direction is well defined there
// (where it vanishes a float and a double gradient may point anywhere).
VolumeScene shell_scene() {
  VolumeScene sc;
  sc.field = gaussian_blobs(40);
  sc.min = 0.0;
  sc.max = 1.0;
  sc.colormap = "viridis";
  sc.ramp = {{0.0, 0.0}, {0.2, 0.0}, {0.3, 0.5}, {0.4, 0.0}, {0.55, 0.0}, {0.65, 0.8}, {0.75, 0.0}};
  sc.samples = 200;
  sc.shading = true;
  return sc;
}

void expect_matches_reference(const VolumeScene& sc, const char* name) {
  const KernelImage k = render_kernel_whole(sc, WireFormat::rgba16f);
  ASSERT_TRUE(k.error.empty()) << k.error;
  const RefDiff d = compare_to_reference(k.frame, render_reference(sc));
  std::printf("[shaded vs reference] %-28s %s\n", name, d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1) << name << ": " << d.summary();
}

TEST(Shading, MatchesTheDoubleReference) {
  expect_matches_reference(shell_scene(), "shells, ortho");
  VolumeScene sc = shell_scene();
  sc.camera.mode = CameraMode::perspective;
  sc.camera.position = std::array<double, 3>{2.6, -2.0, 1.7};
  sc.camera.fov = 40.0;
  expect_matches_reference(sc, "shells, persp");
  sc.camera.position = std::array<double, 3>{0.1, -0.2, 0.05};  // the eye inside the box
  sc.camera.look_at = std::array<double, 3>{-1.0, 0.3, 0.1};
  sc.camera.fov = 70.0;
  expect_matches_reference(sc, "shells, eye inside");
  sc = shell_scene();
  sc.ambient = 0.0;
  sc.diffuse = 1.0;
  sc.specular = 0.6;
  sc.shininess = 40.0;
  expect_matches_reference(sc, "bright highlights");
  // The kernel takes a whole shininess by squaring (every bit of 128 among them) and any
  // other through exp2 and log2.
  sc.shininess = 128.0;
  expect_matches_reference(sc, "bright highlights, shininess 128");
  sc.shininess = 12.5;
  expect_matches_reference(sc, "bright highlights, shininess 12.5");
}

TEST(Shading, SplitsEqualTheSingleBlock) {
  for (const bool perspective : {false, true}) {
    VolumeScene sc = shell_scene();
    if (perspective) {
      sc.camera.mode = CameraMode::perspective;
      sc.camera.position = std::array<double, 3>{2.8, -2.1, 1.9};
      sc.camera.fov = 45.0;
    }
    sc.early_term_alpha = 1.0;  // a block stops on its own alpha only
    expect_splits_match_one_block(sc, perspective ? "shaded seamless, persp" : "shaded seamless, ortho");
  }
}

TEST(Shading, SkippingChangesNoBitAndTheLightDoes) {
  VolumeScene sc = shell_scene();
  const KernelImage skip = render_kernel_whole(sc, WireFormat::rgba16f, true);
  const KernelImage all = render_kernel_whole(sc, WireFormat::rgba16f, false);
  ASSERT_TRUE(skip.error.empty() && all.error.empty());
  EXPECT_EQ(skip.frame.pixels, all.frame.pixels);
  sc.shading = false;
  const KernelImage flat = render_kernel_whole(sc, WireFormat::rgba16f);
  const ImageDiff d = compare(flat.frame, skip.frame);
  EXPECT_GT(d.max_lsb, 20) << "shading left the picture alike: " << d.summary();
}

}  // namespace
}  // namespace helio::test
