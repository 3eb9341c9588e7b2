#include "sim_side/geometry/spatial_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace helio {
namespace {


TEST(SpatialMetric, KerrSchildAtZeroSpinIsSchwarzschild) {
  for (double r : {0.5, 1.0, 2.0, 3.7, 100.0}) {
    for (double th : {0.1, 1.0, std::numbers::pi / 2, 2.9}) {
      const SpatialMetric m = kerr_schild_spatial_metric(r, th, 0.0);
      EXPECT_DOUBLE_EQ(m.rr, 1.0 + 2.0 / r);
      EXPECT_DOUBLE_EQ(m.thth, r * r);
      EXPECT_DOUBLE_EQ(m.phph, r * r * std::sin(th) * std::sin(th));
      EXPECT_EQ(m.rph, 0.0);
      EXPECT_DOUBLE_EQ(m.alpha, std::sqrt(r / (r + 2.0)));
      EXPECT_DOUBLE_EQ(m.beta_r, 2.0 / (r + 2.0));
    }
  }
}

TEST(SpatialMetric, KerrSchildMatchesBoyerLindquistAndDeterminant) {
  for (double a : {0.5, 0.9, 0.999}) {
    for (double r : {1.2, 2.0, 5.0, 40.0}) {
      for (double th : {0.2, 0.8, std::numbers::pi / 2, 2.5}) {
        const SpatialMetric m = kerr_schild_spatial_metric(r, th, a);
        const double s2 = std::sin(th) * std::sin(th), c2 = std::cos(th) * std::cos(th);
        const double sigma = r * r + a * a * c2, delta = r * r - 2 * r + a * a;
        const double A = (r * r + a * a) * (r * r + a * a) - a * a * delta * s2;
        // g_phph is the same in Boyer-Lindquist and Kerr-Schild coordinates.
        EXPECT_NEAR(m.phph, A * s2 / sigma, 1e-12 * m.phph);
        EXPECT_NEAR(m.thth, sigma, 1e-13 * sigma);
        // sqrt(-g) = Sigma sin(theta) = alpha sqrt(det h).
        const double det = m.thth * (m.rr * m.phph - m.rph * m.rph);
        EXPECT_NEAR(m.alpha * std::sqrt(det), sigma * std::sin(th), 1e-12 * sigma);
      }
    }
  }
}

TEST(SpatialMetric, OrthonormalTriadPreservesInnerProducts) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double a : {0.0, 0.6, 0.99}) {
    const SpatialMetric m = kerr_schild_spatial_metric(1.7, 1.1, a);
    auto h = [&](const Vec3& x, const Vec3& y) {
      return m.rr * x[0] * y[0] + m.thth * x[1] * y[1] + m.phph * x[2] * y[2] +
             m.rph * (x[0] * y[2] + x[2] * y[0]);
    };
    for (int k = 0; k < 100; ++k) {
      const Vec3 v{u(rng), u(rng), u(rng)}, w{u(rng), u(rng), u(rng)};
      const Vec3 vh = orthonormal_from_contravariant(m, v), wh = orthonormal_from_contravariant(m, w);
      EXPECT_NEAR(dot(vh, wh), h(v, w), 1e-12 * (1 + std::abs(h(v, w))));
    }
    // d_theta and d_phi map onto their own triad legs.
    const Vec3 eth = orthonormal_from_contravariant(m, {0, 1, 0});
    EXPECT_NEAR(eth[1], std::sqrt(m.thth), 1e-14);
    EXPECT_EQ(eth[0], 0.0);
    const Vec3 eph = orthonormal_from_contravariant(m, {0, 0, 1});
    EXPECT_EQ(eph[0], 0.0);
    EXPECT_NEAR(eph[2], std::sqrt(m.phph), 1e-14);
  }
  // On the axis phi drops out.
  const SpatialMetric axis = kerr_schild_spatial_metric(3.0, 0.0, 0.5);
  const Vec3 v = orthonormal_from_contravariant(axis, {1, 2, 3});
  EXPECT_NEAR(v[0], std::sqrt(axis.rr), 1e-15);
  EXPECT_NEAR(v[1], 2 * std::sqrt(axis.thth), 1e-14);
  EXPECT_EQ(v[2], 0.0);
}

TEST(SpatialMetric, DispatchByMetric) {
  MetricGeometry g;
  g.dim = 2;
  g.a = 0.7;
  const Vec3 p{3.0, 0.6, 0.0};
  g.metric = Metric::minkowski;
  EXPECT_EQ(spatial_metric(g, p).rr, 1.0);
  EXPECT_EQ(spatial_metric(g, p).thth, 1.0);
  for (Metric m : {Metric::spherical, Metric::qspherical, Metric::kerr_schild_0}) {
    g.metric = m;
    const SpatialMetric s = spatial_metric(g, p);
    EXPECT_EQ(s.rr, 1.0);
    EXPECT_DOUBLE_EQ(s.thth, 9.0);
    EXPECT_DOUBLE_EQ(s.phph, 9.0 * std::sin(0.6) * std::sin(0.6));
    EXPECT_EQ(s.alpha, 1.0);
  }
  for (Metric m : {Metric::kerr_schild, Metric::qkerr_schild}) {
    g.metric = m;
    EXPECT_DOUBLE_EQ(spatial_metric(g, p).rph, kerr_schild_spatial_metric(3.0, 0.6, 0.7).rph);
  }
}

}  // namespace
}  // namespace helio
