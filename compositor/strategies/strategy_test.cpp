#include "compositor/strategies/strategy.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "compositor/abuffer_merge.hpp"
#include "compositor/ordered_reduce.hpp"

namespace helio {
namespace {

FloatTile solid(proto::PixelBox box, float a) {
  FloatTile t = transparent_tile(box);
  for (std::size_t i = 0; i < t.rgba.size(); i += 4) t.rgba[i] = t.rgba[i + 3] = a;
  return t;
}

FragmentTile fragment(proto::PixelBox box, float a, float depth, std::uint32_t pos) {
  FragmentTile f;
  f.box = box;
  f.order_position = f.sim_rank = pos;
  f.rgba = solid(box, a).rgba;
  f.depth.assign(static_cast<std::size_t>(box.area()), depth);
  return f;
}

TEST(Strategy, RegistryNamesOneStrategyPerMode) {
  EXPECT_STREQ(strategy_for(proto::CompositeMode::ordered).name, "ordered-tree");
  EXPECT_STREQ(strategy_for(proto::CompositeMode::abuffer).name, "depth-merge");
  EXPECT_NE(strategy_for(proto::CompositeMode::ordered).composite, nullptr);
  EXPECT_NE(strategy_for(proto::CompositeMode::abuffer).composite, nullptr);
}

// One rank (no MPI): the ordered strategy is the ordered reduction of the run, with the
// frame's bookkeeping carried along.
TEST(Strategy, OrderedTreeAloneIsTheOrderedReduction) {
  AssembledFrame a;
  a.tiles = {solid({0, 0, 3, 2}, 0.5f), solid({1, 1, 3, 3}, 0.25f)};
  a.sim_ranks = {0, 1};
  a.bytes = 42;
  std::vector<FloatTile> copy = a.tiles;
  const FloatTile expected = ordered_reduce(std::move(copy));
  const TreeResult r = strategy_for(proto::CompositeMode::ordered).composite(a, StrategyContext{});
  EXPECT_TRUE(r.error.empty());
  EXPECT_EQ(r.part.tile.box, expected.box);
  EXPECT_EQ(r.part.tile.rgba, expected.rgba);
  EXPECT_EQ(r.part.sim_ranks, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(r.part.bytes, 42u);
}

// One rank of two: the depth merge keeps this rank's strip (proto::rank_share) only.
TEST(Strategy, DepthMergeMergesThisRanksStrip) {
  AssembledFrame a;
  a.fragments = {fragment({0, 0, 4, 4}, 0.5f, 2.0f, 0), fragment({0, 0, 4, 4}, 0.25f, 1.0f, 1)};
  a.sim_ranks = {0, 1};
  StrategyContext c;
  c.rank = 1;
  c.routing = {proto::CompositeMode::abuffer, 2, 2, 4};
  const FloatTile expected = merge_abuffer_rows(a.fragments, 2, 4);
  const TreeResult r = strategy_for(proto::CompositeMode::abuffer).composite(a, c);
  EXPECT_EQ(r.part.tile.box, (proto::PixelBox{0, 2, 4, 2}));
  EXPECT_EQ(r.part.tile.box, expected.box);
  EXPECT_EQ(r.part.tile.rgba, expected.rgba);
  EXPECT_EQ(r.part.sim_ranks, (std::vector<std::uint32_t>{0, 1}));
}

}  // namespace
}  // namespace helio
