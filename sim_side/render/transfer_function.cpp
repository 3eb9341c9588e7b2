#include "sim_side/render/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace helio {
namespace {

// Clamp to [0, 1] written so that NaN lands on 0.
double clamp01(double t) {
  if (!(t > 0.0)) return 0.0;
  if (!(t < 1.0)) return 1.0;
  return t;
}

double mapped(bool log, double v) {
  if (!log) return v;
  // log10 of a non-positive value would be -inf or NaN; both must read as "below min".
  return v > 0.0 ? std::log10(v) : -std::numeric_limits<double>::infinity();
}

}  // namespace

ValueNormalization make_normalization(double min, double max, bool log) {
  ValueNormalization n;
  n.log = log;
  const double lo = mapped(log, min);
  const double hi = mapped(log, max);
  if (std::isfinite(lo) && std::isfinite(hi) && hi > lo) {
    n.offset = lo;
    n.scale = 1.0 / (hi - lo);
  } else {
    n.offset = 0.0;
    n.scale = 0.0;
  }
  return n;
}

double normalize(const ValueNormalization& n, double v) {
  // With scale 0, an infinite v gives inf * 0 = NaN, which clamp01 turns into 0.
  return clamp01((mapped(n.log, v) - n.offset) * n.scale);
}

double normalize_value(double v, double min, double max, bool log) {
  return normalize(make_normalization(min, max, log), v);
}

double ramp_alpha(std::span<const AlphaPoint> ramp, double t) {
  if (ramp.empty()) return 1.0;
  if (std::isnan(t)) t = 0.0;
  // First point strictly right of t. A linear scan keeps the segment well formed (left point
  // <= t < right point) even for an unsorted ramp; ramps are a handful of points.
  std::size_t j = 0;
  while (j < ramp.size() && !(ramp[j].position > t)) ++j;
  double a;
  if (j == 0) {
    a = ramp.front().alpha;
  } else if (j == ramp.size()) {
    a = ramp.back().alpha;
  } else {
    const AlphaPoint& p = ramp[j - 1];
    const AlphaPoint& q = ramp[j];
    const double f = (t - p.position) / (q.position - p.position);
    a = p.alpha + (q.alpha - p.alpha) * f;
  }
  return clamp01(a);
}

double reference_step(double global_box_diagonal) {
  return global_box_diagonal / k_reference_steps_per_diagonal;
}

double corrected_alpha(double alpha, double ds_over_ds0) {
  if (!(ds_over_ds0 > 0.0)) return 0.0;
  const double a = clamp01(alpha);
  if (a == 0.0) return 0.0;
  if (a == 1.0) return 1.0;
  // 1 - (1 - a)^r, written with log1p/expm1 so tiny alphas and tiny steps keep their digits;
  // r = +inf gives exp(-inf) - 1 = -1, i.e. fully opaque.
  return clamp01(-std::expm1(ds_over_ds0 * std::log1p(-a)));
}

std::vector<Rgba> build_lut(const Colormap& map, std::span<const AlphaPoint> ramp, int n_lut) {
  const int n = std::max(n_lut, 2);
  std::vector<Rgba> lut(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n - 1);
    const Rgb c = evaluate(map, t);
    lut[static_cast<std::size_t>(k)] = {c.r, c.g, c.b, static_cast<float>(ramp_alpha(ramp, t))};
  }
  return lut;
}

std::vector<Rgba> correct_opacity(std::vector<Rgba> lut, double ds_over_ds0) {
  for (Rgba& e : lut) e.a = static_cast<float>(corrected_alpha(e.a, ds_over_ds0));
  return lut;
}

std::vector<Rgba> build_volume_lut(const Colormap& map, std::span<const AlphaPoint> ramp,
                                   int n_lut, double ds_over_ds0) {
  return correct_opacity(build_lut(map, ramp, n_lut), ds_over_ds0);
}

std::vector<Rgba> build_slice_lut(const Colormap& map, int n_lut) {
  std::vector<Rgba> lut = build_lut(map, {}, n_lut);
  for (Rgba& e : lut) e.a = 1.0f;
  return lut;
}

Rgba lookup(std::span<const Rgba> lut, double t) {
  if (lut.empty()) return {};
  if (lut.size() == 1) return lut[0];
  const double x = clamp01(t) * static_cast<double>(lut.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), lut.size() - 2);
  const double f = x - static_cast<double>(i);
  const Rgba& a = lut[i];
  const Rgba& b = lut[i + 1];
  auto lerp = [f](float u, float v) { return static_cast<float>(u + (v - u) * f); };
  return {lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b), lerp(a.a, b.a)};
}

Rgba lookup_value(std::span<const Rgba> lut, const ValueNormalization& n, double v) {
  return lookup(lut, normalize(n, v));
}

}  // namespace helio
