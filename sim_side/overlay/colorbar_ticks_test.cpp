#include "sim_side/overlay/colorbar_ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace helio {
namespace {

std::vector<double> values(const std::vector<ColorbarTick>& t) {
  std::vector<double> v;
  for (const auto& x : t) v.push_back(x.value);
  return v;
}
std::vector<std::string> labels(const std::vector<ColorbarTick>& t) {
  std::vector<std::string> v;
  for (const auto& x : t) v.push_back(x.label);
  return v;
}

TEST(ColorbarTicks, LinearDefaultIsFiveEvenlySpaced) {
  const auto t = colorbar_ticks(-2, 6, false);
  ASSERT_EQ(t.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(t[i].value, -2 + 2 * i);
    EXPECT_DOUBLE_EQ(t[i].position, i / 4.0);
  }
  EXPECT_EQ(labels(t), (std::vector<std::string>{"-2", "0", "2", "4", "6"}));
}

TEST(ColorbarTicks, LogUsesDecadesInside) {
  const auto t = colorbar_ticks(0.1, 1000, true);
  ASSERT_EQ(values(t).size(), 5u);
  const double expect[] = {0.1, 1, 10, 100, 1000};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(t[i].value, expect[i], 1e-12 * expect[i]);
    EXPECT_NEAR(t[i].position, i / 4.0, 1e-12);
  }
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0.1", "1", "10", "100", "1000"}));
  // Decades strictly inside a wider range, at their logarithmic positions.
  const auto u = colorbar_ticks(0.5, 2000, true);
  ASSERT_EQ(u.size(), 4u);
  EXPECT_NEAR(u[0].value, 1, 1e-12);
  EXPECT_NEAR(u[0].position, std::log10(1 / 0.5) / std::log10(2000 / 0.5), 1e-12);
}

TEST(ColorbarTicks, ManyDecadesAreThinned) {
  const auto t = colorbar_ticks(1, 1e12, true);
  ASSERT_LE(t.size(), 6u);
  ASSERT_GE(t.size(), 4u);
  EXPECT_NEAR(t.front().value, 1, 1e-12);
  for (const auto& x : t) EXPECT_NEAR(std::log10(x.value), std::round(std::log10(x.value)), 1e-9);
}

TEST(ColorbarTicks, LogFallsBackToOneTwoFive) {
  // Only the decade 10 lies in [3, 40]: 1-2-5 gives 5, 10, 20.
  auto t = colorbar_ticks(3, 40, true);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[0].value, 5, 1e-12);
  EXPECT_NEAR(t[1].value, 10, 1e-12);
  EXPECT_NEAR(t[2].value, 20, 1e-12);
  EXPECT_NEAR(t[1].position, std::log10(10 / 3.0) / std::log10(40 / 3.0), 1e-12);
  // Under a decade, with fewer than three 1-2-5 values: round linear steps, placed on the log
  // bar, so an automatic range's bar is labelled along its length and not at one or two points.
  t = colorbar_ticks(0.42, 1.9, true);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0.5", "1", "1.5"}));
  EXPECT_NEAR(t[1].position, std::log10(1 / 0.42) / std::log10(1.9 / 0.42), 1e-12);
  t = colorbar_ticks(2.1, 2.9, true);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"2.2", "2.4", "2.6", "2.8"}));
  // Two decades alone are too few: 1-2-5 steps.
  t = colorbar_ticks(0.5, 15, true);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0.5", "1", "2", "5", "10"}));
}

TEST(ColorbarTicks, ExplicitTicksOutsideTheRangeAreDropped) {
  auto t = colorbar_ticks(0.05, 50, true, {0.1, 1.0, 10.0, 100.0, -1.0});
  EXPECT_EQ(values(t), (std::vector<double>{0.1, 1.0, 10.0}));
  t = colorbar_ticks(0, 1, false, {0.2, 0.2, 1.0, 1.5});
  EXPECT_EQ(values(t), (std::vector<double>{0.2, 1.0}));
  EXPECT_DOUBLE_EQ(t[0].position, 0.2);
}

TEST(ColorbarTicks, UnusableRangesGiveNoTicks) {
  EXPECT_TRUE(colorbar_ticks(1, 1, false).empty());
  EXPECT_TRUE(colorbar_ticks(2, 1, false).empty());
  EXPECT_TRUE(colorbar_ticks(0, 10, true).empty());
  EXPECT_TRUE(colorbar_ticks(std::numeric_limits<double>::quiet_NaN(), 1, false).empty());
  EXPECT_TRUE(colorbar_ticks(0, std::numeric_limits<double>::infinity(), false).empty());
}

TEST(ColorbarTicks, EvenTicksAreLabelledExactly) {
  const auto t = colorbar_ticks(0, 1.5, false);
  ASSERT_EQ(t.size(), 5u);
  const std::vector<std::string> want{"0", "0.375", "0.75", "1.125", "1.5"};
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i].label, want[i]);
}

TEST(ColorbarTicks, NiceTicksAreRoundValuesInsideTheRange) {
  const auto t = colorbar_ticks(0.11, 1.59, false, {}, true);
  std::vector<std::string> labels;
  for (const ColorbarTick& k : t) labels.push_back(k.label);
  // The tube range: 0.11 / 0.85 / 1.59 evenly; round values at most 5 intervals apart.
  EXPECT_EQ(labels, (std::vector<std::string>{"0.5", "1", "1.5"}));
  EXPECT_NEAR(t.front().position, (0.5 - 0.11) / 1.48, 1e-12);
  // Explicit ticks still win, and a log bar keeps its decades.
  EXPECT_EQ(colorbar_ticks(0, 1, false, {0.5}, true).size(), 1u);
  EXPECT_EQ(colorbar_ticks(0.1, 1000, true, {}, true).size(), 5u);
  EXPECT_EQ(colorbar_ticks(1.01, 1.02, false, {}, true).front().label, "1.01");
}

}  // namespace
}  // namespace helio
