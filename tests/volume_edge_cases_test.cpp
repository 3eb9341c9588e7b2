// Volume renderer on the inputs that break naive ray-marchers: non-finite cells, log scale
// with values <= 0, degenerate cameras, an orthographic eye inside the box, one-cell blocks,
// extreme steps, and empty-space skipping (which must not change a single bit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "tests/support/transparent_bricks.hpp"
#include "tests/volume_scene.hpp"

namespace helio::test {
namespace {

VolumeScene blobs_scene() {
  VolumeScene sc;
  sc.field = gaussian_blobs(40);
  sc.ramp = {{0.0, 0.0}, {0.1, 0.0}, {1.0, 0.06}};
  sc.samples = 300;
  return sc;
}

void expect_near_reference(const VolumeScene& sc, const KernelImage& k, const char* name) {
  ASSERT_TRUE(k.error.empty()) << k.error;
  const RefDiff d = compare_to_reference(k.frame, render_reference(sc));
  std::printf("[volume edge vs reference] %-30s %s\n", name, d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1) << name << ": " << d.summary();
  EXPECT_LE(d.flagged, sc.width * sc.height / 200) << name;
}

void set_cell(GlobalField& f, std::int64_t i, std::int64_t j, std::int64_t k, float v) {
  f.values[static_cast<std::size_t>(i + f.box.n[0] * (j + f.box.n[1] * k))] = v;
}

TEST(VolumeEdgeCases, NonFiniteCellsAreTransparentAndCounted) {
  VolumeScene sc = blobs_scene();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  // Inside the big blob, and on the x = 20 face of the split below (so ghosts carry them).
  set_cell(sc.field, 14, 16, 20, nan);
  set_cell(sc.field, 15, 16, 20, nan);
  set_cell(sc.field, 19, 17, 19, inf);
  set_cell(sc.field, 20, 17, 19, -inf);
  set_cell(sc.field, 20, 22, 22, nan);
  set_cell(sc.field, 26, 24, 16, inf);
  const KernelImage one = render_kernel_whole(sc, WireFormat::rgba16f);
  EXPECT_EQ(one.non_finite_cells, 6);
  expect_near_reference(sc, one, "NaN/Inf cells");
  const KernelImage split = render_kernel(sc, split_at(sc.field.box, {{{20}, {17}, {}}}), WireFormat::rgba16f);
  EXPECT_EQ(split.non_finite_cells, 6);
  const ImageDiff d = compare(split.frame, one.frame);
  std::printf("[volume edge] NaN/Inf split into 4 vs 1: %s\n", d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1);
  // A field of nothing but NaN draws nothing at all: every tile is header-only.
  VolumeScene all_nan = blobs_scene();
  for (float& v : all_nan.field.values) v = nan;
  const KernelImage none = render_kernel_whole(all_nan);
  EXPECT_EQ(none.non_finite_cells, 40 * 40 * 40);
  for (const proto::Tile& t : none.tiles) EXPECT_TRUE(t.box.empty());
}

TEST(VolumeEdgeCases, LogScaleWithNonPositiveValues) {
  VolumeScene sc = blobs_scene();
  for (float& v : sc.field.values) v -= 0.15f;  // the outskirts go to zero and below
  sc.log = true;
  sc.min = 1e-3;
  sc.max = 1.0;
  // Non-zero alpha at t = 0, so the values <= 0 (drawn as min) are visible.
  sc.ramp = {{0.0, 0.004}, {1.0, 0.05}};
  const KernelImage k = render_kernel_whole(sc);
  expect_near_reference(sc, k, "log with v <= 0");
}

TEST(VolumeEdgeCases, UpParallelToTheViewIsAConfigError) {
  VolumeScene sc = blobs_scene();
  sc.camera.up = std::array<double, 3>{1.0, 1.0, 1.0};  // the default view looks down -(1, 1, 1)
  const CameraBuild b = make_camera(sc.camera, sc.region(), sc.width, sc.height);
  ASSERT_TRUE(b.error.has_value());
  EXPECT_EQ(b.error->key, "render.camera.up");
  // And a camera the ray-march cannot use is refused with the key named, not rendered.
  VolumeView view = blobs_scene().view();
  view.camera.mode = CameraMode::dome;
  VolumeRenderer r(volume_runtime());
  const std::vector<ScalarBlock> blocks = make_blocks(sc.field, {sc.field.box});
  const ScalarBlock* ptr = &blocks[0];
  const std::uint32_t pos = 0;
  const std::vector<Rgba> lut = build_lut(*find_colormap("viridis"), sc.ramp, 256);
  const VolumeFrame f = r.render(view, sc.grid(), {&ptr, 1}, lut, make_normalization(0, 1, false), WireFormat::rgba8,
                                 {&pos, 1});
  EXPECT_NE(f.error.find("render.camera.mode"), std::string::npos) << f.error;
  EXPECT_TRUE(f.tiles.empty());
}

TEST(VolumeEdgeCases, OrthographicEyeInsideDrawsOnlyWhatLiesInFront) {
  // Looking down -x from the box centre: the image plane is x = 0 and only x <= 0 is drawn.
  VolumeScene sc = blobs_scene();
  sc.camera.position = std::array<double, 3>{0.0, 0.0, 0.0};
  sc.camera.look_at = std::array<double, 3>{-1.0, 0.0, 0.0};
  sc.camera.ortho_height = 2.5;
  sc.step_size = 0.0123;  // not a divisor of the half-width: no sample sits on the exit face
  const KernelImage inside = render_kernel_whole(sc, WireFormat::rgba16f);
  expect_near_reference(sc, inside, "ortho eye inside");
  // The same as rendering only the front half x in [-1, 0] (same step, same lattice).
  VolumeScene front = sc;
  front.extent.axis[0] = std::array<double, 2>{-1.0, 0.0};
  const ImageDiff d = compare(render_kernel_whole(front, WireFormat::rgba16f).frame, inside.frame);
  std::printf("[volume edge] ortho eye inside vs front half: %s\n", d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1);
  // A blob entirely behind the image plane does not show at all, though it does from outside.
  VolumeScene behind = sc;
  behind.field = make_field(CellBox{{0, 0, 0}, {40, 40, 40}}, 3, [](double x, double y, double z) {
    const double dx = x / 40 - 0.8, dy = y / 40 - 0.5, dz = z / 40 - 0.5;
    return std::exp(-(dx * dx + dy * dy + dz * dz) / 0.01);
  });
  for (const proto::Tile& t : render_kernel_whole(behind).tiles) EXPECT_TRUE(t.box.empty());
  behind.camera.position = std::array<double, 3>{6.0, 0.0, 0.0};
  bool drawn = false;
  for (const proto::Tile& t : render_kernel_whole(behind).tiles) drawn = drawn || !t.box.empty();
  EXPECT_TRUE(drawn);
}

TEST(VolumeEdgeCases, BlocksOneCellThick) {
  VolumeScene sc = blobs_scene();
  sc.spine = true;
  sc.early_term_alpha = 1.0;
  const KernelImage one = render_kernel_whole(sc, WireFormat::rgba16f);
  // Interior slabs one cell thick, and one-cell blocks on the global boundary.
  for (const auto& cuts : {std::array<std::vector<std::int64_t>, 3>{{{19, 20}, {25}, {}}},
                           std::array<std::vector<std::int64_t>, 3>{{{1}, {}, {39}}}}) {
    const KernelImage n = render_kernel(sc, split_at(sc.field.box, cuts), WireFormat::rgba16f);
    ASSERT_TRUE(n.error.empty()) << n.error;
    const ImageDiff d = compare(n.frame, one.frame);
    std::printf("[volume edge] one-cell-thick blocks (%zu blocks): %s\n", split_at(sc.field.box, cuts).size(),
                d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1);
  }
}

TEST(VolumeEdgeCases, OneSampleAndStepsLargerThanTheBox) {
  // A field filling the box, so the few samples there are always land on something.
  VolumeScene sc;
  sc.field = fourier_field(40);
  sc.min = -1.0;
  sc.max = 1.0;
  sc.ramp = {{0.0, 0.01}, {1.0, 0.03}};
  sc.samples = 1;  // ds = region diagonal: at most two samples per ray
  auto drawn = [](const KernelImage& k) {
    for (std::uint8_t c : k.frame.pixels)
      if (c != 0) return true;
    return false;
  };
  const KernelImage one = render_kernel_whole(sc);
  EXPECT_TRUE(drawn(one));
  expect_near_reference(sc, one, "samples = 1");
  sc.step_size = 5.0;  // longer than the box diagonal (3.46): at most one sample per ray
  const KernelImage coarse = render_kernel_whole(sc);
  EXPECT_TRUE(drawn(coarse));
  expect_near_reference(sc, coarse, "step_size > box");
  // Split, each of those samples still lands in exactly one block.
  const ImageDiff d = compare(render_kernel(sc, split_even(sc.field.box, {2, 3, 2}), WireFormat::rgba16f).frame,
                              render_kernel_whole(sc, WireFormat::rgba16f).frame);
  EXPECT_LE(d.max_lsb, 1) << d.summary();
  // A step too fine to index with the kernel's float lattice is refused, naming the key.
  sc.step_size = 1e-9;
  const KernelImage fine = render_kernel_whole(sc);
  EXPECT_NE(fine.error.find("render.volume.step_size"), std::string::npos) << fine.error;
}

TEST(VolumeEdgeCases, EmptySpaceSkippingIsBitwiseIdentical) {
  struct Case {
    const char* name;
    VolumeScene sc;
    std::array<std::vector<std::int64_t>, 3> cuts;
  };
  std::vector<Case> cases;
  {
    Case c{"blobs ortho, 1 block", blobs_scene(), {}};
    c.sc.spine = true;
    cases.push_back(c);
  }
  {
    Case c{"blobs persp, 8 blocks", blobs_scene(), {{{13}, {21}, {30}}}};
    c.sc.camera.mode = CameraMode::perspective;
    c.sc.camera.position = std::array<double, 3>{2.5, 1.5, -1.0};
    c.sc.field.values[1234] = std::numeric_limits<float>::quiet_NaN();
    cases.push_back(c);
  }
  {
    // early_term_alpha = 0 ends a ray at its first visible sample, whether or not the
    // transparent ones before it were skipped. Rays along +x cross the empty cells 0..8 (the
    // skipped brick 0) and meet the value 1 from cell 9 on; were a transparent sample to end
    // the ray, these pixels would be empty without skipping and drawn with it.
    Case c{"step at a brick face, early_term_alpha 0", blobs_scene(), {{{20}, {}, {}}}};
    c.sc.field = make_field(CellBox{{0, 0, 0}, {40, 40, 40}}, 3,
                            [](double x, double, double) { return x > 9.0 ? 1.0 : 0.0; });
    c.sc.ramp = {{0.0, 0.0}, {0.02, 0.0}, {1.0, 0.05}};
    c.sc.early_term_alpha = 0.0;
    c.sc.step_size = 0.04;  // 0.8 cells: the first sample past cell 8 can land beyond 8.5
    c.sc.camera.position = std::array<double, 3>{-6.0, 0.1, 0.05};
    cases.push_back(c);
  }
  {
    // Alpha only in a band of the range: bricks entirely below or above it are skipped.
    Case c{"fourier band, log, 3 blocks", {}, {{{}, {}, {9, 27}}}};
    c.sc.field = fourier_field(40);
    for (float& v : c.sc.field.values) v = std::exp(3.0f * v);
    c.sc.log = true;
    c.sc.min = std::exp(-3.0);
    c.sc.max = std::exp(3.0);
    c.sc.ramp = {{0.0, 0.0}, {0.55, 0.0}, {0.65, 0.05}, {0.75, 0.0}, {1.0, 0.0}};
    c.sc.camera.position = std::array<double, 3>{-2.0, 4.0, 1.0};
    cases.push_back(c);
  }
  for (const bool inside : {false, true}) {
    // Two small blobs in a large empty box: transparent cubes of several bricks a side, which
    // the march crosses in jumps (brick_octant_reach), seen from outside and from within.
    Case c{inside ? "sparse 96^3, eye inside, 4 blocks" : "sparse 96^3, eye outside, 4 blocks", {}, {{{48}, {}, {30}}}};
    c.sc.field = clipped_blobs(96, {20, 22, 18}, {70, 61, 44}, 49.0, 8.0);
    c.sc.ramp = {{0.0, 0.0}, {0.05, 0.0}, {1.0, 0.3}};
    c.sc.width = c.sc.height = 96;
    c.sc.camera.mode = CameraMode::perspective;
    c.sc.camera.position = inside ? std::array<double, 3>{0.45, 0.5, 0.55} : std::array<double, 3>{-0.6, 1.7, 1.3};
    cases.push_back(c);
  }
  {
    // The same from straight down an axis, orthographic: every ray has two zero direction
    // components, so it stays in one column of bricks and takes the reaches of the octant
    // its one non-zero component picks.
    Case c = cases.back();
    c.name = "sparse 96^3, ortho down -z, 4 blocks";
    c.sc.camera.mode = CameraMode::orthographic;
    c.sc.camera.position = std::array<double, 3>{0.5, 0.5, 3.0};
    c.sc.camera.look_at = std::array<double, 3>{0.5, 0.5, 0.5};
    c.sc.camera.up = std::array<double, 3>{0.0, 1.0, 0.0};
    cases.push_back(c);
  }
  for (const bool perspective : {false, true}) {
    // Three nested shells: a ray through the middle crosses six walls with empty space
    // between them, more stretches than a depth tile keeps (HELIO_DEPTH_SPANS), so the tiles
    // both skip gaps and march the gaps they had to join; the eye inside the innermost.
    Case c{perspective ? "nested shells, perspective, eye inside, 2 blocks" : "nested shells, ortho, 2 blocks", {},
           {{{}, {27}, {}}}};
    c.sc.field = make_field(CellBox{{0, 0, 0}, {64, 64, 64}}, 3, [](double x, double y, double z) {
      const double r = std::sqrt((x - 32) * (x - 32) + (y - 32) * (y - 32) + (z - 32) * (z - 32)) / 32;
      for (const double wall : {0.3, 0.6, 0.9})
        if (std::fabs(r - wall) < 0.04) return 0.5 + 0.4 * std::cos(0.3 * x + 0.2 * y);
      return 0.0;
    });
    c.sc.ramp = {{0.0, 0.0}, {0.05, 0.0}, {1.0, 0.2}};
    c.sc.width = c.sc.height = 96;
    c.sc.camera.mode = perspective ? CameraMode::perspective : CameraMode::orthographic;
    if (perspective) c.sc.camera.position = std::array<double, 3>{0.52, 0.47, 0.55};
    cases.push_back(c);
  }
  for (const Case& c : cases) {
    const int clear = transparent_bricks(c.sc.field, c.sc.ramp, make_normalization(c.sc.min, c.sc.max, c.sc.log));
    EXPECT_GT(clear, 0) << c.name << ": the scene has nothing to skip";
    const auto boxes = split_at(c.sc.field.box, c.cuts);
    for (WireFormat wire : {WireFormat::rgba8, WireFormat::rgba16f}) {
      const KernelImage on = render_kernel(c.sc, boxes, wire, true);
      const KernelImage off = render_kernel(c.sc, boxes, wire, false);
      ASSERT_EQ(on.tiles.size(), off.tiles.size());
      std::size_t bytes = 0;
      for (std::size_t i = 0; i < on.tiles.size(); ++i) {
        EXPECT_EQ(on.tiles[i].box, off.tiles[i].box) << c.name << " tile " << i;
        EXPECT_TRUE(on.tiles[i].pixels == off.tiles[i].pixels) << c.name << " tile " << i;
        bytes += on.tiles[i].pixels.size();
      }
      EXPECT_GT(bytes, 0u) << c.name;
    }
    std::printf("[volume edge] skipping bitwise identical: %s (%d of the 8^3 bricks clear)\n", c.name, clear);
  }
}

// A device without host memory (a discrete GPU) takes the other path: the block copied to the
// device, its bricks classified by bricks.cl's kernels and the flags read back. The same
// runtime told it has no host memory must give the same tile bytes, skipping on (with the
// reaches and depth tiles) and with pre-integration.
TEST(VolumeEdgeCases, TheDevicePathGivesTheSameBytes) {
  OpenClRuntime& rt = volume_runtime();
  const bool host_memory = rt.host_memory;
  for (const bool preintegrate : {false, true}) {
    VolumeScene sc;
    sc.field = clipped_blobs(96, {20, 22, 18}, {70, 61, 44}, 49.0, 8.0);
    sc.ramp = {{0.0, 0.0}, {0.05, 0.0}, {1.0, 0.3}};
    sc.width = sc.height = 96;
    sc.preintegrate = preintegrate;
    const auto boxes = split_at(sc.field.box, {{{48}, {}, {30}}});
    rt.host_memory = true;
    const KernelImage on_host = render_kernel(sc, boxes, WireFormat::rgba16f);
    rt.host_memory = false;
    const KernelImage on_device = render_kernel(sc, boxes, WireFormat::rgba16f);
    rt.host_memory = host_memory;
    ASSERT_TRUE(on_host.error.empty() && on_device.error.empty()) << on_host.error << on_device.error;
    ASSERT_EQ(on_host.tiles.size(), on_device.tiles.size());
    for (std::size_t t = 0; t < on_host.tiles.size(); ++t)
      EXPECT_TRUE(on_host.tiles[t].pixels == on_device.tiles[t].pixels)
          << (preintegrate ? "pre-integrated" : "point") << " tile " << t;
  }
}

}  // namespace
}  // namespace helio::test
