#include "sim_side/fieldlines/cosine_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace helio {
namespace {


TEST(CosineTransform, MatchesTheDefiningSumsForEveryLength) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 3, 5, 8, 12, 17, 64, 100}) {
    std::vector<double> x(n);
    for (double& v : x) v = u(rng);
    std::vector<double> want(n);
    for (int k = 0; k < n; ++k) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += x[i] * std::cos(std::numbers::pi * k * (i + 0.5) / n);
      want[k] = s * std::sqrt((k == 0 ? 1.0 : 2.0) / n);
    }
    std::vector<double> got = x;
    const CosineTransform t(n);
    t.forward(got.data(), 1);
    for (int k = 0; k < n; ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << "n " << n << " k " << k;
    t.inverse(got.data(), 1);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(got[i], x[i], 1e-12) << "n " << n << " i " << i;
  }
}

TEST(CosineTransform, StridedAccess) {
  std::vector<double> x{1, 99, 2, 99, 3, 99};
  const CosineTransform t(3);
  t.forward(x.data(), 2);
  EXPECT_NEAR(x[0], 6.0 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(x[1], 99);
  t.inverse(x.data(), 2);
  EXPECT_NEAR(x[2], 2.0, 1e-12);
}

TEST(Dft, BluesteinAgreesWithTheDefinition) {
  for (int n : {6, 7, 16, 31}) {
    std::vector<std::complex<double>> x(n);
    for (int i = 0; i < n; ++i) x[i] = {std::sin(1.3 * i), std::cos(0.7 * i * i)};
    std::vector<std::complex<double>> got = x;
    dft(got, false);
    for (int k = 0; k < n; ++k) {
      std::complex<double> s = 0.0;
      for (int m = 0; m < n; ++m) s += x[m] * std::polar(1.0, -2.0 * std::numbers::pi * k * m / n);
      EXPECT_NEAR(std::abs(got[k] - s), 0.0, 1e-10) << n;
    }
  }
}

}  // namespace
}  // namespace helio
