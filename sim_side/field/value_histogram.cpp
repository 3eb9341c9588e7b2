#include "sim_side/field/value_histogram.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace helio {

double histogram_x(float v, bool log) {
  if (!log) return v;
  const auto bits = std::bit_cast<std::uint32_t>(v);
  const int exponent = static_cast<int>(bits >> 23) - 127;
  const float mantissa = std::bit_cast<float>((bits & 0x7fffffu) | 0x3f800000u);  // in [1, 2)
  return exponent + (static_cast<double>(mantissa) - 1.0);
}

double histogram_value(double x, bool log) {
  if (!log) return x;
  const double octave = std::floor(x);
  return std::ldexp(1.0 + (x - octave), static_cast<int>(octave));
}

HistogramAxis histogram_axis(double lo, double hi, bool log, int bins) {
  return {histogram_x(static_cast<float>(lo), log), histogram_x(static_cast<float>(hi), log), log, bins};
}

void add_to_histogram(const ScalarBlock& b, const HistogramAxis& axis, std::span<std::uint64_t> counts) {
  if (counts.size() != static_cast<std::size_t>(axis.bins))
    throw std::invalid_argument("add_to_histogram: counts do not match the axis' bins");
  // One value everywhere (hi == lo): all of it in bin 0, which a quantile reads back as lo.
  const double width = axis.hi - axis.lo;
  const double per = width > 0.0 ? axis.bins / width : 0.0;
  const auto e = b.extent();
  const std::int64_t g[3] = {b.ghost(0), b.ghost(1), b.ghost(2)};
  const std::int64_t last = axis.bins - 1;
  for (std::int64_t k = g[2]; k < e[2] - g[2]; ++k)
    for (std::int64_t j = g[1]; j < e[1] - g[1]; ++j) {
      const float* row = b.data.data() + static_cast<std::size_t>(e[0] * (j + e[1] * k) + g[0]);
      for (std::int64_t i = 0; i < b.box.n[0]; ++i) {
        const float v = row[i];
        if (!std::isfinite(v) || (axis.log && !(v > 0.0f))) continue;
        const double x = histogram_x(v, axis.log);
        if (x < axis.lo || x > axis.hi) continue;
        const auto bin = static_cast<std::int64_t>((x - axis.lo) * per);
        ++counts[static_cast<std::size_t>(std::clamp<std::int64_t>(bin, 0, last))];
      }
    }
}

double histogram_quantile(const HistogramAxis& axis, std::span<const std::uint64_t> counts, double q) {
  const auto value = [&](double x) { return histogram_value(x, axis.log); };
  std::uint64_t total = 0;
  for (std::uint64_t c : counts) total += c;
  if (total == 0 || q <= 0.0) return value(axis.lo);
  if (q >= 1.0) return value(axis.hi);
  const double target = q * static_cast<double>(total);
  const double width = (axis.hi - axis.lo) / static_cast<double>(counts.size());
  double below = 0.0;
  for (std::size_t b = 0; b < counts.size(); ++b) {
    const double c = static_cast<double>(counts[b]);
    if (c > 0.0 && below + c >= target)
      return value(axis.lo + (static_cast<double>(b) + (target - below) / c) * width);
    below += c;
  }
  return value(axis.hi);
}

}  // namespace helio
