#include "sim_side/render/preintegration.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <vector>

namespace helio {
namespace {

const Colormap& viridis() {
  const Colormap* m = find_colormap("viridis");
  EXPECT_NE(m, nullptr);
  return m ? *m : builtin_colormaps().front();
}

// A table entry (premultiplied r, g, b, alpha) as a segment.
SegmentRgba entry(const PreintegratedTf& tf, int front, int back) {
  const float* t = &tf.table[4 * (static_cast<std::size_t>(front) + static_cast<std::size_t>(tf.n) * back)];
  return {t[0], t[1], t[2], t[3]};
}

// A zero-length step is constant: the table's diagonal is the point-sampled LUT entry, its
// opacity corrected for the step, premultiplied.
TEST(Preintegration, TheDiagonalIsThePointSampledLut) {
  const std::vector<AlphaPoint> ramp{{0.0, 0.0}, {0.3, 0.0}, {0.5, 0.8}, {0.6, 1.0}, {1.0, 0.05}};
  const std::vector<Rgba> lut = build_lut(viridis(), ramp, 64);
  const PreintegratedTf tf = build_preintegrated_tf(lut, 1.7);
  ASSERT_EQ(tf.n, 64);
  for (int i = 0; i < tf.n; ++i) {
    const Rgba& c = lut[static_cast<std::size_t>(i)];
    const double a = corrected_alpha(c.a, 1.7);
    const SegmentRgba s = entry(tf, i, i);
    EXPECT_NEAR(s.a, a, 1e-6) << i;
    EXPECT_NEAR(s.r, c.r * a, 1e-6) << i;
    EXPECT_NEAR(s.g, c.g * a, 1e-6) << i;
    EXPECT_NEAR(s.b, c.b * a, 1e-6) << i;
  }
}

// The table is built by a faster route than integrate_segment (every LUT interval's
// transmittance once per distance); both are the one rule.
TEST(Preintegration, TableEntriesAreTheSegmentRule) {
  const std::vector<AlphaPoint> ramp{{0.0, 0.02}, {0.4, 0.0}, {0.45, 0.9}, {0.5, 0.0}, {1.0, 0.3}};
  const PreintegratedTf tf = build_preintegrated_tf(build_lut(viridis(), ramp, 48), 0.6);
  for (int i = 0; i < tf.n; i += 5)
    for (int j = 0; j < tf.n; j += 3) {
      const SegmentRgba want = integrate_segment(tf.lut, i, j, 0.6);
      const SegmentRgba got = entry(tf, i, j);
      EXPECT_NEAR(got.a, want.a, 1e-6) << i << " -> " << j;
      EXPECT_NEAR(got.r, want.r, 1e-6) << i << " -> " << j;
      EXPECT_NEAR(got.b, want.b, 1e-6) << i << " -> " << j;
    }
}

// Closed forms. With one colour and one opacity, a segment is 1 - (1 - alpha)^r, the
// point-sampled step; with one opacity and a colour that runs linearly from c0 to c1, mu =
// -r ln(1 - alpha), C = int_0^1 (c0 + (c1 - c0) u) mu exp(-mu u) du; with alpha linear in
// the value, the mean of ln(1 - alpha) is exact.
TEST(Preintegration, SegmentsMatchClosedForms) {
  const int n = 32;
  std::vector<Rgba> lut(n);
  for (int i = 0; i < n; ++i) lut[static_cast<std::size_t>(i)] = {0.25f, static_cast<float>(i) / (n - 1), 0.5f, 0.4f};
  const double r = 1.3, mu = -r * std::log1p(-0.4f), e1 = std::exp(-mu);
  for (const auto& [xf, xb] : {std::pair{0.0, 31.0}, std::pair{20.5, 3.25}, std::pair{7.0, 7.0}}) {
    const SegmentRgba s = integrate_segment(lut, xf, xb, r);
    EXPECT_NEAR(s.a, 1.0 - e1, 1e-6);
    EXPECT_NEAR(s.r, 0.25 * (1.0 - e1), 1e-6);
    const double c0 = xf / (n - 1), c1 = xb / (n - 1);
    const double want = c0 * (1.0 - e1) + (c1 - c0) * ((1.0 - e1) / mu - e1);
    EXPECT_NEAR(s.g, want, 2e-4) << xf << " -> " << xb;
  }
  // ln(1 - a) integrated over a in [0.2, 0.9] by a fine midpoint rule.
  double sum = 0;
  for (int m = 0; m < 100000; ++m) sum += std::log1p(-(0.2 + 0.7 * (m + 0.5) / 100000));
  EXPECT_NEAR(preintegration_mean_log_transmittance(0.2, 0.9), sum / 100000, 1e-9);
  EXPECT_NEAR(preintegration_mean_log_transmittance(0.9, 0.2), sum / 100000, 1e-9);
  // Where the closed form would cancel, its expansion: ln(1 - m) - d^2 / (24 (1 - m)^2).
  EXPECT_NEAR(preintegration_mean_log_transmittance(0.5, 0.5004), std::log(0.4998) - 0.0004 * 0.0004 / (24 * 0.4998 * 0.4998),
              1e-12);
  EXPECT_TRUE(std::isinf(preintegration_mean_log_transmittance(1.0, 1.0)));
  EXPECT_TRUE(std::isfinite(preintegration_mean_log_transmittance(0.9, 1.0)));  // opaque at one end only
}

// What the brick classification calls transparent must integrate to exactly nothing, or
// skipping would change bits: a segment between nodes of zero alpha is zero, exactly.
TEST(Preintegration, TransparentStretchesAreExactlyZero) {
  const std::vector<AlphaPoint> ramp{{0.0, 0.0}, {0.5, 0.0}, {0.6, 0.5}, {1.0, 0.5}};
  const PreintegratedTf tf = build_preintegrated_tf(build_lut(viridis(), ramp, 101), 2.0);
  for (int i = 0; i <= 50; ++i)
    for (int j = 0; j <= 50; ++j) {
      const SegmentRgba s = entry(tf, i, j);
      EXPECT_EQ(s.a, 0.0) << i << " -> " << j;
      EXPECT_EQ(s.r + s.g + s.b, 0.0) << i << " -> " << j;
    }
  EXPECT_GT(entry(tf, 50, 51).a, 0.0);  // reaching into the ramp
  EXPECT_GT(entry(tf, 0, 100).a, 0.0);
}

// A long LUT is resampled to the table's limit; a short one is used as it is.
TEST(Preintegration, LongLutsAreResampled) {
  const std::vector<AlphaPoint> ramp{{0.0, 0.0}, {1.0, 1.0}};
  const std::vector<Rgba> big = build_lut(viridis(), ramp, 4096);
  const std::vector<Rgba> small = preintegration_lut(big);
  ASSERT_EQ(small.size(), static_cast<std::size_t>(k_max_preintegrated_entries));
  for (std::size_t i = 0; i < small.size(); ++i) {
    const double t = static_cast<double>(i) / (small.size() - 1);
    EXPECT_NEAR(small[i].a, t, 1e-6);
    EXPECT_NEAR(small[i].g, lookup(big, t).g, 1e-7);
  }
  const std::vector<Rgba> lut = build_lut(viridis(), ramp, 100);
  EXPECT_EQ(preintegration_lut(lut), lut);
  // An opaque entry is opaque for any step, and the steps next to it stay finite.
  const PreintegratedTf tf = build_preintegrated_tf(lut, 1.0);
  EXPECT_EQ(entry(tf, 99, 99).a, 1.0f);
  EXPECT_EQ(integrate_segment(tf.lut, 99.0, 99.0, 1e-6).a, 1.0);
  const SegmentRgba next = integrate_segment(tf.lut, 98.5, 99.0, 1e-4);
  EXPECT_TRUE(std::isfinite(next.a) && std::isfinite(next.g));
  EXPECT_GT(next.a, 0.0);
}

// No step, no light.
TEST(Preintegration, AStepOfZeroLengthIsTransparent) {
  const std::vector<Rgba> lut = build_lut(viridis(), std::vector<AlphaPoint>{{0.0, 0.5}, {1.0, 1.0}}, 16);
  const PreintegratedTf tf = build_preintegrated_tf(lut, 0.0);
  for (float v : tf.table) EXPECT_EQ(v, 0.0f);
  EXPECT_EQ(integrate_segment(tf.lut, 3.0, 9.0, 0.0).a, 0.0);
  EXPECT_EQ(integrate_segment(tf.lut, 3.0, 9.0, -1.0).a, 0.0);
}

}  // namespace
}  // namespace helio

namespace helio {
namespace {

// The table is built once per transfer function and step, on the rank's render thread:
// print what a full-size one costs (no bound: timing is a benchmark's business).
TEST(Preintegration, TableBuildTime) {
  const std::vector<Rgba> lut = build_lut(viridis(), std::vector<AlphaPoint>{{0.0, 0.0}, {1.0, 0.5}}, 256);
  const auto t0 = std::chrono::steady_clock::now();
  const PreintegratedTf tf = build_preintegrated_tf(lut, 1.0);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[preintegration] 256^2 table built in %.1f ms\n", ms);
  EXPECT_EQ(tf.table.size(), 4u * 256 * 256);
}

}  // namespace
}  // namespace helio
