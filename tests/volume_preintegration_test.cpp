// Pre-integrated marches ([render.volume] preintegrate): the kernels (volume and dome) against
// the double references that integrate every segment from the exact transfer function;
// splits against the single block; skipping against none; and what it is for: a steep
// transfer function drawn from few samples, against the converged integral.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <limits>

#include "tests/dome_scene.hpp"
#include "tests/volume_scene.hpp"

namespace helio::test {
namespace {

// A field filling the box and a narrow band of opacity (an iso-surface of sorts): what a
// point-sampled march steps over between samples. The ramp's corners sit on LUT entries (k /
// 255), so the 256-entry LUT holds it exactly and what is measured is the march: a corner
// between entries is cut by the LUT's interpolation, which a long step then multiplies
// (render.n_lut is that knob).
VolumeScene steep_scene() {
  VolumeScene sc;
  sc.field = fourier_field(40);
  sc.min = -1.0;
  sc.max = 1.0;
  sc.colormap = "inferno";
  sc.ramp = {{0.0, 0.0}, {140 / 255.0, 0.0}, {148 / 255.0, 0.6}, {158 / 255.0, 0.0}, {204 / 255.0, 0.0}, {1.0, 0.08}};
  sc.samples = 150;
  sc.preintegrate = true;
  return sc;
}

// The table is bilinear between its nodes; where a ramp corner lies inside a cell of it, and
// one end of a step sits on the transparent side, the integral starts quadratically and the
// interpolation linearly: a few LSB at the edge of a steep band (a corner between LUT entries
// costs the point-sampled march as much). `steep_lsb` bounds those pixels, at most 1 in 200.
void expect_matches_reference(const VolumeScene& sc, const char* name, WireFormat wire = WireFormat::rgba16f,
                              int steep_lsb = 1) {
  const KernelImage k = render_kernel_whole(sc, wire);
  ASSERT_TRUE(k.error.empty()) << k.error;
  const reference::VolumeRefImage r = render_reference(sc);
  const RefDiff d = compare_to_reference(k.frame, r);
  std::printf("[preintegrated vs reference] %-30s %s\n", name, d.summary().c_str());
  EXPECT_LE(d.max_lsb, steep_lsb) << name << ": " << d.summary();
  EXPECT_LE(d.at_2 + d.over_2, sc.width * sc.height / 200) << name << ": " << d.summary();
  EXPECT_LE(d.flagged, sc.width * sc.height / 200) << name;
}

TEST(Preintegrated, MatchesTheDoubleReference) {
  expect_matches_reference(steep_scene(), "steep band, ortho", WireFormat::rgba16f, 4);
  {
    VolumeScene sc = steep_scene();
    sc.camera.mode = CameraMode::perspective;
    sc.camera.position = std::array<double, 3>{0.1, -0.2, 0.05};
    sc.camera.look_at = std::array<double, 3>{-1.0, 0.3, 0.1};
    sc.camera.fov = 70.0;
    expect_matches_reference(sc, "steep band, persp eye inside", WireFormat::rgba16f, 4);
  }
  {
    VolumeScene sc;
    sc.field = gaussian_blobs(48);
    sc.preintegrate = true;
    sc.spine = true;
    expect_matches_reference(sc, "blobs with spine, rgba8", WireFormat::rgba8);
  }
  {
    // Log scale over a field with values <= 0 (they count as below min), and cells that are
    // not finite: every segment touching one composites nothing, in both renderers.
    VolumeScene sc = steep_scene();
    for (float& v : sc.field.values) v = v - 0.2f;
    sc.log = true;
    sc.min = 1e-3;
    sc.max = 0.8;
    sc.ramp = {{0.0, 0.0}, {153 / 255.0, 0.0}, {178 / 255.0, 0.4}, {1.0, 0.1}};
    expect_matches_reference(sc, "log, values <= 0");
    sc.field.values[sc.field.values.size() / 2 + 17] = std::numeric_limits<float>::quiet_NaN();
    sc.field.values[777] = std::numeric_limits<float>::infinity();
    expect_matches_reference(sc, "log, values <= 0, NaN and inf");
  }
}

// The blocks cut the steps at their faces and each integrates its part; the single block
// integrates the whole step. Within an LSB on the float wire.
TEST(Preintegrated, SplitsEqualTheSingleBlock) {
  for (const bool perspective : {false, true}) {
    VolumeScene sc = steep_scene();
    if (perspective) {
      sc.camera.mode = CameraMode::perspective;
      sc.camera.position = std::array<double, 3>{2.8, -2.1, 1.9};
      sc.camera.fov = 45.0;
    } else {
      sc.camera.position = std::array<double, 3>{-3.0, 2.2, 1.3};
    }
    sc.early_term_alpha = 1.0;  // a block stops on its own alpha only
    expect_splits_match_one_block(sc, perspective ? "preintegrated seamless, persp" : "preintegrated seamless, ortho");
  }
}

// A segment between two samples of one transparent stretch is exactly zero, and every other
// segment is computed the same whichever span of the walk asks for it: the tiles are the
// same bits with skipping and without.
TEST(Preintegrated, SkippingChangesNoBit) {
  VolumeScene sc;
  sc.field = clipped_blobs(64, {18, 22, 20}, {45, 40, 36}, 64.0, 10.0);
  sc.ramp = {{0.0, 0.0}, {0.3, 0.0}, {0.35, 0.5}, {0.4, 0.0}, {1.0, 0.2}};
  sc.preintegrate = true;
  sc.samples = 120;  // steps longer than a cell: a step can cross a visible brick unsampled
  for (const bool perspective : {false, true}) {
    sc.camera.mode = perspective ? CameraMode::perspective : CameraMode::orthographic;
    sc.camera.position = perspective ? std::array<double, 3>{0.45, 0.5, 0.55} : std::array<double, 3>{-0.6, 1.7, 1.3};
    const auto boxes = split_at(sc.field.box, {{{32}, {}, {20}}});
    const KernelImage on = render_kernel(sc, boxes, WireFormat::rgba16f, true);
    const KernelImage off = render_kernel(sc, boxes, WireFormat::rgba16f, false);
    ASSERT_TRUE(on.error.empty()) << on.error;
    ASSERT_EQ(on.tiles.size(), off.tiles.size());
    int drawn = 0;
    for (std::size_t i = 0; i < on.tiles.size(); ++i) {
      EXPECT_EQ(on.tiles[i].pixels, off.tiles[i].pixels) << (perspective ? "persp" : "ortho") << ", tile " << i;
      drawn += !on.tiles[i].pixels.empty();
    }
    EXPECT_GT(drawn, 0);
  }
}

// A constant field in closed form: a ray's colour is c (1 - (1 - alpha)^(L / ds0)) for its path
// length L through the box, whatever the steps; the point-sampled march, whose samples cover
// the path only to a step, is off by up to a step's opacity at the box's faces.
TEST(Preintegrated, AConstantFieldIsTheClosedForm) {
  VolumeScene sc;
  sc.field = make_field(CellBox{{0, 0, 0}, {32, 32, 32}}, 3, [](double, double, double) { return 0.6; });
  sc.ramp = {{0.0, 0.0}, {1.0, 0.05}};
  sc.samples = 60;
  sc.early_term_alpha = 1.0;  // long rays here reach 0.99
  sc.preintegrate = true;
  const KernelImage k = render_kernel_whole(sc, WireFormat::rgba16f);
  ASSERT_TRUE(k.error.empty()) << k.error;
  const Camera cam = sc.resolved_camera();
  const reference::VolumeRefCamera rc = ref_camera(cam);
  const double tan_half = std::tan(cam.fov_deg * 3.141592653589793 / 360.0);
  const Rgb c = evaluate(*find_colormap(sc.colormap), 0.6);
  const double alpha = ramp_alpha(sc.ramp, 0.6), ds0 = box_diagonal(sc.domain()) / 400.0;
  int worst = 0, inside = 0;
  for (int j = 0; j < sc.height; ++j)
    for (int i = 0; i < sc.width; ++i) {
      double t0 = 0, t1 = 0;
      const double L = reference::clip(reference::camera_ray(rc, tan_half, i, j), sc.region(), t0, t1) ? t1 - t0 : 0.0;
      inside += L > 0.0;
      const double a = corrected_alpha(alpha, L / ds0);
      const double want[3] = {c.r * a, c.g * a, c.b * a};
      for (int ch = 0; ch < 3; ++ch) {
        worst = std::max(worst, std::abs(static_cast<int>(k.frame.pixels[3 * (static_cast<std::size_t>(j) * sc.width + i) + ch]) -
                                         static_cast<int>(reference::to8(want[ch]))));
      }
    }
  std::printf("[preintegrated] constant field against the closed form: max %d LSB over %d pixels in the box\n", worst,
              inside);
  EXPECT_GT(inside, sc.width * sc.height / 4);
  EXPECT_LE(worst, 1);
}

struct Error {
  int max_lsb = 0;
  double rmse = 0;
};
Error error_against(const Rgb8Image& k, const reference::VolumeRefImage& truth) {
  Error e;
  EXPECT_EQ(k.pixels.size(), truth.rgb8.size());
  double sq = 0;
  for (std::size_t i = 0; i < k.pixels.size() && i < truth.rgb8.size(); ++i) {
    const int d = std::abs(static_cast<int>(k.pixels[i]) - static_cast<int>(truth.rgb8[i]));
    e.max_lsb = std::max(e.max_lsb, d);
    sq += static_cast<double>(d) * d;
  }
  e.rmse = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(1, k.pixels.size())));
  return e;
}

