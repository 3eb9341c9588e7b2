#pragma once
// A histogram of a scalar's values, for percentile ends of an automatic colour range: each
// rank counts its active cells into the same bins, the counts are summed over the ranks, and a
// quantile is read from the sum.
//
// The bins are even in the float's own order: its bits read as a signed ordinal (the
// magnitude's bits, negated for negative values), which is monotone in the value and spaces
// the bins about logarithmically in |v|. So a few huge values do not squeeze the rest into one
// bin, as even bins over [min, max] would, and the one axis serves linear and log scenes.
#include <cstdint>
#include <span>
#include <vector>

#include "sim_side/field/block.hpp"

namespace helio {

struct HistogramAxis {
  double lo = 0.0, hi = 1.0;  // the counted range, as ordinals (histogram_x)
  bool positive_only = false; // a log scene's: only values > 0 count
  int bins = 4096;
};

// The ordinal of v and back: exact for every float, subnormals included (value rounds an
// ordinal between two floats to the nearer).
double histogram_x(float v);
float histogram_value(double x);
HistogramAxis histogram_axis(float lo, float hi, bool positive_only, int bins = 4096);

// Adds the finite active values of `block` within the axis to `counts` (size axis.bins).
// `within` (optional): only the values that fall in bin `within_bin` of that coarser axis, so a
// finer histogram of one bin counts exactly what the coarse one counted there.
void add_to_histogram(const ScalarBlock& block, const HistogramAxis& axis, std::span<std::uint64_t> counts,
                      const HistogramAxis* within = nullptr, int within_bin = 0);

// Where the value below which a fraction q of `total` values lie falls: its bin (counts.size()
// when past the last) and that bin's ordinals, and the values counted below it (`total`: the
// whole count, of which these bins may hold a part).
struct QuantileBin {
  std::size_t bin = 0;
  double lo = 0.0, hi = 0.0;
  std::uint64_t below = 0;
};
QuantileBin locate_quantile(const HistogramAxis& axis, std::span<const std::uint64_t> counts, double q,
                            std::uint64_t total, std::uint64_t below_axis = 0);

// The quantile itself, linear in ordinals within its bin; the axis' ends for q = 0 and 1 and
// for an empty histogram.
float histogram_quantile(const HistogramAxis& axis, std::span<const std::uint64_t> counts, double q,
                         std::uint64_t total, std::uint64_t below_axis = 0);

}  // namespace helio
