// The explicit [demo] decomposition (MPI_Dims_create's choice is tested under MPI, in
// tests/mpi/demo_mpi.cpp).
#include "examples/demo_layout.hpp"

#include <gtest/gtest.h>

#include <set>

namespace helio::demo {
namespace {

GridConfig grid(std::vector<std::int64_t> res) {
  GridConfig g;
  g.resolution = std::move(res);
  for (std::size_t i = 0; i < g.resolution.size(); ++i) g.extent.push_back({0.0, 1.0});
  return g;
}

DemoOptions parts(std::vector<std::int64_t> p) {
  DemoOptions o;
  o.decomposition = std::move(p);
  o.decomposition_line = 17;
  return o;
}

// Every cell of the grid in exactly one box.
void expect_tiling(const std::vector<CellBox>& boxes, const GridConfig& g) {
  std::int64_t total = 1;
  for (auto n : g.resolution) total *= n;
  std::set<std::array<std::int64_t, 3>> seen;
  for (const CellBox& b : boxes)
    for (std::int64_t k = b.lo[2]; k < b.lo[2] + b.n[2]; ++k)
      for (std::int64_t j = b.lo[1]; j < b.lo[1] + b.n[1]; ++j)
        for (std::int64_t i = b.lo[0]; i < b.lo[0] + b.n[0]; ++i) EXPECT_TRUE(seen.insert({i, j, k}).second);
  EXPECT_EQ(static_cast<std::int64_t>(seen.size()), total);
}

TEST(DemoLayout, ExplicitUnevenSplit) {
  const GridConfig g = grid({64, 31});
  const Layout l = choose_layout(g, parts({3, 2}), 6);
  ASSERT_FALSE(l.error) << l.error->message;
  EXPECT_EQ(l.parts, (std::array<int, 3>{3, 2, 1}));
  ASSERT_EQ(l.boxes.size(), 6u);
  expect_tiling(l.boxes, g);
  // x1 fastest: ranks 0..2 along x1 at the lower x2 half; 64 = 21 + 21 + 22, 31 = 15 + 16.
  EXPECT_EQ(l.boxes[0].n[0], 21);
  EXPECT_EQ(l.boxes[2].n[0], 22);
  EXPECT_EQ(l.boxes[2].lo[0], 42);
  EXPECT_EQ(l.boxes[3].lo[1], 15);
  EXPECT_EQ(l.boxes[3].n[1], 16);
  EXPECT_EQ(l.boxes[5].lo, (std::array<std::int64_t, 3>{42, 15, 0}));
}

TEST(DemoLayout, ThreeDimensions) {
  const GridConfig g = grid({10, 9, 7});
  const Layout l = choose_layout(g, parts({1, 2, 3}), 6);
  ASSERT_FALSE(l.error);
  expect_tiling(l.boxes, g);
  EXPECT_EQ(l.boxes[1].lo[1], 4);  // 9 = 4 + 5
  EXPECT_EQ(l.boxes[2].lo[2], 2);  // 7 = 2 + 2 + 3
}

TEST(DemoLayout, ProductMustEqualTheRanks) {
  const Layout l = choose_layout(grid({64, 32}), parts({2, 3}), 4);
  ASSERT_TRUE(l.error);
  EXPECT_EQ(l.error->key, "demo.decomposition");
  EXPECT_EQ(l.error->line, 17);
  EXPECT_NE(l.error->message.find("[2, 3] makes 6 blocks but the run has 4 ranks"), std::string::npos) << l.error->message;
}

TEST(DemoLayout, NoMoreRanksThanCellsAlongAnAxis) {
  const Layout l = choose_layout(grid({64, 2}), parts({1, 3}), 3);
  ASSERT_TRUE(l.error);
  EXPECT_NE(l.error->message.find("3 ranks along axis 2, which has only 2 cells"), std::string::npos) << l.error->message;
  const Layout len = choose_layout(grid({64, 2}), parts({3}), 3);
  ASSERT_TRUE(len.error);
  EXPECT_NE(len.error->message.find("1 entries for a 2D grid"), std::string::npos) << len.error->message;
}

}  // namespace
}  // namespace helio::demo
