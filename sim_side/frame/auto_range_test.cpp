// resolve_range: each policy over a sequence of frames, fixed ends, frames without usable
// values, and the widening that keeps min < max (and min > 0 for log) on a constant field.
#include "sim_side/frame/auto_range.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helio {
namespace {

SceneConfig automatic(RangePolicy policy, bool log = false) {
  SceneConfig s;
  s.auto_min = s.auto_max = true;
  s.range_policy = policy;
  s.log = log;
  return s;
}

TEST(AutoRange, EachPolicyOverFrames) {
  const ValueRange a{1.0, 4.0}, b{2.0, 8.0}, c{-1.0, 3.0};
  AutoRangeState frame, grow, first;
  const SceneConfig f = automatic(RangePolicy::frame), g = automatic(RangePolicy::grow),
                    once = automatic(RangePolicy::first);
  EXPECT_EQ(resolve_range(f, a, frame), a);
  EXPECT_EQ(resolve_range(f, b, frame), b);
  EXPECT_EQ(resolve_range(f, c, frame), c);
  EXPECT_EQ(resolve_range(g, a, grow), a);
  EXPECT_EQ(resolve_range(g, b, grow), (ValueRange{1.0, 8.0}));
  EXPECT_EQ(resolve_range(g, c, grow), (ValueRange{-1.0, 8.0}));
  EXPECT_EQ(resolve_range(once, a, first), a);
  EXPECT_EQ(resolve_range(once, b, first), a);
  EXPECT_EQ(resolve_range(once, c, first), a);
  // "first" asks for no data once it holds a range; the others every frame.
  EXPECT_EQ(range_need(once, first), RangeNeed::none);
  EXPECT_EQ(range_need(g, grow), RangeNeed::extremes);
  SceneConfig clipped = f;
  clipped.range_percentiles = std::array<double, 2>{0.5, 99.5};
  EXPECT_EQ(range_need(clipped, frame), RangeNeed::percentiles);
  clipped.range_percentiles = std::array<double, 2>{0.0, 100.0};
  EXPECT_EQ(range_need(clipped, frame), RangeNeed::extremes);
}

TEST(AutoRange, FixedEndsStayAsGiven) {
  SceneConfig s;
  s.min = -2.0;
  s.max = 5.0;
  AutoRangeState st;
  EXPECT_EQ(range_need(s, st), RangeNeed::none);
  EXPECT_EQ(resolve_range(s, ValueRange{0.0, 100.0}, st), (ValueRange{-2.0, 5.0}));
  s.auto_max = true;
  s.range_policy = RangePolicy::frame;
  EXPECT_EQ(resolve_range(s, ValueRange{0.0, 100.0}, st), (ValueRange{-2.0, 100.0}));
  // The data all below the fixed min: the automatic end steps a unit of |min| past it.
  EXPECT_EQ(resolve_range(s, ValueRange{-9.0, -3.0}, st), (ValueRange{-2.0, 0.0}));
  s.log = true;
  s.min = 0.5;
  EXPECT_EQ(resolve_range(s, ValueRange{0.01, 0.2}, st), (ValueRange{0.5, 5.0}));  // a decade
}

TEST(AutoRange, FramesWithoutUsableValuesKeepTheLastRange) {
  const SceneConfig f = automatic(RangePolicy::frame);
  AutoRangeState st;
  // Before any value: the old defaults, a decade from 1 for log.
  EXPECT_EQ(resolve_range(f, std::nullopt, st), (ValueRange{0.0, 1.0}));
  AutoRangeState log_st;
  EXPECT_EQ(resolve_range(automatic(RangePolicy::frame, true), std::nullopt, log_st), (ValueRange{1.0, 10.0}));
  EXPECT_EQ(resolve_range(f, ValueRange{3.0, 7.0}, st), (ValueRange{3.0, 7.0}));
  EXPECT_EQ(resolve_range(f, std::nullopt, st), (ValueRange{3.0, 7.0}));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(resolve_range(f, ValueRange{-inf, 1.0}, st), (ValueRange{3.0, 7.0}));  // not finite: unusable
  // A log scene never takes a range reaching zero.
  AutoRangeState l;
  EXPECT_EQ(resolve_range(automatic(RangePolicy::frame, true), ValueRange{0.0, 5.0}, l), (ValueRange{1.0, 10.0}));
}

TEST(AutoRange, FirstWaitsForAFrameWithSomeSpread) {
  const SceneConfig once = automatic(RangePolicy::first);
  AutoRangeState st;
  EXPECT_EQ(resolve_range(once, ValueRange{0.0, 0.0}, st), (ValueRange{-0.5, 0.5}));  // E = 0 at t = 0
  EXPECT_EQ(range_need(once, st), RangeNeed::extremes) << "a constant first frame fixes nothing";
  EXPECT_EQ(resolve_range(once, ValueRange{-2.0, 3.0}, st), (ValueRange{-2.0, 3.0}));
  EXPECT_EQ(range_need(once, st), RangeNeed::none);
  EXPECT_EQ(resolve_range(once, std::nullopt, st), (ValueRange{-2.0, 3.0}));
}

TEST(AutoRange, AConstantFieldGetsARangeAroundItsValue) {
  AutoRangeState a, b, c;
  EXPECT_EQ(resolve_range(automatic(RangePolicy::frame), ValueRange{4.0, 4.0}, a), (ValueRange{2.0, 6.0}));
  EXPECT_EQ(resolve_range(automatic(RangePolicy::frame), ValueRange{0.0, 0.0}, b), (ValueRange{-0.5, 0.5}));
  const ValueRange l = resolve_range(automatic(RangePolicy::frame, true), ValueRange{100.0, 100.0}, c);
  EXPECT_NEAR(std::log10(l.lo), 1.5, 1e-12);
  EXPECT_NEAR(std::log10(l.hi), 2.5, 1e-12);
}

}  // namespace
}  // namespace helio
