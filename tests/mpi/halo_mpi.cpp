// The halo exchange over real MPI ranks, one or two blocks per rank, uneven sizes.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>

#include "sim_side/field/halo_exchange.hpp"
#include "tests/render_harness.hpp"

namespace helio {
namespace {

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

void run(const CellBox& global, int dim, const std::vector<CellBox>& all, int per_rank) {
  const auto field = test::make_field(global, dim, [](double x, double y, double z) { return x + 100 * y + 1e4 * z; });
  std::vector<CellBox> mine;
  for (std::size_t b = 0; b < all.size(); ++b)
    if (static_cast<int>(b) / per_rank % size() == rank() && static_cast<int>(b) / per_rank < size()) mine.push_back(all[b]);
  HaloExchange halo(mine, global, dim, MPI_COMM_WORLD);
  std::vector<ScalarBlock> blocks;
  for (const CellBox& b : mine) {
    blocks.push_back(test::block_of(field, b));
    test::poison_ghosts(blocks.back(), -1.0f);  // an unfilled ghost must not pass as a zero
  }
  std::vector<ScalarBlock*> ptrs;
  for (auto& b : blocks) ptrs.push_back(&b);
  halo.fill(ptrs);
  EXPECT_EQ(halo.boxes().size(), static_cast<std::size_t>(per_rank * size()));
  for (const ScalarBlock& blk : blocks) {
    const auto e = blk.extent();
    for (std::int64_t k = 0; k < e[2]; ++k)
      for (std::int64_t j = 0; j < e[1]; ++j)
        for (std::int64_t i = 0; i < e[0]; ++i) {
          std::array<std::int64_t, 3> c{blk.box.lo[0] + i - blk.ghost(0), blk.box.lo[1] + j - blk.ghost(1),
                                        blk.box.lo[2] + k - blk.ghost(2)};
          std::array<std::int64_t, 3> s = c;
          for (int a = 0; a < 3; ++a) s[a] = std::clamp(s[a], global.lo[a], global.lo[a] + global.n[a] - 1);
          ASSERT_EQ(blk.at(c), field.at(s[0], s[1], s[2])) << "rank " << rank() << " cell " << c[0] << "," << c[1] << "," << c[2];
        }
  }
}

TEST(HaloMpi, OneBlockPerRank3D) {
  CellBox g;
  g.n = {9, 8, 7};
  std::array<int, 3> parts{size(), 1, 1};
  if (size() == 4) parts = {2, 2, 1};
  run(g, 3, test::split_even(g, parts), 1);
}

TEST(HaloMpi, TwoUnevenBlocksPerRank2D) {
  CellBox g;
  g.n = {13, 9, 1};
  run(g, 2, test::split_even(g, {2 * size(), 1, 1}), 2);
}

}  // namespace
}  // namespace helio
