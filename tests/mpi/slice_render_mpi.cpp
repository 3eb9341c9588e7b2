// 2D slices rendered by real MPI ranks (halo over MPI), composited on rank 0, against the
// one-block image rendered on rank 0 alone.
#include <gtest/gtest.h>
#include <mpi.h>

#include "tests/mpi/mpi_support.hpp"

#include <cmath>
#include <numbers>

#include "sim_side/field/halo_exchange.hpp"
#include "tests/mpi/tile_gather.hpp"
#include "tests/slice_support.hpp"

namespace helio::test {
namespace {


void expect_seamless_over_ranks(const SliceCase& c, const std::string& name) {
  const Prepared p = prepare(c);
  const int n = world_size();
  const std::array<int, 3> parts = n == 4 ? std::array<int, 3>{2, 2, 1} : std::array<int, 3>{n, 1, 1};
  const auto boxes = split_even(p.field.box, parts);
  const CellBox mine_box = boxes[static_cast<std::size_t>(world_rank())];
  HaloExchange halo({mine_box}, p.field.box, 2, MPI_COMM_WORLD);
  ScalarBlock block = block_of(p.field, mine_box);
  poison_ghosts(block, std::nanf(""));
  halo.fill({&block});
  const ScalarBlock* ptr = &block;
  const std::uint32_t pos = static_cast<std::uint32_t>(world_rank());
  SliceRenderResult r = render_slice(slice_runtime(), p.view, p.geometry, {&ptr, 1}, p.lut, p.norm, c.render.wire, {&pos, 1});
  const auto tiles = gather_tiles(r.tiles, MPI_COMM_WORLD);
  if (world_rank() != 0) return;
  ASSERT_EQ(tiles.size(), static_cast<std::size_t>(n));
  const Rgb8Image split = composite(tiles, p.view.width, p.view.height, c.background);
  const Rgb8Image whole = render_kernel(p, {p.field.box}, c).frame;
  const ImageDiff d = compare(split, whole);
  std::printf("[slice mpi %d ranks] %s: %s\n", n, name.c_str(), d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1) << name;
  EXPECT_EQ(d.pixels_differing, 0) << name;  // disjoint tiles: identical, not merely close
}

TEST(SliceRenderMpi, CartesianAcrossRanks) {
  SliceCase c;
  c.grid.resolution = {96, 64};
  c.grid.extent = {{-2.0, 2.0}, {-1.0, 1.5}};
  c.render.width = 160;
  c.render.height = 120;
  c.field = [](double x, double y) { return 0.5 + 0.4 * std::sin(2.1 * x) * std::cos(1.7 * y); };
  expect_seamless_over_ranks(c, "cartesian");
}

TEST(SliceRenderMpi, MirroredSphericalAcrossRanks) {
  SliceCase c;
  c.grid.resolution = {64, 48};
  c.grid.metric = Metric::spherical;
  c.grid.extent = {{1.0, 10.0}, {0.0, std::numbers::pi}};
  c.render.width = 129;
  c.render.height = 129;
  c.field = [](double r, double th) { return std::exp(-0.2 * r) * (1.2 + std::cos(3 * th)); };
  c.min = 0.0;
  c.max = 1.8;
  expect_seamless_over_ranks(c, "spherical, mirror");
}

}  // namespace
}  // namespace helio::test
