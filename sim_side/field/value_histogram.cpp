#include "sim_side/field/value_histogram.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace helio {

double histogram_x(float v) {
  const auto bits = std::bit_cast<std::uint32_t>(v);
  const double magnitude = static_cast<double>(bits & 0x7fffffffu);
  return (bits >> 31) ? -magnitude : magnitude;
}

float histogram_value(double x) {
  const double k = std::round(std::clamp(x, -2139095039.0, 2139095039.0));  // the largest finite float's bits
  const float m = std::bit_cast<float>(static_cast<std::uint32_t>(std::abs(k)));
  return k < 0 ? -m : m;
}

HistogramAxis histogram_axis(float lo, float hi, bool positive_only, int bins) {
  return {histogram_x(lo), histogram_x(hi), positive_only, bins};
}

namespace {

// The bin of ordinal x on the axis, or -1 outside it. One value everywhere (hi == lo): bin 0.
struct Binner {
  double lo, hi, per;
  std::int64_t last;
  explicit Binner(const HistogramAxis& a)
      : lo(a.lo), hi(a.hi), per(a.hi > a.lo ? a.bins / (a.hi - a.lo) : 0.0), last(a.bins - 1) {}
  std::int64_t operator()(double x) const {
    if (x < lo || x > hi) return -1;
    return std::clamp<std::int64_t>(static_cast<std::int64_t>((x - lo) * per), 0, last);
  }
};

}  // namespace

void add_to_histogram(const ScalarBlock& b, const HistogramAxis& axis, std::span<std::uint64_t> counts,
                      const HistogramAxis* within, int within_bin) {
  if (counts.size() != static_cast<std::size_t>(axis.bins))
    throw std::invalid_argument("add_to_histogram: counts do not match the axis' bins");
  const Binner bin_of(axis);
  // A plain Binner and a flag rather than std::optional: GCC 12 warned (falsely) that the
  // optional's members may be read uninitialized.
  const bool narrowed = within != nullptr;
  const Binner coarse(narrowed ? *within : axis);
  for_each_active_row(b, [&](const float* row, std::int64_t n) {
    for (std::int64_t i = 0; i < n; ++i) {
      const float v = row[i];
      if (!std::isfinite(v) || (axis.positive_only && !(v > 0.0f))) continue;
      const double x = histogram_x(v);
      if (narrowed && coarse(x) != within_bin) continue;
      const std::int64_t bin = bin_of(x);
      if (bin >= 0) ++counts[static_cast<std::size_t>(bin)];
    }
  });
}

QuantileBin locate_quantile(const HistogramAxis& axis, std::span<const std::uint64_t> counts, double q,
                            std::uint64_t total, std::uint64_t below_axis) {
  const double width = (axis.hi - axis.lo) / static_cast<double>(counts.size());
  const double target = std::clamp(q, 0.0, 1.0) * static_cast<double>(total);
  std::uint64_t below = below_axis;
  for (std::size_t b = 0; b < counts.size(); ++b) {
    if (counts[b] > 0 && static_cast<double>(below + counts[b]) >= target)
      return {b, axis.lo + static_cast<double>(b) * width, axis.lo + static_cast<double>(b + 1) * width, below};
    below += counts[b];
  }
  return {counts.size(), axis.hi, axis.hi, below};
}

float histogram_quantile(const HistogramAxis& axis, std::span<const std::uint64_t> counts, double q,
                         std::uint64_t total, std::uint64_t below_axis) {
  if (total == 0 || q <= 0.0) return histogram_value(axis.lo);
  if (q >= 1.0) return histogram_value(axis.hi);
  const QuantileBin at = locate_quantile(axis, counts, q, total, below_axis);
  const std::size_t b = at.bin;
  if (b >= counts.size() || counts[b] == 0) return histogram_value(at.lo);
  const double target = q * static_cast<double>(total);
  const double f = std::clamp((target - static_cast<double>(at.below)) / static_cast<double>(counts[b]), 0.0, 1.0);
  return histogram_value(at.lo + f * (at.hi - at.lo));
}

}  // namespace helio
