// The histogram behind percentile ranges: its ordinal axis is monotone with an exact inverse
// (subnormals and negative values included), a quantile of one histogram lands within a bin
// of the exact one, and global_ranges' two passes place percentile ends within a few hundred
// float ulps even with a huge outlier, where even bins over [min, max] would put the whole
// field in one.
#include "sim_side/field/value_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "sim_side/field/global_range.hpp"

namespace helio {
namespace {

TEST(ValueHistogram, OrdinalsAreMonotoneAndInvertible) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> e(-44.0f, 38.0f);
  std::vector<float> v;
  for (int i = 0; i < 4000; ++i) v.push_back((i % 2 ? -1.0f : 1.0f) * std::pow(10.0f, e(rng)));
  v.push_back(0.0f);
  v.push_back(std::numeric_limits<float>::denorm_min());
  v.push_back(-std::numeric_limits<float>::denorm_min());
  v.push_back(std::numeric_limits<float>::max());
  std::sort(v.begin(), v.end());
  for (std::size_t i = 1; i < v.size(); ++i) {
    EXPECT_LE(histogram_x(v[i - 1]), histogram_x(v[i]));
    EXPECT_EQ(histogram_value(histogram_x(v[i])), v[i]);
  }
  EXPECT_EQ(histogram_x(-0.0f), histogram_x(0.0f));
}

// This rank's blocks, no other ranks: global_ranges is the whole computation then.
std::optional<ValueRange> percentiles_of(const ScalarBlock& b, bool log, double lo, double hi) {
  HaloExchange halo({b.box}, b.box, 3, MPI_COMM_NULL);
  std::vector<ScalarBlock> blocks{b};
  const RangeRequest r{&blocks, log, std::array<double, 2>{lo, hi}};
  return global_ranges(std::span<const RangeRequest>(&r, 1), halo)[0];
}

// The exact q-quantile in the histogram's sense: the value below which a fraction q lie.
bool is_quantile(const std::vector<double>& sorted, double r, double q, double slack) {
  const auto below = std::lower_bound(sorted.begin(), sorted.end(), r - slack) - sorted.begin();
  const auto upto = std::upper_bound(sorted.begin(), sorted.end(), r + slack) - sorted.begin();
  const double want = q * static_cast<double>(sorted.size());
  return static_cast<double>(below) <= want && want <= static_cast<double>(upto);
}

TEST(ValueHistogram, PercentilesToFloatPrecisionDespiteAnOutlier) {
  for (bool log : {false, true}) {
    ScalarBlock b(CellBox{{0, 0, 0}, {50, 40, 30}}, 3);
    std::mt19937 rng(11);
    std::lognormal_distribution<float> d(0.0f, 2.0f);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<double> all;
    for (std::int64_t k = 0; k < 30; ++k)
      for (std::int64_t j = 0; j < 40; ++j)
        for (std::int64_t i = 0; i < 50; ++i) {
          const float x = log ? d(rng) : u(rng);
          b.at({i, j, k}) = x;
        }
    b.at({1, 2, 3}) = 1e30f;  // one hot cell
    b.at({-1, 0, 0}) = -1e30f;  // a ghost: not counted
    b.at({3, 3, 3}) = std::nanf("");  // not counted
    for (std::int64_t k = 0; k < 30; ++k)
      for (std::int64_t j = 0; j < 40; ++j)
        for (std::int64_t i = 0; i < 50; ++i)
          if (const float x = b.at({i, j, k}); std::isfinite(x) && (!log || x > 0)) all.push_back(x);
    std::sort(all.begin(), all.end());
    const std::optional<ValueRange> r = percentiles_of(b, log, 0.5, 99.5);
    ASSERT_TRUE(r.has_value());
    // Within a fine bin (4096 x 4096 over the range's ordinals: a few hundred float ulps here)
    // of an exact quantile, not within a bin of [min, 1e30].
    const auto ulps = [](double v) { return 512.0 * std::abs(v) * std::numeric_limits<float>::epsilon(); };
    EXPECT_TRUE(is_quantile(all, r->lo, 0.005, ulps(r->lo))) << "log " << log << ": " << r->lo;
    EXPECT_TRUE(is_quantile(all, r->hi, 0.995, ulps(r->hi))) << "log " << log << ": " << r->hi;
    EXPECT_LT(r->hi, 1e3) << "the hot cell set the top end";
    // 0 and 100 are the extremes themselves.
    const std::optional<ValueRange> ends = percentiles_of(b, log, 0.0, 100.0);
    EXPECT_EQ(ends->lo, all.front());
    EXPECT_EQ(ends->hi, all.back());
  }
}

TEST(ValueHistogram, ACoarseQuantileLiesInItsBin) {
  ScalarBlock b(CellBox{{0, 0, 0}, {64, 64, 1}}, 2);
  std::vector<double> all;
  for (std::int64_t j = 0; j < 64; ++j)
    for (std::int64_t i = 0; i < 64; ++i) {
      const float x = static_cast<float>(std::sin(0.1 * i) * std::cos(0.07 * j));
      b.at({i, j, 0}) = x;
      all.push_back(x);
    }
  std::sort(all.begin(), all.end());
  const HistogramAxis axis = histogram_axis(static_cast<float>(all.front()), static_cast<float>(all.back()), false, 64);
  std::vector<std::uint64_t> counts(64, 0);
  add_to_histogram(b, axis, counts);
  for (double q : {0.1, 0.5, 0.9}) {
    const QuantileBin at = locate_quantile(axis, counts, q, all.size());
    const double lo = histogram_value(at.lo), hi = histogram_value(at.hi);
    EXPECT_TRUE(is_quantile(all, 0.5 * (lo + hi), q, 0.5 * (hi - lo))) << q;
  }
}

}  // namespace
}  // namespace helio
