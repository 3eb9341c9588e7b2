// One global field split into 2, 3, 4, 8 and 9 blocks (uneven splits and a one-cell-thick
// block among them), rendered per block and composited like the daemon, must give the
// one-block image. Blocks paint disjoint pixel sets, so the composite is identical, not just
// within 1 LSB; the test asserts both.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "compositor/tile_decode.hpp"
#include "tests/slice_support.hpp"

namespace helio::test {
namespace {

struct Split {
  const char* name;
  std::array<std::vector<std::int64_t>, 3> cuts;  // in fractions of 1000 of each axis
};

// Cuts given as per-mille of the axis so the same splits fit any grid.
std::vector<CellBox> make_split(const CellBox& g, const Split& s) {
  std::array<std::vector<std::int64_t>, 3> cuts;
  for (int a = 0; a < 2; ++a)
    for (auto c : s.cuts[a]) cuts[a].push_back(g.n[a] * c / 1000);
  return split_at(g, cuts);
}

const Split kSplits[] = {
    {"2 (2x1)", {{{500}, {}, {}}}},
    {"3 (uneven 3x1)", {{{170, 610}, {}, {}}}},
    {"4 (2x2 uneven)", {{{330}, {720}, {}}}},
    {"8 (2x4 uneven)", {{{450}, {125, 500, 810}, {}}}},
    {"9 (3x3 uneven)", {{{210, 640}, {300, 330}, {}}}},
};

void expect_seamless(const SliceCase& c, const std::string& name) {
  const Prepared p = prepare(c);
  const CellBox global{{0, 0, 0}, {c.grid.resolution[0], c.grid.resolution[1], 1}};
  const KernelFrame one = render_kernel(p, {global}, c);
  for (const Split& s : kSplits) {
    const std::vector<CellBox> boxes = make_split(global, s);
    const KernelFrame many = render_kernel(p, boxes, c);
    const ImageDiff d = compare(one.frame, many.frame);
    // Every painted pixel belongs to exactly one tile.
    std::vector<int> painted(static_cast<std::size_t>(p.view.width) * p.view.height, 0);
    for (const proto::Tile& t : many.tiles) {
      const DecodedTile dt = to_float_tile(t);
      ASSERT_FALSE(dt.error) << dt.error.message;
      for (std::uint32_t y = dt.tile.box.y0; y < dt.tile.box.y1(); ++y)
        for (std::uint32_t x = dt.tile.box.x0; x < dt.tile.box.x1(); ++x)
          if (dt.tile.at(x, y)[3] > 0.0f) ++painted[static_cast<std::size_t>(y) * p.view.width + x];
    }
    int overlaps = 0;
    for (int n : painted) overlaps += n > 1;
    std::printf("[slice seamless] %-22s split %-15s (%zu blocks): %s, %d px painted twice\n", name.c_str(), s.name,
                boxes.size(), d.summary().c_str(), overlaps);
    EXPECT_LE(d.max_lsb, 1) << name << " " << s.name;
    EXPECT_EQ(d.pixels_differing, 0) << name << " " << s.name;
    EXPECT_EQ(overlaps, 0) << name << " " << s.name;
  }
}

double smooth(double x, double y) {
  return 0.5 + 0.3 * std::sin(2.3 * x + 0.2) * std::cos(1.7 * y) + 0.2 * std::exp(-((x - 0.4) * (x - 0.4) + y * y) * 4.0);
}
double lobes(double r, double theta) {
  return 0.5 + 0.3 * std::cos(3.0 * theta) * std::exp(-0.3 * (r - 2.0) * (r - 2.0)) + 0.2 * std::sin(2.0 * r) * std::sin(theta);
}

SliceCase flat() {
  SliceCase c;
  c.grid.resolution = {80, 60};
  c.grid.extent = {{-1.0, 1.0}, {-0.6, 0.9}};
  c.render.width = 160;
  c.render.height = 144;
  c.field = smooth;
  return c;
}

SliceCase meridional(Metric m, double r_lo, double r_hi) {
  SliceCase c;
  c.grid.metric = m;
  c.grid.resolution = {60, 40};
  c.grid.extent = {{r_lo, r_hi}};
  c.render.width = 160;
  c.render.height = 160;
  c.field = lobes;
  return c;
}

TEST(SliceSeamless, Cartesian) { expect_seamless(flat(), "cartesian"); }

TEST(SliceSeamless, CartesianOneCellThickBlock) {
  SliceCase c = flat();
  const Prepared p = prepare(c);
  const CellBox global{{0, 0, 0}, {80, 60, 1}};
  const KernelFrame one = render_kernel(p, {global}, c);
  // A one-cell column and a one-cell row cross the grid.
  const KernelFrame many = render_kernel(p, split_at(global, {{{37, 38}, {20, 21}, {}}}), c);
  const ImageDiff d = compare(one.frame, many.frame);
  std::printf("[slice seamless] one-cell-thick blocks (9 blocks): %s\n", d.summary().c_str());
  EXPECT_EQ(d.pixels_differing, 0);
}

TEST(SliceSeamless, SphericalMirror) {
  SliceCase c = meridional(Metric::spherical, 0.0, 4.0);
  c.render.width = c.render.height = 161;  // odd: the middle column samples theta = 0 and pi exactly
  expect_seamless(c, "spherical mirror");
}

TEST(SliceSeamless, PixelCentresExactlyOnFacesAreDrawnOnce) {
  // A 129 x 129 frame whose pixel centres fall exactly on x, y = 0, 1/128, ..., 1: on both
  // outer faces of the grid (closed: drawn) and on every block face (owned by one block).
  SliceCase c = flat();
  c.grid.resolution = {64, 64};
  c.grid.extent = {{0.0, 1.0}, {0.0, 1.0}};
  c.render.width = c.render.height = 129;
  Prepared p = prepare(c);
  const double h = 1.0 / 128;
  p.view.window = {{-h / 2, -h / 2}, {1 + h / 2, 1 + h / 2}};
  const CellBox global{{0, 0, 0}, {64, 64, 1}};
  const KernelFrame one = render_kernel(p, {global}, c);
  const std::array<std::uint8_t, 3> bg{to_u8(c.background[0]), to_u8(c.background[1]), to_u8(c.background[2])};
  int background = 0;
  for (std::size_t i = 0; i < one.frame.pixels.size(); i += 3)
    background += one.frame.pixels[i] == bg[0] && one.frame.pixels[i + 1] == bg[1] && one.frame.pixels[i + 2] == bg[2];
  EXPECT_EQ(background, 0);  // the outer rows and columns sit on the closed faces
  const reference::SliceImage ref = render_reference(p, c);
  const Accuracy a = measure(p, one.frame, ref, 1e-4);
  EXPECT_LE(a.max_lsb_interior, 1);
  EXPECT_EQ(a.over_1, 0);
  for (const Split& s : kSplits) {
    const KernelFrame many = render_kernel(p, make_split(global, s), c);
    std::int64_t painted = 0;
    for (const proto::Tile& t : many.tiles) {
      const DecodedTile dt = to_float_tile(t);
      for (std::size_t i = 3; i < dt.tile.rgba.size(); i += 4) painted += dt.tile.rgba[i] > 0.0f;
    }
    EXPECT_EQ(painted, 129 * 129) << s.name;
    EXPECT_EQ(compare(one.frame, many.frame).pixels_differing, 0) << s.name;
  }
}

TEST(SliceSeamless, SphericalHalfDisk) {
  SliceCase c = meridional(Metric::spherical, 0.0, 4.0);
  c.render.mirror = false;
  c.render.width = 96;
  c.render.height = 192;
  expect_seamless(c, "spherical half disk");
}

TEST(SliceSeamless, QSpherical) {
  SliceCase c = meridional(Metric::qspherical, 1.0, 30.0);
  c.grid.qsph_h = 0.3;
  c.field = [](double r, double th) { return lobes(0.2 * r, th); };
  expect_seamless(c, "qspherical h=0.3");
}

TEST(SliceSeamless, KerrSchild) {
  SliceCase c = meridional(Metric::kerr_schild, 1.0, 8.0);
  c.grid.ks_a = 0.9;
  expect_seamless(c, "kerr_schild a=0.9");
}

TEST(SliceSeamless, FlatDome) {
  SliceCase c = flat();
  c.render.width = c.render.height = 144;
  c.render.dome.enable = true;
  c.render.dome.projection = DomeProjection::gnomonic;
  c.render.dome.fov = 150.0;
  expect_seamless(c, "flat dome gnomonic 150");
}

TEST(SliceSeamless, SphericalDome) {
  SliceCase c = meridional(Metric::spherical, 0.3, 4.0);
  c.render.dome.enable = true;
  expect_seamless(c, "spherical dome");
}

}  // namespace
}  // namespace helio::test
