#include "sim_side/render/preintegration.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace helio {
namespace {

struct LutPoint {
  double r, g, b, a;  // straight colour, alpha at ds0 in [0, 1]
};

// The LUT at x (LUT index units), linear between entries as the kernels' lookup.
LutPoint lut_at(std::span<const Rgba> lut, double x) {
  const int n = static_cast<int>(lut.size());
  const int i = std::max(0, std::min(static_cast<int>(std::floor(x)), n - 2));
  const double f = x - i;
  const Rgba& p = lut[static_cast<std::size_t>(i)];
  const Rgba& q = lut[static_cast<std::size_t>(i) + 1];
  auto mix = [f](float u, float v) { return u + (static_cast<double>(v) - u) * f; };
  return {mix(p.r, q.r), mix(p.g, q.g), mix(p.b, q.b), std::clamp(mix(p.a, q.a), 0.0, 1.0)};
}

// A piece's opacity: 1 - exp(r * mean ln(1 - alpha)), alpha linear from a0 to a1.
double piece_alpha(double a0, double a1, double r) {
  const double l = preintegration_mean_log_transmittance(a0, a1);
  return std::isinf(l) ? 1.0 : -std::expm1(l * r);
}

}  // namespace

double preintegration_mean_log_transmittance(double a0, double a1) {
  const double d = a1 - a0;
  if (std::abs(d) < 1e-3) {  // the closed form cancels; its expansion to second order
    const double m = 1.0 - 0.5 * (a0 + a1);
    return m > 0.0 ? std::log(m) - d * d / (24.0 * m * m) : -INFINITY;
  }
  auto g = [](double a) { return a < 1.0 ? (1.0 - a) * std::log1p(-a) : 0.0; };
  return (g(a0) - g(a1)) / d - 1.0;
}

std::vector<Rgba> preintegration_lut(std::span<const Rgba> reference_lut) {
  if (reference_lut.size() <= static_cast<std::size_t>(k_max_preintegrated_entries))
    return {reference_lut.begin(), reference_lut.end()};
  std::vector<Rgba> out(static_cast<std::size_t>(k_max_preintegrated_entries));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = lookup(reference_lut, static_cast<double>(i) / (k_max_preintegrated_entries - 1));
  return out;
}

SegmentRgba integrate_segment(std::span<const Rgba> lut, double x_front, double x_back, double r) {
  SegmentRgba s;
  if (!(r > 0.0) || lut.size() < 2) return s;
  const double span = std::abs(x_back - x_front);
  const double dir = x_back >= x_front ? 1.0 : -1.0;
  double x = x_front, transmit = 1.0;
  LutPoint e0 = lut_at(lut, x);
  for (;;) {
    const double node = dir > 0 ? std::floor(x) + 1.0 : std::ceil(x) - 1.0;
    const bool last = dir > 0 ? node >= x_back : node <= x_back;
    const double xe = last ? x_back : node;
    const LutPoint e1 = lut_at(lut, xe);
    const double a = piece_alpha(e0.a, e1.a, r * (span > 0.0 ? std::abs(xe - x) / span : 1.0));
    const double w = transmit * a;
    s.r += w * 0.5 * (e0.r + e1.r);
    s.g += w * 0.5 * (e0.g + e1.g);
    s.b += w * 0.5 * (e0.b + e1.b);
    transmit *= 1.0 - a;
    if (last) break;
    x = xe;
    e0 = e1;
  }
  s.a = 1.0 - transmit;
  return s;
}

PreintegratedTf build_preintegrated_tf(std::span<const Rgba> reference_lut, double ds_over_ds0) {
  PreintegratedTf tf;
  tf.lut = preintegration_lut(reference_lut);
  tf.ds_over_ds0 = ds_over_ds0;
  const int n = static_cast<int>(tf.lut.size());
  tf.n = n;
  tf.table.assign(4 * static_cast<std::size_t>(n) * n, 0.0f);
  if (n < 2) return tf;
  const int m = n - 1;
  std::vector<double> mean_log(static_cast<std::size_t>(m)), mid(3 * static_cast<std::size_t>(m)),
      alpha(static_cast<std::size_t>(m));
  tf.interval_log.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    const Rgba& p = tf.lut[static_cast<std::size_t>(k)];
    const Rgba& q = tf.lut[static_cast<std::size_t>(k) + 1];
    mean_log[static_cast<std::size_t>(k)] = preintegration_mean_log_transmittance(
        std::clamp<double>(p.a, 0.0, 1.0), std::clamp<double>(q.a, 0.0, 1.0));
    tf.interval_log[static_cast<std::size_t>(k)] = static_cast<float>(mean_log[static_cast<std::size_t>(k)]);
    mid[3 * static_cast<std::size_t>(k)] = 0.5 * (static_cast<double>(p.r) + q.r);
    mid[3 * static_cast<std::size_t>(k) + 1] = 0.5 * (static_cast<double>(p.g) + q.g);
    mid[3 * static_cast<std::size_t>(k) + 2] = 0.5 * (static_cast<double>(p.b) + q.b);
  }
  if (!(ds_over_ds0 > 0.0)) return tf;
  auto put = [&](int front, int back, const SegmentRgba& s) {
    float* t = &tf.table[4 * (static_cast<std::size_t>(front) + static_cast<std::size_t>(n) * back)];
    t[0] = static_cast<float>(s.r);
    t[1] = static_cast<float>(s.g);
    t[2] = static_cast<float>(s.b);
    t[3] = static_cast<float>(s.a);
  };
  for (int i = 0; i < n; ++i) put(i, i, integrate_segment(tf.lut, i, i, ds_over_ds0));
  // Between nodes d apart the pieces are whole LUT intervals, each r / d long: the interval's
  // mean log-transmittance and mid colour once, its opacity once per d (integrate_segment's
  // arithmetic, in another order).
  for (int d = 1; d < n; ++d) {
    const double r_piece = ds_over_ds0 / d;
    for (int k = 0; k < m; ++k) {
      const double l = mean_log[static_cast<std::size_t>(k)];
      alpha[static_cast<std::size_t>(k)] = std::isinf(l) ? 1.0 : -std::expm1(l * r_piece);
    }
    for (int i = 0; i + d < n; ++i)
      for (int dir : {1, -1}) {
        const int front = dir > 0 ? i : i + d;
        SegmentRgba s;
        double transmit = 1.0;
        for (int p = 0; p < d; ++p) {
          const std::size_t k = static_cast<std::size_t>(dir > 0 ? front + p : front - 1 - p);
          const double w = transmit * alpha[k];
          s.r += w * mid[3 * k];
          s.g += w * mid[3 * k + 1];
          s.b += w * mid[3 * k + 2];
          transmit *= 1.0 - alpha[k];
        }
        s.a = 1.0 - transmit;
        put(front, front + dir * d, s);
      }
  }
  return tf;
}

}  // namespace helio
