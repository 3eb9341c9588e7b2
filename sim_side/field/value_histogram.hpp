#pragma once
// A histogram of a scalar's values over a known range, for percentile ends of an automatic
// colour range: each rank counts its active cells into the same bins, the counts are summed
// over the ranks, and a quantile is read from the sum. Its error is at most one bin's width.
#include <cstdint>
#include <span>
#include <vector>

#include "sim_side/field/block.hpp"

namespace helio {

struct HistogramAxis {
  double lo = 0.0, hi = 1.0;  // the counted range, in bin space (histogram_x of its values)
  bool log = false;           // bins spaced logarithmically; only values > 0 count
  int bins = 4096;
};

// Where a value falls on a log axis: log2 v to within its octave, exponent plus mantissa - 1,
// read from the float's bits. Monotone and continuous, and cheap enough to bin every cell
// (a log10 per cell costs more than the rest of the frame's step), with an exact inverse for normal floats;
// a bin is 1.44x wider at most at one end of its octave than a true log bin. Linear: v itself.
double histogram_x(float v, bool log);
double histogram_value(double x, bool log);
HistogramAxis histogram_axis(double lo, double hi, bool log, int bins = 4096);  // lo, hi: values

// Adds the finite active values of `block` within the axis to `counts` (size axis.bins).
void add_to_histogram(const ScalarBlock& block, const HistogramAxis& axis, std::span<std::uint64_t> counts);

// The value below which a fraction q (in [0, 1]) of the counted values lie, linear within its
// bin; the axis' ends for q = 0 and 1 and for an empty histogram. In values, not log10 values.
double histogram_quantile(const HistogramAxis& axis, std::span<const std::uint64_t> counts, double q);

}  // namespace helio
