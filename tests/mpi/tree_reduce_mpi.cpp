// The compositor's MPI tree (compositor/tree_reduce.hpp) across real ranks: the root's frame
// must equal the ordered reduction of every rank's part done in one process, for the world
// communicator and for a sub-communicator with an odd number of ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <random>

#include "compositor/ordered_reduce.hpp"
#include "compositor/tree_reduce.hpp"

namespace helio {
namespace {

constexpr std::uint32_t kCanvas = 40;

// Rank r's part, regenerated identically on the root from the same seed.
TreePart part_of(int rank) {
  std::mt19937 rng(1234u + static_cast<unsigned>(rank));
  std::uniform_int_distribution<std::uint32_t> pos(0, kCanvas - 1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  TreePart p;
  p.sim_ranks = {static_cast<std::uint32_t>(2 * rank), static_cast<std::uint32_t>(2 * rank + 1)};
  p.bytes = 100u + static_cast<std::uint64_t>(rank);
  if (rank == 1) return p;  // one rank has nothing to show
  const std::uint32_t x0 = pos(rng), y0 = pos(rng);
  p.tile = transparent_tile({x0, y0, 1 + pos(rng) % (kCanvas - x0), 1 + pos(rng) % (kCanvas - y0)});
  for (std::size_t i = 0; i < p.tile.rgba.size(); i += 4) {
    const float a = 0.6f * u(rng);
    p.tile.rgba[i + 3] = a;
    for (int c = 0; c < 3; ++c) p.tile.rgba[i + c] = a * u(rng);
  }
  return p;
}

void check_tree(MPI_Comm comm, TreeEncoding encoding, float tolerance) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  TreeResult r = tree_reduce(part_of(rank), comm, 77, encoding);
  if (rank != 0) {
    EXPECT_TRUE(r.part.tile.empty());
    return;
  }
  ASSERT_EQ(r.error, "");
  std::vector<FloatTile> all;
  std::vector<std::uint32_t> ranks;
  std::uint64_t bytes = 0;
  for (int c = 0; c < size; ++c) {
    TreePart p = part_of(c);
    all.push_back(std::move(p.tile));
    ranks.insert(ranks.end(), p.sim_ranks.begin(), p.sim_ranks.end());
    bytes += p.bytes;
  }
  const FloatTile expect = ordered_reduce(std::move(all));
  EXPECT_EQ(r.part.sim_ranks, ranks);
  EXPECT_EQ(r.part.bytes, bytes);
  ASSERT_EQ(r.part.tile.box, expect.box);
  float worst = 0;
  for (std::size_t i = 0; i < expect.rgba.size(); ++i)
    worst = std::max(worst, std::fabs(r.part.tile.rgba[i] - expect.rgba[i]));
  EXPECT_LE(worst, tolerance) << to_string(encoding) << " over " << size << " ranks";
  // Rank 1's part has no pixels, but its header (32 bytes + 2 simulation ranks) still comes.
  if (size > 1) {
    EXPECT_GE(r.stats.bytes_received, 40u);
  }
}

TEST(TreeReduceMpi, Float32TreeEqualsTheInProcessReduction) {
  // Same pairing as ordered_reduce when each rank holds one tile: identical operations.
  check_tree(MPI_COMM_WORLD, TreeEncoding::float32, 1e-6f);
}

// binary16 keeps 11 significant bits: each hop rounds a value in [0, 1] by at most 2^-12,
// and log2 K hops stay far below one 8-bit step (1/255).
TEST(TreeReduceMpi, HalfTreeStaysFarBelowOne8BitStep) {
  check_tree(MPI_COMM_WORLD, TreeEncoding::half, 0.1f / 255.0f);
}

TEST(TreeReduceMpi, OddSubCommunicator) {
  int world = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &world);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int members = size > 2 ? 3 : 1;
  MPI_Comm sub = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, world < members ? 0 : MPI_UNDEFINED, world, &sub);
  if (sub != MPI_COMM_NULL) {
    check_tree(sub, TreeEncoding::float32, 1e-6f);
    MPI_Comm_free(&sub);
  }
}

}  // namespace
}  // namespace helio
