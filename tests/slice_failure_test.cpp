// The slice renderer on awkward input: non-finite cells, log scenes with values <= 0, the
// spherical axis, radii below r_min (the horizon included), degenerate grids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "compositor/tile_decode.hpp"
#include "proto/tile.hpp"
#include "sim_side/render/tile_builder.hpp"
#include "tests/slice_support.hpp"

namespace helio::test {
namespace {


std::array<std::uint8_t, 3> pixel(const Rgb8Image& f, int x, int y) {
  const std::size_t at = 3 * (static_cast<std::size_t>(y) * f.width + x);
  return {f.pixels[at], f.pixels[at + 1], f.pixels[at + 2]};
}

std::array<std::uint8_t, 3> code8(const std::array<float, 3>& c) {
  return {to_u8(c[0]), to_u8(c[1]), to_u8(c[2])};
}

SliceCase square_flat() {
  SliceCase c;
  c.grid.resolution = {64, 64};
  c.grid.extent = {{0.0, 1.0}, {0.0, 1.0}};
  c.render.width = 128;  // two pixels per cell: no pixel centre on a cell centre line
  c.render.height = 128;
  c.field = [](double x, double y) { return 0.5 + 0.4 * std::sin(6.0 * x) * std::cos(4.0 * y); };
  return c;
}

TEST(SliceFailure, NonFiniteCellsAreTransparentAndCounted) {
  const SliceCase c = square_flat();
  Prepared p = prepare(c);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  auto cell = [&](int i, int j) -> float& { return p.field.values[static_cast<std::size_t>(j * 64 + i)]; };
  cell(20, 40) = nan;
  cell(45, 10) = inf;
  cell(31, 31) = -inf;  // on the corner of the 2x2 split below: its pixels fall to four blocks
  // A cell poisons the samples in [i - 1/2, i + 3/2) on each axis (a zero weight times NaN
  // or inf is still NaN): 2 cells = 4 pixels per axis, 16 pixels per cell here.
  const std::uint64_t expected = 3 * 16;
  const reference::SliceImage ref = render_reference(p, c);
  EXPECT_EQ(ref.non_finite, expected);
  const CellBox global{{0, 0, 0}, {64, 64, 1}};
  for (const auto& boxes : {std::vector<CellBox>{global}, split_even(global, {2, 2, 1})}) {
    const KernelFrame k = render_kernel(p, boxes, c);
    std::printf("[slice failure] non-finite cells, %zu block(s): %llu non-finite samples (reference %llu)\n",
                boxes.size(), static_cast<unsigned long long>(k.non_finite),
                static_cast<unsigned long long>(ref.non_finite));
    EXPECT_EQ(k.non_finite, expected);
    const Accuracy a = measure(p, k.frame, ref, 1e-4);
    EXPECT_LE(a.max_lsb_interior, 1);
    EXPECT_EQ(a.over_1, 0);
    // The poisoned pixels show the background: e.g. the 4 x 4 around cell (20, 40), whose
    // pixels are x in [39, 42] and rows 127 - [79, 82].
    for (int x = 39; x <= 42; ++x)
      for (int y = 127 - 82; y <= 127 - 79; ++y) EXPECT_EQ(pixel(k.frame, x, y), code8(c.background));
  }
}

// Buffers kept from frame to frame (as the renderer keeps them) give the tiles and counts of
// buffers made for one frame, and a second frame of the same shape allocates nothing.
TEST(SliceFailure, KeptBuffersGiveTheSameTilesAndStopGrowing) {
  const SliceCase c = square_flat();
  Prepared p = prepare(c);
  p.field.values[static_cast<std::size_t>(40 * 64 + 20)] = std::numeric_limits<float>::quiet_NaN();
  const CellBox global{{0, 0, 0}, {64, 64, 1}};
  std::vector<ScalarBlock> blocks = make_blocks(p.field, split_even(global, {2, 1, 1}));
  const std::vector<const ScalarBlock*> ptrs{&blocks[0], &blocks[1]};
  const std::vector<std::uint32_t> order{0, 1};
  const SliceRenderResult fresh = render_slice(slice_runtime(), p.view, p.geometry, ptrs, p.lut, p.norm, c.render.wire, order);
  SliceBuffers kept;
  std::size_t bytes[2] = {0, 0};
  for (int frame = 0; frame < 2; ++frame) {
    const SliceRenderResult r =
        render_slice(slice_runtime(), p.view, p.geometry, ptrs, p.lut, p.norm, c.render.wire, order, nullptr, &kept);
    ASSERT_EQ(r.tiles.size(), fresh.tiles.size());
    for (std::size_t i = 0; i < r.tiles.size(); ++i) {
      EXPECT_EQ(r.tiles[i].box, fresh.tiles[i].box) << "frame " << frame << " tile " << i;
      EXPECT_TRUE(r.tiles[i].pixels == fresh.tiles[i].pixels) << "frame " << frame << " tile " << i;
    }
    EXPECT_EQ(r.non_finite, fresh.non_finite) << "frame " << frame;
    bytes[frame] = device_bytes(kept);
  }
  EXPECT_GT(fresh.non_finite, 0u);
  // The flat slice without lines is written in the wire's codes: no float image is kept.
  const std::size_t codes = 2u * 64 * 128 * proto::bytes_per_pixel(wire_encoding(c.render.wire));
  EXPECT_GE(bytes[0], codes) << "two footprints of half the 128^2 image";
  EXPECT_LT(bytes[0], codes + 2u * 64 * 128 * 4 * sizeof(float)) << "a float image kept as well";
  EXPECT_EQ(bytes[1], bytes[0]);
}

// A flat slice without lines is written in the wire's codes by the slice kernel itself; with
// a line overlay the kernel writes floats that are encoded afterwards (encode.cl). An overlay
// without a line draws nothing, so both paths must give the same bytes, on both wires, for
// values below, inside and above the range, half-way points of the 8-bit codes and cells that
// are not finite; on a 3 x 1 split whose middle block's footprint is not a multiple of the
// kernel's run of pixels.
TEST(SliceFailure, WireCodesWrittenByTheKernelEqualTheEncodedFloats) {
  SliceCase c = square_flat();
  c.render.width = 125;
  c.render.height = 96;
  c.min = 0.2;
  c.max = 0.8;
  Prepared p = prepare(c);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < p.field.values.size(); i += 97) p.field.values[i] = static_cast<float>(i % 5) * 0.25f;
  p.field.values[40 * 64 + 20] = nan;
  p.field.values[10 * 64 + 45] = inf;
  p.field.values[33 * 64 + 31] = -inf;
  const CellBox global{{0, 0, 0}, {64, 64, 1}};
  std::vector<ScalarBlock> blocks = make_blocks(p.field, split_even(global, {3, 1, 1}));
  const std::vector<const ScalarBlock*> ptrs{&blocks[0], &blocks[1], &blocks[2]};
  const std::vector<std::uint32_t> order{0, 1, 2};
  SliceLineOverlay none;
  none.kind = SliceLineKind::segments;
  none.style.mono = std::array<float, 3>{1.0f, 1.0f, 1.0f};
  for (const WireFormat wire : {WireFormat::rgba8, WireFormat::rgba16f}) {
    const SliceRenderResult direct = render_slice(slice_runtime(), p.view, p.geometry, ptrs, p.lut, p.norm, wire, order);
    const SliceRenderResult floats =
        render_slice(slice_runtime(), p.view, p.geometry, ptrs, p.lut, p.norm, wire, order, &none);
    ASSERT_EQ(direct.tiles.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(direct.tiles[i].encoding, wire_encoding(wire));
      EXPECT_EQ(direct.tiles[i].box, floats.tiles[i].box) << "tile " << i;
      EXPECT_TRUE(direct.tiles[i].pixels == floats.tiles[i].pixels) << "tile " << i;
      EXPECT_FALSE(direct.tiles[i].pixels.empty()) << "tile " << i;
    }
    EXPECT_EQ(direct.non_finite, floats.non_finite);
    EXPECT_GT(direct.non_finite, 0u);
  }
}

TEST(SliceFailure, LogSceneDrawsValuesAtOrBelowZeroInTheMinimumColour) {
  SliceCase c = square_flat();
  c.field = [](double x, double) { return x < 0.5 ? -1.0 + x : 10.0 * (x - 0.5); };  // < 0, 0 and > 0
  c.log = true;
  c.min = 0.01;
  c.max = 5.0;
  const Prepared p = prepare(c);
  const KernelFrame k = render_kernel(p, {CellBox{{0, 0, 0}, {64, 64, 1}}}, c);
  for (const proto::Tile& t : k.tiles) EXPECT_FALSE(to_float_tile(t).error);  // every pixel finite, valid
  EXPECT_EQ(k.non_finite, 0u);
  const Rgb lo = evaluate(*p.map, 0.0);
  const std::array<std::uint8_t, 3> want{to_u8(lo.r), to_u8(lo.g), to_u8(lo.b)};
  // Cells 0..31 hold values <= 0 (cell 31 samples 0 on its right half and bilinear mixes
  // it with cell 32's 0.078 only for c > 31.5): pixels x < 62 sample cells 0..31 alone.
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 62; ++x) ASSERT_EQ(pixel(k.frame, x, y), want) << x << "," << y;
  const reference::SliceImage ref = render_reference(p, c);
  const Accuracy a = measure(p, k.frame, ref, 1e-4);
  EXPECT_LE(a.max_lsb_interior, 1);
}

