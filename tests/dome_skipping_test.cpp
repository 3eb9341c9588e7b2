// Empty-space skipping in the dome march changes no bit: every scene is rendered with skipping
// on and off, and the fragments (colour and entry depth, on both wires) must be the same
// bytes. The scenes put transparent bricks where the walk can go wrong: around an eye inside
// the box (rays leave it in every octant), seen from outside, at a brick face where the first
// visible sample ends the ray (early_term_alpha 0), with the clip radius inside the field,
// without a clip, with non-finite cells and with pre-integrated segments (blocks too thin to
// hold a lattice sample included).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "tests/dome_scene.hpp"
#include "tests/support/transparent_bricks.hpp"

namespace helio::test {
namespace {

// Two small blobs in an empty 96^3 box (world [-1, 1]^3).
DomeScene sparse_scene() {
  DomeScene sc;
  sc.field = clipped_blobs(96, {20, 22, 18}, {70, 61, 44}, 49.0, 8.0);
  sc.min = 0.0;
  sc.max = 1.0;
  sc.ramp = {{0.0, 0.0}, {0.05, 0.0}, {1.0, 0.3}};
  sc.size = 96;
  sc.camera.dome_fov = 360.0;
  sc.camera.position = std::array<double, 3>{0.1, -0.05, 0.12};
  return sc;
}

TEST(DomeSkipping, ChangesNoBit) {
  struct Case {
    std::string name;
    DomeScene sc;
    std::array<std::vector<std::int64_t>, 3> cuts;
  };
  std::vector<Case> cases;
  cases.push_back({"sparse 96^3, eye inside, fov 360, 1 block", sparse_scene(), {}});
  cases.push_back({"sparse 96^3, eye inside, fov 360, 4 blocks", sparse_scene(), {{{48}, {}, {30}}}});
  {
    Case c{"sparse 96^3, eye outside, no clip, 4 blocks", sparse_scene(), {{{48}, {}, {30}}}};
    c.sc.camera.dome_fov = 120.0;
    c.sc.camera.dome_radius = 0.0;
    c.sc.camera.position = std::array<double, 3>{0.2, -0.1, -1.8};
    cases.push_back(c);
  }
  {
    // The clip ball ends inside the first blob's bricks: the last visible run ends at the clip.
    Case c{"sparse 96^3, clip radius 0.4, 8 blocks", sparse_scene(), {{{48}, {40}, {50}}}};
    c.sc.camera.dome_radius = 0.4;
    c.sc.camera.position = std::array<double, 3>{-0.3, -0.35, -0.4};
    cases.push_back(c);
  }
  {
    // Rays from an eye in the empty cells 0..8 along +x meet the value 1 from cell 9 on, and
    // early_term_alpha 0 ends a ray at its first visible sample: were a transparent sample to
    // end it, these pixels would differ.
    Case c{"step at a brick face, early_term_alpha 0", {}, {{{20}, {}, {}}}};
    c.sc.field = make_field(CellBox{{0, 0, 0}, {40, 40, 40}}, 3,
                            [](double x, double, double) { return x > 9.0 ? 1.0 : 0.0; });
    c.sc.min = 0.0;
    c.sc.max = 1.0;
    c.sc.ramp = {{0.0, 0.0}, {0.02, 0.0}, {1.0, 0.05}};
    c.sc.early_term_alpha = 0.0;
    c.sc.size = 64;
    c.sc.step_size = 0.04;  // 0.8 cells: the first sample past cell 8 can land beyond 8.5
    c.sc.camera.position = std::array<double, 3>{-0.9, 0.01, 0.02};
    c.sc.camera.look_at = std::array<double, 3>{1.0, 0.01, 0.02};
    cases.push_back(c);
  }
  {
    Case c{"sparse 96^3 with NaN and Inf cells, 4 blocks", sparse_scene(), {{{48}, {}, {30}}}};
    c.sc.field.values[1234] = std::numeric_limits<float>::quiet_NaN();
    c.sc.field.values[96 * 96 * 50 + 96 * 60 + 70] = std::numeric_limits<float>::infinity();
    cases.push_back(c);
  }
  {
    // A steep band on a dense field, coarse steps, 27 uneven blocks: thin blocks that no lattice
    // sample falls in still hold a pre-integrated segment from their entry to their exit.
    Case c{"fourier band, 120 samples, 27 blocks, pre-integrated", {}, {{{11, 30}, {16, 33}, {7, 29}}}};
    c.sc.field = fourier_field(40);
    c.sc.samples = 120;
    c.sc.preintegrate = true;
    c.sc.colormap = "inferno";
    c.sc.ramp = {{0.0, 0.0}, {140 / 255.0, 0.0}, {148 / 255.0, 0.3}, {158 / 255.0, 0.0}, {1.0, 0.05}};
    cases.push_back(c);
  }
  for (std::size_t i = 0, n = cases.size(); i < n; ++i) {
    if (i == 0 || i == 1 || i == 3) {
      Case c = cases[i];
      c.name += ", pre-integrated";
      c.sc.preintegrate = true;
      cases.push_back(c);
    }
  }
  for (Case& c : cases) {
    const int clear = transparent_bricks(c.sc.field, c.sc.ramp, make_normalization(c.sc.min, c.sc.max, false));
    EXPECT_GT(clear, 0) << c.name << ": the scene has nothing to skip";
    const std::vector<CellBox> boxes = split_at(c.sc.field.box, c.cuts);
    for (WireFormat wire : {WireFormat::rgba8, WireFormat::rgba16f}) {
      std::string error_on, error_off;
      c.sc.skip_empty = true;
      const std::vector<proto::Tile> on = render_dome_tiles(c.sc, boxes, &error_on, wire);
      c.sc.skip_empty = false;
      const std::vector<proto::Tile> off = render_dome_tiles(c.sc, boxes, &error_off, wire);
      ASSERT_TRUE(error_on.empty() && error_off.empty()) << c.name << ": " << error_on << error_off;
      ASSERT_EQ(on.size(), off.size());
      std::size_t bytes = 0;
      for (std::size_t t = 0; t < on.size(); ++t) {
        EXPECT_EQ(on[t].box, off[t].box) << c.name << " tile " << t;
        EXPECT_TRUE(on[t].pixels == off[t].pixels) << c.name << " tile " << t;
        bytes += on[t].pixels.size();
      }
      EXPECT_GT(bytes, 0u) << c.name;
    }
    std::printf("[dome skipping] bitwise identical: %s (%d of the 8^3 bricks clear)\n", c.name.c_str(), clear);
  }
}

// A device without host memory (a discrete GPU) takes the other path of every step: the block
// copied to the device, its bricks classified by bricks.cl's kernels and the flags read back.
// The same runtime told it has no host memory must give the same fragment bytes.
TEST(DomeSkipping, TheDevicePathGivesTheSameBytes) {
  OpenClRuntime& rt = volume_runtime();
  const bool host_memory = rt.host_memory;
  for (const bool preintegrate : {false, true}) {
    DomeScene sc = sparse_scene();
    sc.preintegrate = preintegrate;
    const std::vector<CellBox> boxes = split_at(sc.field.box, {{{48}, {}, {30}}});
    std::string error_host, error_device;
    rt.host_memory = true;
    const std::vector<proto::Tile> on_host = render_dome_tiles(sc, boxes, &error_host, WireFormat::rgba16f);
    rt.host_memory = false;
    const std::vector<proto::Tile> on_device = render_dome_tiles(sc, boxes, &error_device, WireFormat::rgba16f);
    rt.host_memory = host_memory;
    ASSERT_TRUE(error_host.empty() && error_device.empty()) << error_host << error_device;
    ASSERT_EQ(on_host.size(), on_device.size());
    for (std::size_t t = 0; t < on_host.size(); ++t)
      EXPECT_TRUE(on_host[t].pixels == on_device[t].pixels) << (preintegrate ? "pre-integrated" : "point") << " tile " << t;
  }
}

}  // namespace
}  // namespace helio::test
