#include "sim_side/field/decomposition.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

const CellBox kGrid{{0, 0, 0}, {10, 6, 1}};

TEST(Decomposition, SplitEvenTilesTheGrid) {
  const auto boxes = split_even(kGrid, {3, 2, 1});
  ASSERT_EQ(boxes.size(), 6u);
  EXPECT_EQ(boxes[0], (CellBox{{0, 0, 0}, {3, 3, 1}}));
  EXPECT_EQ(boxes[2], (CellBox{{6, 0, 0}, {4, 3, 1}}));  // uneven: one cell more at the end
  EXPECT_EQ(decomposition_error(boxes, kGrid), "");
}

TEST(Decomposition, GapsOverlapsAndStraysAreNamed) {
  auto boxes = split_even(kGrid, {2, 1, 1});
  EXPECT_EQ(decomposition_error({boxes[0]}, kGrid), "the 1 blocks hold 30 cells, the grid 60 (blocks overlap or leave a gap)");
  EXPECT_EQ(decomposition_error({boxes[0], boxes[1], boxes[1]}, kGrid),
            "the 3 blocks hold 90 cells, the grid 60 (blocks overlap or leave a gap)");
  boxes[1].lo[1] = 1;  // reaches past the grid's last row
  EXPECT_EQ(decomposition_error(boxes, kGrid), "block 1 axis 2: cells 1..6 are not inside the grid's 0..5");
  boxes[1] = CellBox{{5, 0, 0}, {0, 6, 1}};
  EXPECT_EQ(decomposition_error(boxes, kGrid), "block 1 axis 1: cells 5..4 are not inside the grid's 0..9");
}

}  // namespace
}  // namespace helio