double lobes(double r, double theta) { return 0.5 + 0.3 * std::cos(theta) * std::sin(r) + 0.2 * std::cos(2.0 * theta); }

TEST(SliceFailure, SphericalAxisHasNoNaNAndNoSeam) {
  SliceCase c;
  c.grid.metric = Metric::spherical;
  c.grid.resolution = {48, 40};
  c.grid.extent = {{0.0, 3.0}};
  c.field = lobes;
  for (int w : {161, 160}) {  // odd: a column sits on X = 0 exactly; even: the axis between two
    c.render.width = c.render.height = w;
    const Prepared p = prepare(c);
    const KernelFrame k = render_kernel(p, {CellBox{{0, 0, 0}, {48, 40, 1}}}, c);
    EXPECT_EQ(k.non_finite, 0u);
    for (const proto::Tile& t : k.tiles) EXPECT_FALSE(to_float_tile(t).error);
    const std::array<std::uint8_t, 3> bg = code8(c.background);
    // Mirror: the image is its own reflection about X = 0, and every pixel of the disk,
    // the axis included, shows the field.
    int worst = 0;
    for (int y = 0; y < w; ++y)
      for (int x = 0; x < w; ++x) {
        const auto a = pixel(k.frame, x, y), b = pixel(k.frame, w - 1 - x, y);
        for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(int{a[ch]} - int{b[ch]}));
        const double X = p.view.window.lo[0] + (x + 0.5) * (p.view.window.hi[0] - p.view.window.lo[0]) / w;
        const double Z = p.view.window.hi[1] - (y + 0.5) * (p.view.window.hi[1] - p.view.window.lo[1]) / w;
        if (std::hypot(X, Z) < 3.0 - 1e-3) {
          EXPECT_NE(pixel(k.frame, x, y), bg) << x << "," << y;
        }
      }
    std::printf("[slice failure] spherical axis, width %d: mirror asymmetry max %d LSB\n", w, worst);
    EXPECT_LE(worst, 1);
    // And the axis column matches the reference: no seam of another colour at X = 0.
    const reference::SliceImage ref = render_reference(p, c);
    const Accuracy a = measure(p, k.frame, ref, 1e-4);
    EXPECT_LE(a.max_lsb_interior, 1);
  }
}

