#include "proto/routing.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace helio::proto {
namespace {

// For every (N, K) pair up to 40: each position maps to exactly one rank, that rank's run
// contains it and no other run does, runs tile [0, N) front to back in rank order, and their
// sizes differ by at most one.
TEST(Routing, EveryPositionHasOneOwnerAndRunsAreContiguous) {
  for (std::uint32_t n = 1; n <= 40; ++n)
    for (std::uint32_t k = 1; k <= 40; ++k) {
      std::uint32_t next = 0, smallest = n, largest = 0;
      for (std::uint32_t c = 0; c < k; ++c) {
        const PositionRun run = run_of(c, n, k);
        ASSERT_EQ(run.begin, next) << "N " << n << " K " << k << " rank " << c;
        ASSERT_LE(run.begin, run.end);
        next = run.end;
        smallest = std::min(smallest, run.size());
        largest = std::max(largest, run.size());
      }
      ASSERT_EQ(next, n) << "runs must cover every position, N " << n << " K " << k;
      EXPECT_LE(largest - smallest, 1u) << "N " << n << " K " << k;
      for (std::uint32_t p = 0; p < n; ++p) {
        const std::uint32_t owner = compositor_rank_for(p, n, k);
        ASSERT_LT(owner, k);
        int holders = 0;
        for (std::uint32_t c = 0; c < k; ++c) holders += run_of(c, n, k).contains(p) ? 1 : 0;
        ASSERT_EQ(holders, 1) << "position " << p << " N " << n << " K " << k;
        ASSERT_TRUE(run_of(owner, n, k).contains(p)) << "position " << p << " N " << n << " K " << k;
        if (p > 0) {
          ASSERT_LE(compositor_rank_for(p - 1, n, k), owner) << "routing must be monotone";
        }
      }
    }
}

// The formula itself, on hand-checked cases: 5 positions on 2 ranks split 3 + 2
// (floor(2 * 2 / 5) = 0, floor(3 * 2 / 5) = 1), and more ranks than positions leave some empty.
TEST(Routing, HandCheckedSplits) {
  EXPECT_EQ(compositor_rank_for(2, 5, 2), 0u);
  EXPECT_EQ(compositor_rank_for(3, 5, 2), 1u);
  EXPECT_EQ(run_of(0, 5, 2).size(), 3u);
  EXPECT_EQ(run_of(1, 5, 2).size(), 2u);
  // 2 positions on 4 ranks: floor(p * 4 / 2) = 2p, so ranks 0 and 2 own one each.
  EXPECT_EQ(compositor_rank_for(1, 2, 4), 2u);
  EXPECT_EQ(run_of(0, 2, 4).size(), 1u);
  EXPECT_EQ(run_of(1, 2, 4).size(), 0u);
  EXPECT_EQ(run_of(2, 2, 4).size(), 1u);
  EXPECT_EQ(run_of(3, 2, 4).size(), 0u);
}

TEST(Routing, LargeCountsDoNotOverflow) {
  const std::uint32_t n = 4'000'000'000u, k = 3;
  EXPECT_EQ(compositor_rank_for(n - 1, n, k), k - 1);
  EXPECT_EQ(run_of(k - 1, n, k).end, n);
  EXPECT_EQ(compositor_rank_for(n + 5, n, k), k - 1);  // clamped, not trusted
}

}  // namespace
}  // namespace helio::proto