// What it is for. The truth is the double reference at 4000 samples, pre-integrated (at that
// step the value is linear between samples to far below an LSB, and the box's faces cut the
// first and last step exactly); at a few hundred samples the point-sampled march aliases
// the band, and the pre-integrated one does not.
TEST(Preintegrated, ASteepRampNeedsFewerSamples) {
  VolumeScene sc = steep_scene();
  sc.early_term_alpha = 1.0;  // rays stop where the step count puts them otherwise
  sc.samples = 4000;
  const reference::VolumeRefImage truth = render_reference(sc);
  Error point_at[2], pi_at[2];
  const int samples[2] = {100, 400};
  for (int i = 0; i < 2; ++i) {
    sc.samples = samples[i];
    sc.preintegrate = false;
    point_at[i] = error_against(render_kernel_whole(sc, WireFormat::rgba16f).frame, truth);
    sc.preintegrate = true;
    pi_at[i] = error_against(render_kernel_whole(sc, WireFormat::rgba16f).frame, truth);
    std::printf("[preintegrated] steep band at %d samples vs 4000-sample truth: point max %d LSB, RMSE %.3f | "
                "preintegrated max %d LSB, RMSE %.3f\n",
                samples[i], point_at[i].max_lsb, point_at[i].rmse, pi_at[i].max_lsb, pi_at[i].rmse);
  }
  EXPECT_LE(pi_at[1].max_lsb, 2);
  EXPECT_LT(pi_at[1].rmse, 0.5);
  EXPECT_LT(pi_at[0].rmse, point_at[1].rmse) << "100 pre-integrated samples beat 400 point samples";
  EXPECT_GT(point_at[1].max_lsb, 2) << "the scene must be one that point sampling gets wrong";
}

