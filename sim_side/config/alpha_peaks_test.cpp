// alpha_envelope against the definition, sampled densely: at every position the folded ramp
// (read as the renderer reads a ramp) equals the largest of the ramp and each peak's tent,
// steps and peaks cut at the ends included; folding twice gives the same ramp (to rounding);
// and a configuration written back by to_toml, which writes the folded ramp alone, reads the same.
#include "sim_side/config/alpha_peaks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim_side/config/config.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {
namespace {

double tent(const AlphaPeak& p, double x) {
  return std::clamp(p.opacity, 0.0, 1.0) * std::max(0.0, 1.0 - std::abs(x - p.position) / p.width);
}

void expect_envelope(const std::vector<AlphaPoint>& ramp, const std::vector<AlphaPeak>& peaks, const char* name) {
  const std::vector<AlphaPoint> env = alpha_envelope(ramp, peaks);
  for (std::size_t i = 1; i < env.size(); ++i) ASSERT_LE(env[i - 1].position, env[i].position) << name;
  for (int k = 0; k <= 20000; ++k) {
    const double x = k / 20000.0;
    double want = ramp.empty() ? 0.0 : ramp_alpha(ramp, x);
    for (const AlphaPeak& p : peaks) want = std::max(want, tent(p, x));
    ASSERT_NEAR(ramp_alpha(env, x), want, 1e-12) << name << " at " << x;
  }
  const std::vector<AlphaPoint> twice = alpha_envelope(env, peaks);
  for (int k = 0; k <= 2000; ++k)
    ASSERT_NEAR(ramp_alpha(twice, k / 2000.0), ramp_alpha(env, k / 2000.0), 1e-12) << name << ": folding twice";
}

TEST(AlphaPeaks, TheFoldedRampIsTheMaximumOfRampAndTents) {
  expect_envelope({}, {{0.5, 0.05, 0.8}}, "one band alone");
  expect_envelope({{0.0, 0.0}, {1.0, 0.3}}, {{0.2, 0.1, 0.9}, {0.7, 0.02, 0.5}}, "a ramp crossed by two bands");
  expect_envelope({{0.0, 0.0}, {1.0, 0.3}}, {{0.9, 0.05, 0.1}}, "a band under the ramp");
  expect_envelope({{0.0, 0.1}, {0.4, 0.1}, {0.4, 0.6}, {1.0, 0.6}}, {{0.4, 0.2, 0.9}, {0.3, 0.25, 0.3}},
                  "a step, and overlapping bands");
  expect_envelope({}, {{0.0, 0.1, 0.7}, {1.0, 0.3, 0.4}}, "bands cut at both ends");
}

TEST(AlphaPeaks, LoadedScenesCarryTheFoldedRamp) {
  const LoadResult r = load_config_string(R"([[render.scene]]
field = "N"
alpha_peaks = [[0.3, 0.05, 0.6], [0.8, 0.1, 0.9]]
[[render.scene]]
field = "N"
alpha = [[0.0, 0.0], [1.0, 0.2]]
alpha_peaks = [[0.5, 0.1, 1.0]]
)");
  ASSERT_TRUE(r.ok());
  const auto& s = r.config.render.scenes;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(ramp_alpha(s[0].alpha, 0.3), 0.6, 1e-12);
  EXPECT_NEAR(ramp_alpha(s[0].alpha, 0.55), 0.0, 1e-12);  // between the bands: transparent
  EXPECT_NEAR(ramp_alpha(s[1].alpha, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(ramp_alpha(s[1].alpha, 0.9), 0.18, 1e-12);  // the ramp outside the band
  // Written back (the folded ramp, without the peaks) and read again: the same ramp, bit for bit.
  const std::string text = to_toml(r.config);
  EXPECT_EQ(text.find("\nalpha_peaks ="), std::string::npos) << text;
  const LoadResult again = load_config_string(text);
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(again.config.render.scenes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(again.config.render.scenes[i].alpha, s[i].alpha) << i;
  EXPECT_EQ(to_toml(again.config), text);
  const LoadResult bad = load_config_string("[[render.scene]]\nfield = \"N\"\nalpha_peaks = [[0.5, 0.0, 1.0]]\n");
  EXPECT_FALSE(bad.ok());
}

}  // namespace
}  // namespace helio
