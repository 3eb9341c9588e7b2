// scan_block: non-finite values counted among active cells only, the finite range over every
// stored cell, ghosts included, on one thread or the planes split among several.
#include "sim_side/field/block.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace helio {
namespace {

TEST(ScanBlock, CountsActiveNonFiniteAndRangesOverGhostsToo) {
  for (const int dim : {2, 3}) {
    CellBox box;
    box.lo = {3, -2, 0};
    box.n = {5, 4, dim == 3 ? 3 : 1};
    ScalarBlock b(box, dim);
    for (float& v : b.data) v = 0.5f;
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    b.at({4, -1, 0}) = nan;                       // active
    b.at({7, 1, dim == 3 ? 2 : 0}) = -inf;        // active, the last cell
    b.at({2, 0, 0}) = inf;                        // ghost: not counted
    b.at({5, 2, 0}) = -3.0f;                      // ghost row: in the range
    b.at({8, 0, 0}) = 9.0f;                       // ghost column: in the range
    // One thread, and the planes split among more threads than a 2D block has planes.
    for (const int threads : {1, 2, 4}) {
      const BlockScan s = scan_block(b, threads);
      EXPECT_EQ(s.non_finite, 2) << "dim " << dim << ", threads " << threads;
      EXPECT_EQ(s.lo, -3.0f) << "dim " << dim << ", threads " << threads;
      EXPECT_EQ(s.hi, 9.0f) << "dim " << dim << ", threads " << threads;
    }
    for (float& v : b.data) v = nan;
    const BlockScan none = scan_block(b);
    EXPECT_FALSE(none.lo <= none.hi);
    EXPECT_EQ(none.non_finite, box.n[0] * box.n[1] * box.n[2]);
  }
}

}  // namespace
}  // namespace helio
