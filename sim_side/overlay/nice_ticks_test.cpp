#include "sim_side/overlay/nice_ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helio {
namespace {

void expect_values(const NiceTicks& t, const std::vector<double>& want) {
  ASSERT_EQ(t.values.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(t.values[i], want[i], 1e-12) << i;
}

TEST(NiceTicks, OneTwoFiveSteps) {
  NiceTicks t = nice_ticks(0, 10, 5);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  expect_values(t, {0, 2, 4, 6, 8, 10});
  t = nice_ticks(-1, 1, 5);
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  expect_values(t, {-1, -0.5, 0, 0.5, 1});
  t = nice_ticks(0, 1, 3);  // 1/3 -> 0.5
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  expect_values(t, {0, 0.5, 1});
  t = nice_ticks(0.13, 0.87, 5);  // 0.148 -> 0.2
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  expect_values(t, {0.2, 0.4, 0.6, 0.8});
  t = nice_ticks(-3e5, 7e5, 4);  // 2.5e5 -> 5e5
  EXPECT_DOUBLE_EQ(t.step, 5e5);
  expect_values(t, {0, 5e5});
  t = nice_ticks(0, 100, 10);  // exactly 10 per interval
  EXPECT_DOUBLE_EQ(t.step, 10.0);
  EXPECT_EQ(t.values.size(), 11u);
}

TEST(NiceTicks, EndsThatAreMultiplesUpToRoundingAreKeptAndZeroIsExact) {
  const NiceTicks t = nice_ticks(-0.3, 0.3000000000001, 6);  // step 0.1
  ASSERT_EQ(t.values.size(), 7u);
  EXPECT_EQ(t.values[3], 0.0);
  EXPECT_NEAR(t.values.back(), 0.3, 1e-15);
}

TEST(NiceTicks, EmptyForUnusableInput) {
  EXPECT_TRUE(nice_ticks(1, 1, 5).values.empty());
  EXPECT_TRUE(nice_ticks(2, 1, 5).values.empty());
  EXPECT_TRUE(nice_ticks(0, INFINITY, 5).values.empty());
  EXPECT_TRUE(nice_ticks(0, 1, 0).values.empty());
}

}  // namespace
}  // namespace helio