void expect_background_below(const SliceCase& c, double r_min, double r_max, const std::string& name) {
  const Prepared p = prepare(c);
  const KernelFrame k = render_kernel(p, {CellBox{{0, 0, 0}, {c.grid.resolution[0], c.grid.resolution[1], 1}}}, c);
  const std::array<std::uint8_t, 3> bg = code8(c.background);
  const int w = p.view.width, h = p.view.height;
  std::int64_t inner = 0, drawn = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double X = p.view.window.lo[0] + (x + 0.5) * (p.view.window.hi[0] - p.view.window.lo[0]) / w;
      const double Z = p.view.window.hi[1] - (y + 0.5) * (p.view.window.hi[1] - p.view.window.lo[1]) / h;
      const double r = std::hypot(X, Z);
      if (r < r_min - 1e-3) {
        ++inner;
        EXPECT_EQ(pixel(k.frame, x, y), bg) << name << " " << x << "," << y;
      } else if (r > r_min + 1e-3 && r < r_max - 1e-3) {
        ++drawn;
        EXPECT_NE(pixel(k.frame, x, y), bg) << name << " " << x << "," << y;
      }
    }
  std::printf("[slice failure] %s: %lld px below r_min left as background, %lld px drawn\n", name.c_str(),
              static_cast<long long>(inner), static_cast<long long>(drawn));
  EXPECT_GT(inner, 0);
  EXPECT_GT(drawn, 0);
}

