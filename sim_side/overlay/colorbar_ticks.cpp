#include "sim_side/overlay/colorbar_ticks.hpp"

#include <algorithm>
#include <cmath>

#include "sim_side/overlay/nice_ticks.hpp"
#include "sim_side/overlay/tick_format.hpp"

namespace helio {
namespace {

constexpr int kMaxTicks = 6;

// Values of the form m * 10^k within [lo, hi] (with a relative slack for rounding).
std::vector<double> mantissa_ticks(double lo, double hi, const std::vector<int>& mantissas) {
  std::vector<double> out;
  const double slack = 1e-9;
  const int k0 = static_cast<int>(std::floor(std::log10(lo))) - 1;
  const int k1 = static_cast<int>(std::ceil(std::log10(hi))) + 1;
  for (int k = k0; k <= k1; ++k)
    for (int m : mantissas) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - slack) && v <= hi * (1 + slack)) out.push_back(v);
    }
  return out;
}

// Keeps every n-th value so at most kMaxTicks remain, always including the first.
std::vector<double> thin(const std::vector<double>& v) {
  if (static_cast<int>(v.size()) <= kMaxTicks) return v;
  const std::size_t stride = (v.size() + kMaxTicks - 1) / kMaxTicks;
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
  return out;
}

// Decades when the range holds three, else 1-2-5 steps; a range under a decade or so (an
// automatic range often is) gets round linear steps, which a log bar still places truly,
// rather than two ticks that leave most of it unlabelled.
std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> t = mantissa_ticks(lo, hi, {1});
  if (t.size() >= 3) return thin(t);
  const std::vector<double> steps = mantissa_ticks(lo, hi, {1, 2, 5});
  if (steps.size() >= 3) return thin(steps);
  std::vector<double> linear;
  for (double v : nice_ticks(lo, hi, 5).values)
    if (v > 0) linear.push_back(v);
  if (linear.size() >= 3) return thin(linear);
  if (t.size() >= 2) return t;
  if (steps.size() >= 2) return steps;
  t = mantissa_ticks(lo, hi, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  if (t.size() >= 2) return thin(t);
  return {lo, hi};
}

}  // namespace

std::vector<ColorbarTick> colorbar_ticks(double min, double max, bool log,
                                         const std::vector<double>& explicit_ticks, bool nice) {
  std::vector<ColorbarTick> out;
  if (!std::isfinite(min) || !std::isfinite(max) || !(min < max) || (log && !(min > 0))) return out;
  auto position = [&](double v) {
    return log ? (std::log10(v) - std::log10(min)) / (std::log10(max) - std::log10(min))
               : (v - min) / (max - min);
  };
  std::vector<double> values;
  if (!explicit_ticks.empty()) {
    for (double v : explicit_ticks) {
      if (!std::isfinite(v) || (log && !(v > 0))) continue;
      const double p = position(v);
      if (p < -1e-9 || p > 1 + 1e-9) continue;
      if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
    }
  } else if (log) {
    values = log_ticks(min, max);
  } else {
    if (nice) values = nice_ticks(min, max, 5).values;
    if (values.size() < 2) {
      values.clear();
      for (int i = 0; i <= 4; ++i) values.push_back(i == 4 ? max : min + i * (max - min) / 4);
    }
  }
  const std::vector<std::string> labels = format_ticks(values);
  for (std::size_t i = 0; i < values.size(); ++i) {
    out.push_back({values[i], std::clamp(position(values[i]), 0.0, 1.0), labels[i]});
  }
  return out;
}

}  // namespace helio