// The dome takes the same segments over [entry, min(exit, clip radius)), and its blocks'
// fragments still merge by depth to the single block's image. Blocks meet at the field's own
// value at their shared face, where one block interpolates linearly between the samples on
// either side, so the split differs from one block by what that linear model misses inside
// a step: nothing visible on the volume's views, and on this steep band seen all round
// (360 degrees, 200 steps over the diagonal, 0.35 cells a step) 1 pixel of 16384 at 2 LSB;
// at 120 steps (0.58 cells) 3 pixels at 2-7 LSB. The bound: 2 LSB, on 1 pixel in 2000.
TEST(Preintegrated, DomeMatchesItsReferenceAndSplits) {
  for (const bool clip : {true, false}) {
    DomeScene sc;
    sc.field = fourier_field(40);
    sc.preintegrate = true;
    sc.samples = clip ? 120 : 200;
    sc.colormap = "inferno";
    sc.ramp = {{0.0, 0.0}, {140 / 255.0, 0.0}, {148 / 255.0, 0.3}, {158 / 255.0, 0.0}, {1.0, 0.05}};
    if (!clip) {
      sc.camera.dome_fov = 360.0;
      sc.camera.dome_radius = 0.0;
      sc.camera.position = std::array<double, 3>{-0.3, 0.2, 0.35};
    }
    const DomeImage whole = render_dome(sc, {sc.field.box}, 1, WireFormat::rgba16f);
    ASSERT_TRUE(whole.error.empty()) << whole.error;
    const RefDiff d = compare_dome(whole.frame, render_dome_reference(sc));
    std::printf("[preintegrated dome vs reference] %s: %s\n", clip ? "fov 180, clip" : "fov 360, no clip",
                d.summary().c_str());
    EXPECT_LE(d.max_lsb, 2) << d.summary();
    EXPECT_LE(d.at_2 + d.over_2, sc.size * sc.size / 200) << d.summary();
    EXPECT_LE(d.flagged, sc.size * sc.size / 100);
    const DomeImage split = render_dome(sc, split_at(sc.field.box, {{{11, 30}, {16, 33}, {7, 29}}}), 1,
                                        WireFormat::rgba16f);
    ASSERT_TRUE(split.error.empty()) << split.error;
    const ImageDiff s = compare(whole.frame, split.frame);
    std::printf("[preintegrated dome seamless] 27 blocks: %s\n", s.summary().c_str());
    EXPECT_LE(s.max_lsb, clip ? 1 : 2) << s.summary();
    EXPECT_LE(s.pixels_over_1, sc.size * sc.size / 2000) << s.summary();
    // And it is not the point-sampled image: the band is resolved between the samples.
    sc.preintegrate = false;
    const ImageDiff vs_point = compare(whole.frame, render_dome(sc, {sc.field.box}, 1, WireFormat::rgba16f).frame);
    EXPECT_GT(vs_point.max_lsb, 2) << vs_point.summary();
  }
}

}  // namespace
}  // namespace helio::test
