#include "proto/composite_routing.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace helio::proto {
namespace {

// For both modes and every (N, K) up to 12: what the sender sends is exactly what each
// receiver says it receives, one tile per owned position and destination.
TEST(CompositeRouting, SenderAndReceiverAgree) {
  for (CompositeMode mode : {CompositeMode::ordered, CompositeMode::abuffer})
    for (std::uint32_t n = 1; n <= 12; ++n)
      for (std::uint32_t k = 1; k <= 12; ++k) {
        const RoutingShape shape{mode, n, k, 10};
        std::vector<std::vector<std::uint32_t>> received(k);
        for (std::uint32_t p = 0; p < n; ++p)
          for (const TileDestination& d : tile_destinations(shape, p)) {
            ASSERT_LT(d.rank, k);
            const RankShare share = rank_share(shape, d.rank);
            EXPECT_TRUE(share.positions.contains(p)) << to_string(mode) << " N " << n << " K " << k;
            EXPECT_EQ(d.whole_tile, share.whole_tiles);
            EXPECT_EQ(d.rows.y0, share.rows.y0);
            EXPECT_EQ(d.rows.y1, share.rows.y1);
            received[d.rank].push_back(p);
          }
        for (std::uint32_t c = 0; c < k; ++c)
          EXPECT_EQ(received[c].size(), rank_share(shape, c).positions.size())
              << to_string(mode) << " N " << n << " K " << k << " rank " << c;
      }
}

// Ordered: one destination, the whole tile, at compositor_rank_for; ranks own their run.
TEST(CompositeRouting, OrderedIsOneRankPerTile) {
  const RoutingShape shape{CompositeMode::ordered, 5, 2, 64};
  for (std::uint32_t p = 0; p < 5; ++p) {
    const std::vector<TileDestination> d = tile_destinations(shape, p);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].rank, compositor_rank_for(p, 5, 2));
    EXPECT_TRUE(d[0].whole_tile);
    EXPECT_EQ(d[0].rows.y0, 0u);
    EXPECT_EQ(d[0].rows.y1, 64u);
  }
  EXPECT_EQ(rank_share(shape, 1).positions.begin, run_of(1, 5, 2).begin);
  EXPECT_EQ(rank_share(shape, 1).positions.end, run_of(1, 5, 2).end);
  // No compositor ranks: rank 0, as compositor_rank_for has it.
  EXPECT_EQ(tile_destinations({CompositeMode::ordered, 5, 0, 64}, 3).front().rank, 0u);
}

// A-buffer: every rank, each its strip; the strips cover the region's rows in rank order.
TEST(CompositeRouting, AbufferIsEveryRankItsStrip) {
  const RoutingShape shape{CompositeMode::abuffer, 3, 4, 10};
  const std::vector<TileDestination> d = tile_destinations(shape, 2);
  ASSERT_EQ(d.size(), 4u);
  std::uint32_t next = 0;
  for (std::uint32_t c = 0; c < 4; ++c) {
    EXPECT_EQ(d[c].rank, c);
    EXPECT_FALSE(d[c].whole_tile);
    EXPECT_EQ(d[c].rows.y0, strip_rows(10, 4, c).y0);
    EXPECT_EQ(d[c].rows.y0, next);
    next = d[c].rows.y1;
    EXPECT_EQ(rank_share(shape, c).positions.size(), 3u);
  }
  EXPECT_EQ(next, 10u);
  EXPECT_TRUE(tile_destinations({CompositeMode::abuffer, 3, 0, 10}, 0).empty());
}

}  // namespace
}  // namespace helio::proto
