#include "sim_side/overlay/tick_format.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

using V = std::vector<double>;
using S = std::vector<std::string>;

TEST(TickFormat, SharedPrecisionWithoutTrailingZeros) {
  EXPECT_EQ(format_ticks(V{0, 0.25, 0.5, 0.75, 1}), (S{"0", "0.25", "0.5", "0.75", "1"}));
  EXPECT_EQ(format_ticks(V{0.3, 0.65, 1.0, 1.35, 1.7}), (S{"0.3", "0.65", "1", "1.35", "1.7"}));
  EXPECT_EQ(format_ticks(V{1, 1.5, 2}), (S{"1", "1.5", "2"}));
  EXPECT_EQ(format_ticks(V{-1, -0.5, 0, 0.5, 1}), (S{"-1", "-0.5", "0", "0.5", "1"}));
}

TEST(TickFormat, DecadesPrintPlainInTheMiddleRange) {
  EXPECT_EQ(format_ticks(V{0.1, 1, 10, 100}), (S{"0.1", "1", "10", "100"}));
  EXPECT_EQ(format_ticks(V{0.001, 0.01, 0.1}), (S{"0.001", "0.01", "0.1"}));
  EXPECT_EQ(format_ticks(V{20000, 40000}), (S{"20000", "40000"}));
}

TEST(TickFormat, LargeAndTinyMagnitudesUseExponents) {
  EXPECT_EQ(format_ticks(V{1e4, 1e5, 1e6}), (S{"1e+04", "1e+05", "1e+06"}));
  EXPECT_EQ(format_ticks(V{0, 5e4, 1e5, 1.5e5, 2e5}), (S{"0", "5e+04", "1e+05", "1.5e+05", "2e+05"}));
  EXPECT_EQ(format_ticks(V{1e-5, 1e-4}), (S{"1e-05", "1e-04"}));
  EXPECT_EQ(format_ticks(V{-2e-4, 2e-4}), (S{"-2e-04", "2e-04"}));
}

// The case: five even ticks on 0..1.5 sit at 0.375 and 1.125, and say so.
TEST(TickFormat, ExactWhereAShortLabelIsExact) {
  EXPECT_EQ(format_ticks(V{0, 0.375, 0.75, 1.125, 1.5}), (S{"0", "0.375", "0.75", "1.125", "1.5"}));
  EXPECT_EQ(format_ticks(V{0, 0.00375, 0.0075, 0.01125, 0.015}), (S{"0", "0.00375", "0.0075", "0.01125", "0.015"}));
  EXPECT_EQ(format_ticks(V{0, 0.0625, 0.125}), (S{"0", "0.0625", "0.125"}));
  EXPECT_EQ(format_ticks(V{0, 1.25e5, 2.5e5}), (S{"0", "1.25e+05", "2.5e+05"}));
  // Exact only where it costs at most two digits more than telling neighbours apart: an
  // arbitrary range's quarters keep short labels.
  EXPECT_EQ(format_ticks(V{1e-4, 0.250075, 0.50005, 0.750025, 1}), (S{"0", "0.25", "0.5", "0.75", "1"}));
  EXPECT_EQ(format_ticks(V{0.123, 0.31725, 0.5115, 0.70575, 0.9}), (S{"0.12", "0.32", "0.51", "0.71", "0.9"}));
  // Even quarters of short decimals read exactly.
  for (const double max : {1.5, 0.7, 2.2, 0.03, 12.5, 4.0}) {
    V v;
    for (int i = 0; i <= 4; ++i) v.push_back(i == 4 ? max : i * max / 4);
    const S labels = format_ticks(v);
    for (std::size_t i = 0; i < v.size(); ++i) EXPECT_DOUBLE_EQ(std::stod(labels[i]), v[i]) << labels[i];
  }
}

TEST(TickFormat, EnoughDecimalsToSeparateNeighbours) {
  // Thirds: one decimal would be off by 10% of the spacing, two are within 1%.
  EXPECT_EQ(format_ticks(V{0, 1.0 / 3, 2.0 / 3, 1}), (S{"0", "0.33", "0.67", "1"}));
  EXPECT_EQ(format_ticks(V{10, 10.1, 10.2}), (S{"10", "10.1", "10.2"}));
}

TEST(TickFormat, RoundingNoiseAroundZeroIsZero) {
  EXPECT_EQ(format_ticks(V{-0.3 + 3 * 0.1, 0.1}), (S{"0", "0.1"}));
  EXPECT_EQ(format_ticks(V{-1e-18, 1}), (S{"0", "1"}));
}

TEST(TickFormat, DegenerateInput) {
  EXPECT_TRUE(format_ticks({}).empty());
  EXPECT_EQ(format_ticks(V{0}), (S{"0"}));
  EXPECT_EQ(format_ticks(V{2.5}), (S{"2.5"}));
}

}  // namespace
}  // namespace helio
