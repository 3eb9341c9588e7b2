// The histogram behind percentile ranges: its log axis is monotone with an exact inverse, a
// quantile lands within one bin of the exact one, and only finite active values (positive
// ones for log) are counted.
#include "sim_side/field/value_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace helio {
namespace {

TEST(ValueHistogram, LogAxisIsMonotoneAndInvertible) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> e(-30.0f, 30.0f);
  std::vector<float> v(2000);
  for (float& x : v) x = std::pow(10.0f, e(rng));
  std::sort(v.begin(), v.end());
  for (std::size_t i = 1; i < v.size(); ++i) {
    EXPECT_LE(histogram_x(v[i - 1], true), histogram_x(v[i], true));
    EXPECT_EQ(static_cast<float>(histogram_value(histogram_x(v[i], true), true)), v[i]);
  }
  EXPECT_EQ(histogram_x(8.0f, true), 3.0);  // an octave boundary is exact
  EXPECT_EQ(histogram_x(12.0f, true), 3.5);
}

TEST(ValueHistogram, QuantilesWithinOneBinOfTheExactOnes) {
  for (bool log : {false, true}) {
    ScalarBlock b(CellBox{{0, 0, 0}, {40, 30, 20}}, 3);
    std::mt19937 rng(11);
    std::lognormal_distribution<float> d(0.0f, 2.0f);
    std::vector<double> all;
    for (std::int64_t k = 0; k < 20; ++k)
      for (std::int64_t j = 0; j < 30; ++j)
        for (std::int64_t i = 0; i < 40; ++i) {
          const float x = d(rng);
          b.at({i, j, k}) = x;
          all.push_back(x);
        }
    b.at({-1, 0, 0}) = 1e30f;  // a ghost: not counted
    b.at({3, 3, 3}) = std::nanf("");  // not counted
    all.erase(std::find(all.begin(), all.end(), all[3 + 40 * (3 + 30 * 3)]));
    std::sort(all.begin(), all.end());
    const HistogramAxis axis = histogram_axis(all.front(), all.back(), log, 4096);
    std::vector<std::uint64_t> counts(4096, 0);
    add_to_histogram(b, axis, counts);
    std::uint64_t total = 0;
    for (std::uint64_t c : counts) total += c;
    EXPECT_EQ(total, all.size());
    for (double q : {0.005, 0.1, 0.5, 0.9, 0.995}) {
      const double r = histogram_quantile(axis, counts, q);
      // One bin's width at r, in values.
      const double x = histogram_x(static_cast<float>(r), log), w = (axis.hi - axis.lo) / 4096.0;
      const double lo = histogram_value(x - w, log), hi = histogram_value(x + w, log);
      const auto below = std::lower_bound(all.begin(), all.end(), lo) - all.begin();
      const auto upto = std::upper_bound(all.begin(), all.end(), hi) - all.begin();
      const double want = q * static_cast<double>(all.size());
      EXPECT_LE(static_cast<double>(below), want) << "log " << log << " q " << q;
      EXPECT_GE(static_cast<double>(upto), want) << "log " << log << " q " << q;
    }
    EXPECT_EQ(histogram_quantile(axis, counts, 0.0), histogram_value(axis.lo, log));
  }
}

}  // namespace
}  // namespace helio