TEST(SliceFailure, BelowTheInnerRadiusIsBackground) {
  SliceCase c;
  c.grid.metric = Metric::spherical;
  c.grid.resolution = {40, 40};
  c.grid.extent = {{1.0, 3.0}};
  c.render.width = c.render.height = 128;
  c.field = lobes;
  expect_background_below(c, 1.0, 3.0, "spherical r in [1, 3]");
  // Kerr-Schild, grid starting outside the horizon (r_h = 1.436 at a = 0.9): the horizon and
  // the gap up to r_min are background.
  c.grid.metric = Metric::kerr_schild;
  c.grid.ks_a = 0.9;
  c.grid.extent = {{2.0, 6.0}};
  expect_background_below(c, 2.0, 6.0, "kerr_schild r in [2, 6]");
  // Grid reaching inside the horizon: drawn there, only r < r_min is background.
  c.grid.extent = {{1.1, 6.0}};
  expect_background_below(c, 1.1, 6.0, "kerr_schild r in [1.1, 6]");
}

TEST(SliceFailure, GridOneCellThick) {
  SliceCase c = square_flat();
  c.grid.resolution = {50, 1};
  c.grid.extent = {{0.0, 5.0}, {0.0, 0.2}};
  c.render.width = 250;
  c.render.height = 50;
  c.field = [](double x, double) { return 0.5 + 0.4 * std::sin(x); };
  expect_matches_reference(c, "grid 50 x 1 cells");
}

TEST(SliceFailure, MismatchedInputsAreRejectedNotRendered) {
  const SliceCase c = square_flat();
  const Prepared p = prepare(c);
  std::vector<ScalarBlock> blocks = make_blocks(p.field, {CellBox{{0, 0, 0}, {64, 64, 1}}});
  const ScalarBlock* b = &blocks[0];
  const std::uint32_t order[] = {0, 1};
  EXPECT_THROW(render_slice(slice_runtime(), p.view, p.geometry, std::span<const ScalarBlock* const>(&b, 1), p.lut,
                            p.norm, WireFormat::rgba8, std::span<const std::uint32_t>(order, 2)),
               std::invalid_argument);
  ScalarBlock outside(CellBox{{60, 0, 0}, {8, 64, 1}}, 2);  // leaves the 64-cell grid
  const ScalarBlock* o = &outside;
  EXPECT_THROW(render_slice(slice_runtime(), p.view, p.geometry, std::span<const ScalarBlock* const>(&o, 1), p.lut,
                            p.norm, WireFormat::rgba8, std::span<const std::uint32_t>(order, 1)),
               std::invalid_argument);
}

TEST(SliceFailure, BlockOutsideTheWindowSendsAHeaderOnlyTile) {
  SliceCase c = square_flat();
  c.render.extent.axis[0] = std::array<double, 2>{0.0, 0.25};
  c.render.extent.axis[1] = std::array<double, 2>{0.0, 0.25};
  const Prepared p = prepare(c);
  const CellBox global{{0, 0, 0}, {64, 64, 1}};
  const KernelFrame k = render_kernel(p, split_even(global, {2, 2, 1}), c);
  ASSERT_EQ(k.tiles.size(), 4u);
  EXPECT_FALSE(k.tiles[0].box.empty());  // the block holding [0, 0.5]^2
  for (int i = 1; i < 4; ++i) {
    EXPECT_TRUE(k.tiles[i].box.empty()) << i;
    EXPECT_TRUE(k.tiles[i].pixels.empty()) << i;
    EXPECT_EQ(k.tiles[i].canvas_width, 128u);
    EXPECT_EQ(k.tiles[i].order_position, static_cast<std::uint32_t>(i));
  }
}

}  // namespace
}  // namespace helio::test
