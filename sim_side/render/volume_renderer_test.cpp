// The volume renderer's small contracts: the view from the config, the lattice step, the spine
// colour, and the shape of the tiles (footprint, tightening, header-only tiles).
#include "sim_side/render/volume_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/geometry/region.hpp"

namespace helio {
namespace {

MetricGeometry cube_grid(std::int64_t n) {
  GridConfig g;
  g.resolution = {n, n, n};
  g.extent = {{0.0, 4.0}, {0.0, 4.0}, {0.0, 4.0}};
  return make_metric_geometry(g).geometry;
}

TEST(VolumeView, FromTheConfig) {
  RenderConfig rc;
  rc.axes = true;
  rc.spine_width = 3.5;
  rc.background = {0.2, 0.3, 0.4};
  rc.volume.samples = 123;
  rc.volume.step_size = 0.25;
  rc.volume.early_term_alpha = 0.9;
  const Box region{{0, 0, 0}, {1, 2, 2}}, domain{{0, 0, 0}, {4, 4, 4}};
  const Camera cam = make_camera(rc.camera, region, 64, 32).camera;
  const VolumeView v = make_volume_view(rc, cam, region, domain);
  EXPECT_TRUE(v.spine);
  EXPECT_EQ(v.spine_width, 3.5);
  EXPECT_EQ(v.background, rc.background);
  EXPECT_EQ(v.samples, 123);
  EXPECT_EQ(v.step_size, 0.25);
  // Below 1 - 1/510 the light behind a stop would show: the march goes on to there.
  EXPECT_DOUBLE_EQ(v.early_term_alpha, 1.0 - 1.0 / 510.0);
  rc.volume.early_term_alpha = 0.9995;  // above it: as configured
  EXPECT_EQ(make_volume_view(rc, cam, region, domain).early_term_alpha, 0.9995);
  EXPECT_EQ(v.region, region);
  EXPECT_EQ(v.domain, domain);
  EXPECT_EQ(v.camera.width, 64);
  EXPECT_TRUE(v.skip_empty);
  rc.axes = false;
  EXPECT_FALSE(make_volume_view(rc, cam, region, domain).spine);
}

TEST(VolumeView, StepSpansTheRegionDiagonalUnlessFixed) {
  VolumeView v;
  v.region = {{0, 0, 0}, {1, 2, 2}};  // diagonal 3
  v.domain = {{0, 0, 0}, {4, 4, 4}};
  v.samples = 300;
  EXPECT_DOUBLE_EQ(volume_step(v), 0.01);
  v.step_size = 0.5;
  EXPECT_EQ(volume_step(v), 0.5);
  v.step_size = 0.0;
  v.samples = 0;
  EXPECT_FALSE(volume_step(v) > 0.0);
}

TEST(VolumeView, SpineContrastsWithTheBackground) {
  EXPECT_EQ(spine_colour({0, 0, 0}), (std::array<float, 3>{1, 1, 1}));
  EXPECT_EQ(spine_colour({0.3, 0.35, 0.4}), (std::array<float, 3>{1, 1, 1}));
  EXPECT_EQ(spine_colour({1, 1, 1}), (std::array<float, 3>{0, 0, 0}));
  // Luminance, not the channel mean: pure green is light, pure blue dark.
  EXPECT_EQ(spine_colour({0, 1, 0}), (std::array<float, 3>{0, 0, 0}));
  EXPECT_EQ(spine_colour({0, 0, 1}), (std::array<float, 3>{1, 1, 1}));
}

struct Blocks {
  std::vector<ScalarBlock> blocks;
  std::vector<const ScalarBlock*> ptrs;
  std::vector<std::uint32_t> order;
};

// A 16^3 grid split at x = 8 into two blocks; value 1 in the ball of radius 2 cells around
// world (1, 2, 2) (inside the low block), 0 elsewhere.
Blocks two_blocks() {
  Blocks b;
  const CellBox global{{0, 0, 0}, {16, 16, 16}};
  const std::vector<CellBox> boxes{{{0, 0, 0}, {8, 16, 16}}, {{8, 0, 0}, {8, 16, 16}}};
  for (const CellBox& box : boxes) {
    b.blocks.emplace_back(box, 3);
    BlockView v = b.blocks.back().active();
    for (std::int64_t k = 0; k < 16; ++k)
      for (std::int64_t j = 0; j < 16; ++j)
        for (std::int64_t i = 0; i < 8; ++i) {
          const double x = box.lo[0] + i + 0.5 - 4, y = j + 0.5 - 8, z = k + 0.5 - 8;
          v.at(i, j, k) = x * x + y * y + z * z < 4.0 ? 1.0f : 0.0f;
        }
  }
  HaloExchange halo(boxes, global, 3, MPI_COMM_NULL);
  halo.fill({&b.blocks[0], &b.blocks[1]});
  for (const ScalarBlock& s : b.blocks) b.ptrs.push_back(&s);
  b.order = {0, 1};
  return b;
}

VolumeFrame render(const VolumeView& view, const Blocks& b, WireFormat wire = WireFormat::rgba8) {
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  VolumeRenderer r(*rt);
  const std::vector<Rgba> lut = build_lut(*find_colormap("gray"), std::vector<AlphaPoint>{{0, 0}, {0.5, 0}, {1, 0.5}}, 16);
  return r.render(view, cube_grid(16), b.ptrs, lut, make_normalization(0, 1, false), wire, b.order);
}

VolumeView view_along_minus_z(const Box& region) {
  CameraConfig cc;
  cc.position = std::array<double, 3>{2, 2, 10};
  cc.look_at = std::array<double, 3>{2, 2, 2};
  cc.up = std::array<double, 3>{0, 1, 0};
  cc.ortho_height = 4.0;
  VolumeView v;
  v.camera = make_camera(cc, region, 64, 64).camera;  // 16 px per world unit
  v.region = region;
  v.domain = {{0, 0, 0}, {4, 4, 4}};
  v.samples = 100;
  return v;
}

TEST(VolumeTiles, TightenedToTheVisiblePixels) {
  const Blocks b = two_blocks();
  const VolumeView view = view_along_minus_z({{0, 0, 0}, {4, 4, 4}});
  for (WireFormat wire : {WireFormat::rgba8, WireFormat::rgba16f}) {
    const VolumeFrame f = render(view, b, wire);
    ASSERT_TRUE(f.ok()) << f.error;
    ASSERT_EQ(f.tiles.size(), 2u);
    const proto::Tile& t = f.tiles[0];
    EXPECT_EQ(t.canvas_width, 64u);
    EXPECT_EQ(t.canvas_height, 64u);
    EXPECT_EQ(t.order_position, 0u);
    EXPECT_EQ(t.encoding, wire == WireFormat::rgba8 ? proto::PixelEncoding::rgba8 : proto::PixelEncoding::rgba16f);
    EXPECT_FALSE(proto::validate(t));
    // The ball spans world x, y in [0.5, 1.5] x [1.5, 2.5] (0.25 per cell): pixels 8..24 by
    // 24..40, the image's y running down. The trilinear footprint widens it by under a cell
    // (4 px); the tile must hold it and be no wider than that.
    EXPECT_GE(t.box.x0, 8u - 4u);
    EXPECT_LE(t.box.x0, 8u + 4u);
    EXPECT_GE(t.box.x1(), 24u - 4u);
    EXPECT_LE(t.box.x1(), 24u + 4u);
    EXPECT_GE(t.box.y0, 24u - 4u);
    EXPECT_LE(t.box.y1(), 40u + 4u);
    // The other block holds nothing visible: a header-only tile.
    EXPECT_TRUE(f.tiles[1].box.empty());
    EXPECT_TRUE(f.tiles[1].pixels.empty());
    EXPECT_EQ(f.tiles[1].order_position, 1u);
  }
}

TEST(VolumeTiles, ABlockOutsideTheRegionSendsAHeaderOnlyTile) {
  Blocks b = two_blocks();
  // With the spine on, a block inside the region always draws something (its edges).
  VolumeView view = view_along_minus_z({{2.0, 0, 0}, {4, 4, 4}});  // x >= 2: only the upper block
  view.spine = true;
  const VolumeFrame f = render(view, b);
  ASSERT_TRUE(f.ok()) << f.error;
  EXPECT_TRUE(f.tiles[0].box.empty());
  EXPECT_FALSE(f.tiles[1].box.empty());
  // The region ends exactly on the blocks' shared face: the low block is still outside.
  view.region = {{0, 0, 0}, {2.0, 4, 4}};
  const VolumeFrame g = render(view, b);
  EXPECT_FALSE(g.tiles[0].box.empty());
  EXPECT_TRUE(g.tiles[1].box.empty());
}

// Between frames the renderer keeps its footprint image and brick tables; the block itself is
// read in place where the device works in host memory, and copied to the device elsewhere. The
// same world boxes at twice the resolution (8x the data, the same footprints) show which.
TEST(VolumeTiles, KeepsACopyOfTheBlockOnlyOnADeviceOfItsOwn) {
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  VolumeRenderer r(*rt);
  EXPECT_EQ(r.device_bytes(), 0u);
  const std::vector<Rgba> lut = build_lut(*find_colormap("gray"), std::vector<AlphaPoint>{{0, 0}, {1, 0.5}}, 16);
  const VolumeView view = view_along_minus_z({{0, 0, 0}, {4, 4, 4}});
  std::size_t kept[2] = {0, 0}, block_bytes[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    const std::int64_t n = pass == 0 ? 16 : 32;
    const std::vector<CellBox> boxes{{{0, 0, 0}, {n / 2, n, n}}, {{n / 2, 0, 0}, {n / 2, n, n}}};
    std::vector<ScalarBlock> blocks;
    for (const CellBox& box : boxes) {
      blocks.emplace_back(box, 3);
      std::fill(blocks.back().data.begin(), blocks.back().data.end(), 0.5f);
    }
    const std::vector<const ScalarBlock*> ptrs{&blocks[0], &blocks[1]};
    const VolumeFrame f = r.render(view, cube_grid(n), ptrs, lut, make_normalization(0, 1, false), WireFormat::rgba8,
                                   std::vector<std::uint32_t>{0, 1});
    ASSERT_TRUE(f.ok()) << f.error;
    kept[pass] = r.device_bytes();
    block_bytes[pass] = blocks[0].data.size() * sizeof(float);
  }
  EXPECT_GE(kept[0], 32u * 64u * 4u * sizeof(float));  // a block's footprint: half the 64^2 image
  const std::size_t growth = kept[1] - kept[0];
  // In host memory only the brick tables grow: the flags and the partial ranges of the brick
  // classification, 1/32 of the block's bytes.
  if (rt->host_memory) EXPECT_LT(growth, (block_bytes[1] - block_bytes[0]) / 8) << "brick tables only";
  else EXPECT_GE(growth, block_bytes[1] - block_bytes[0]);
}

TEST(VolumeTiles, BadInputIsReportedNotRendered) {
  Blocks b = two_blocks();
  VolumeView view = view_along_minus_z({{0, 0, 0}, {4, 4, 4}});
  std::vector<std::uint32_t> short_order{0};
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  VolumeRenderer r(*rt);
  const std::vector<Rgba> lut = build_lut(*find_colormap("gray"), {}, 16);
  const ValueNormalization n = make_normalization(0, 1, false);
  EXPECT_FALSE(r.render(view, cube_grid(16), b.ptrs, lut, n, WireFormat::rgba8, short_order).ok());
  GridConfig g2;
  g2.resolution = {16, 16};
  g2.extent = {{0.0, 4.0}, {0.0, 4.0}};
  const VolumeFrame flat = r.render(view, make_metric_geometry(g2).geometry, b.ptrs, lut, n, WireFormat::rgba8, b.order);
  EXPECT_NE(flat.error.find("3D minkowski"), std::string::npos) << flat.error;
  view.samples = 0;
  const VolumeFrame none = r.render(view, cube_grid(16), b.ptrs, lut, n, WireFormat::rgba8, b.order);
  EXPECT_NE(none.error.find("render.volume.samples"), std::string::npos) << none.error;
}

}  // namespace
}  // namespace helio
