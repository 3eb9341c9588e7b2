#include "sim_side/field/halo_exchange.hpp"

#include "sim_side/field/decomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

namespace helio {
namespace {

float field(const std::array<std::int64_t, 3>& c) {
  return static_cast<float>(c[0] * 1.0 + c[1] * 1000.0 + c[2] * 1.0e6);
}

void check_all_ghosts(const CellBox& global, int dim, const std::vector<CellBox>& boxes) {
  HaloExchange halo(boxes, global, dim, MPI_COMM_NULL);
  std::vector<std::unique_ptr<ScalarBlock>> owned;
  std::vector<ScalarBlock*> blocks;
  for (const CellBox& b : boxes) {
    owned.push_back(std::make_unique<ScalarBlock>(b, dim));
    std::fill(owned.back()->data.begin(), owned.back()->data.end(), -1.0f);  // poison ghosts
    BlockView v = owned.back()->active();
    for (std::int64_t k = 0; k < b.n[2]; ++k)
      for (std::int64_t j = 0; j < b.n[1]; ++j)
        for (std::int64_t i = 0; i < b.n[0]; ++i) v.at(i, j, k) = field({b.lo[0] + i, b.lo[1] + j, b.lo[2] + k});
    blocks.push_back(owned.back().get());
  }
  halo.fill(blocks);
  int checked = 0;
  for (const auto& blk : owned) {
    const auto e = blk->extent();
    for (std::int64_t k = 0; k < e[2]; ++k)
      for (std::int64_t j = 0; j < e[1]; ++j)
        for (std::int64_t i = 0; i < e[0]; ++i) {
          std::array<std::int64_t, 3> c{blk->box.lo[0] + i - blk->ghost(0), blk->box.lo[1] + j - blk->ghost(1),
                                        blk->box.lo[2] + k - blk->ghost(2)};
          std::array<std::int64_t, 3> s = c;
          for (int a = 0; a < 3; ++a) s[a] = std::clamp(s[a], global.lo[a], global.lo[a] + global.n[a] - 1);
          ASSERT_EQ(blk->at(c), field(s)) << "cell " << c[0] << "," << c[1] << "," << c[2];
          ++checked;
        }
  }
  EXPECT_GT(checked, 0);
}

TEST(HaloExchange, SingleBlockClampsAtTheGlobalBoundary) {
  CellBox g;
  g.n = {5, 4, 3};
  check_all_ghosts(g, 3, {g});
}

TEST(HaloExchange, UnevenThreeDimensionalSplit) {
  CellBox g;
  g.lo = {2, -3, 0};
  g.n = {9, 7, 6};
  check_all_ghosts(g, 3, split_at(g, {{{4, 5}, {1}, {3}}}));
}

TEST(HaloExchange, OneCellThickBlocks) {
  CellBox g;
  g.n = {4, 3, 3};
  check_all_ghosts(g, 3, split_at(g, {{{1, 2, 3}, {1, 2}, {}}}));
}

TEST(HaloExchange, TwoDimensionalBlocksHaveNoGhostAlongTheThirdAxis) {
  CellBox g;
  g.n = {8, 6, 1};
  const auto boxes = split_at(g, {{{3}, {2, 5}, {}}});
  check_all_ghosts(g, 2, boxes);
  ScalarBlock b(boxes[0], 2);
  EXPECT_EQ(b.extent()[2], 1);
}

TEST(HaloExchange, KnowsEveryBoxAndItsOwner) {
  CellBox g;
  g.n = {6, 6, 6};
  const auto boxes = split_at(g, {{{3}, {3}, {3}}});
  HaloExchange halo(boxes, g, 3, MPI_COMM_NULL);
  EXPECT_EQ(halo.boxes(), boxes);
  EXPECT_EQ(halo.owners(), std::vector<int>(8, 0));
  EXPECT_EQ(halo.local_indices().size(), 8u);
}

}  // namespace
}  // namespace helio
