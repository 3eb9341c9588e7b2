#include "sim_side/geometry/metric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace helio {
namespace {


GridConfig grid(Metric m, std::vector<std::int64_t> res, std::vector<std::array<double, 2>> ext,
                double r0 = 0.0, double h = 0.0, double a = 0.0) {
  GridConfig g;
  g.metric = m;
  g.resolution = std::move(res);
  g.extent = std::move(ext);
  g.qsph_r0 = r0;
  g.qsph_h = h;
  g.ks_a = a;
  return g;
}

MetricGeometry build(const GridConfig& g) {
  const MetricBuild b = make_metric_geometry(g);
  EXPECT_FALSE(b.error) << (b.error ? b.error->key + ": " + b.error->message : "");
  return b.geometry;
}

// Round trips at every point of a fine lattice plus random points, each axis measured on its
// own scale: N_i for code coordinates, max(|lo|, |hi|) for physical ones. quasi_flat_skip
// skips code->physical->code where d theta/d eta < 1e-2 (the map is flat there, so theta,
// rounded to a double, no longer pins eta to 1e-12; that case has its own test below).
void check_round_trips(const MetricGeometry& g, bool quasi_flat_skip = false) {
  std::mt19937_64 rng(42);
  const int lattice = 257;
  for (int axis = 0; axis < g.dim; ++axis) {
    const double n = g.cells[axis];
    const double pscale = std::max(std::abs(g.lo[axis]), std::abs(g.hi[axis]));
    std::uniform_real_distribution<double> ux(0.0, n), uX(g.lo[axis], g.hi[axis]);
    std::vector<double> xs, Xs;
    for (int k = 0; k <= lattice; ++k) xs.push_back(n * k / lattice);
    for (int k = 0; k < 2000; ++k) xs.push_back(ux(rng));
    for (int k = 0; k <= lattice; ++k) Xs.push_back(g.lo[axis] + (g.hi[axis] - g.lo[axis]) * k / lattice);
    for (int k = 0; k < 2000; ++k) Xs.push_back(uX(rng));
    for (double x : xs) {
      const double X = physical_from_code(g, axis, x);
      if (quasi_flat_skip && g.map[axis] == AxisMap::quasi_theta) {
        const double eta = g.u_lo[axis] + (g.u_hi[axis] - g.u_lo[axis]) * x / n;
        if (quasi_dtheta_deta(eta, g.h) < 1e-2) continue;
      }
      EXPECT_NEAR(code_from_physical(g, axis, X), x, 1e-12 * n) << metric_name(g.metric) << " axis " << axis;
    }
    for (double X : Xs) {
      const double x = code_from_physical(g, axis, X);
      EXPECT_NEAR(physical_from_code(g, axis, x), X, 1e-12 * pscale) << metric_name(g.metric) << " axis " << axis;
    }
  }
}

TEST(Metric, MinkowskiIsUniformPerAxis) {
  const MetricGeometry g = build(grid(Metric::minkowski, {64, 32, 16}, {{-2.0, 2.0}, {0.0, 1.0}, {10.0, 26.0}}));
  // Cell i covers [i, i+1): face 16 of x1 is at -2 + 16 * (4 / 64) = -1.
  EXPECT_DOUBLE_EQ(physical_from_code(g, 0, 16.0), -1.0);
  EXPECT_DOUBLE_EQ(physical_from_code(g, 1, 8.0), 0.25);
  EXPECT_DOUBLE_EQ(physical_from_code(g, 2, 0.5), 10.5);
  for (int i = 0; i < 3; ++i) {  // faces land on the extent exactly
    EXPECT_EQ(physical_from_code(g, i, 0.0), g.lo[i]);
    EXPECT_EQ(physical_from_code(g, i, g.cells[i]), g.hi[i]);
  }
  const Vec3 X = physical_from_code(g, Vec3{32.0, 16.0, 8.0});
  EXPECT_DOUBLE_EQ(X[0], 0.0);
  EXPECT_DOUBLE_EQ(X[1], 0.5);
  EXPECT_DOUBLE_EQ(X[2], 18.0);
  check_round_trips(g);
  check_round_trips(build(grid(Metric::minkowski, {100}, {{0.0, 3.0}})));
  check_round_trips(build(grid(Metric::minkowski, {100, 7}, {{-1e3, 1e3}, {5.0, 6.0}})));
}

TEST(Metric, SphericalAndKerrSchildAreUniformInRTheta) {
  for (Metric m : {Metric::spherical, Metric::kerr_schild, Metric::kerr_schild_0}) {
    const MetricGeometry g = build(grid(m, {128, 64}, {{1.0, 9.0}, {0.0, std::numbers::pi}}, 0.0, 0.0, 0.9));
    EXPECT_DOUBLE_EQ(physical_from_code(g, 0, 64.0), 5.0);
    EXPECT_DOUBLE_EQ(physical_from_code(g, 1, 16.0), std::numbers::pi / 4);
    check_round_trips(g);
  }
  // Theta and phi default to [0, pi] and [0, 2 pi] when only r is given.
  const MetricGeometry g3 = build(grid(Metric::spherical, {32, 16, 8}, {{1.0, 2.0}}));
  EXPECT_EQ(g3.hi[1], std::numbers::pi);
  EXPECT_DOUBLE_EQ(g3.hi[2], 2 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(physical_from_code(g3, 2, 2.0), std::numbers::pi / 2);
  check_round_trips(g3);
}

TEST(Metric, QuasiSphericalRadiusIsLogarithmic) {
  // r = r0 + exp(chi), chi uniform: the middle face sits at the geometric mean of r - r0.
  for (double r0 : {0.0, -0.5, 0.9}) {
    const MetricGeometry g = build(grid(Metric::qspherical, {200, 100}, {{1.0, 1000.0}, {0.0, std::numbers::pi}}, r0, 0.3));
    EXPECT_EQ(g.map[0], AxisMap::log_radius);
    EXPECT_NEAR(physical_from_code(g, 0, 100.0), r0 + std::sqrt((1.0 - r0) * (1000.0 - r0)), 1e-12 * 1000);
    EXPECT_NEAR(physical_from_code(g, 0, 0.0), 1.0, 1e-14);
    EXPECT_NEAR(physical_from_code(g, 0, 200.0), 1000.0, 1e-12);
    // One cell step multiplies r - r0 by the same factor everywhere.
    const double q = std::pow((1000.0 - r0) / (1.0 - r0), 1.0 / 200.0);
    EXPECT_NEAR((physical_from_code(g, 0, 51.0) - r0) / (physical_from_code(g, 0, 50.0) - r0), q, 1e-13);
    // Below r0 there is no grid.
    EXPECT_TRUE(std::isinf(code_from_physical(g, 0, r0)));
  }
}

TEST(Metric, QuasiThetaFollowsTheFormula) {
  // eta = x2 pi / N2 on [0, pi]; at eta = pi/4:
  // theta = pi/4 + 2h (pi/4)(pi/2)(3pi/4)/pi^2 = pi/4 + 3 h pi / 16.
  for (double h : {-0.5, 0.0, 0.3, 0.5, 1.0}) {
    const MetricGeometry g = build(grid(Metric::qspherical, {64, 96}, {{1.0, 10.0}, {0.0, std::numbers::pi}}, 0.0, h));
    EXPECT_NEAR(physical_from_code(g, 1, 24.0), std::numbers::pi / 4 + 3 * h * std::numbers::pi / 16, 1e-15);
    EXPECT_EQ(physical_from_code(g, 1, 0.0), 0.0);
    EXPECT_EQ(physical_from_code(g, 1, 96.0), std::numbers::pi);
    EXPECT_NEAR(physical_from_code(g, 1, 48.0), std::numbers::pi / 2, 1e-15);
    EXPECT_NEAR(physical_from_code(g, 1, 72.0), std::numbers::pi - (std::numbers::pi / 4 + 3 * h * std::numbers::pi / 16), 1e-15);  // antisymmetry
  }
}

TEST(Metric, QuasiMetricsRoundTrip) {
  for (Metric m : {Metric::qspherical, Metric::qkerr_schild}) {
    for (double h : {-0.5, 0.0, 0.3, 0.5, 1.0}) {
      check_round_trips(build(grid(m, {256, 128}, {{1.2, 500.0}, {0.0, std::numbers::pi}}, 0.0, h, 0.99)), true);
      check_round_trips(build(grid(m, {64, 32, 16}, {{1.2, 50.0}, {0.0, std::numbers::pi}, {0.0, 2 * std::numbers::pi}}, -1.0, h, 0.5)), true);
    }
  }
}

TEST(Metric, QuasiThetaPartialExtentMapsEtaUniformly) {
  // A theta extent [0.3, 2.5]: eta runs uniformly over [eta(0.3), eta(2.5)], so the end faces
  // are exactly the extent and Theta of the uniform eta is the face position.
  const double h = 0.5;
  const MetricGeometry g = build(grid(Metric::qspherical, {16, 40}, {{1.0, 10.0}, {0.3, 2.5}}, 0.0, h));
  EXPECT_NEAR(physical_from_code(g, 1, 0.0), 0.3, 1e-15);
  EXPECT_NEAR(physical_from_code(g, 1, 40.0), 2.5, 1e-15);
  const double e0 = quasi_eta(0.3, h), e1 = quasi_eta(2.5, h);
  EXPECT_NEAR(quasi_theta(e0, h), 0.3, 1e-15);
  EXPECT_NEAR(quasi_theta(e1, h), 2.5, 1e-15);
  for (int k = 0; k <= 40; ++k)
    EXPECT_NEAR(physical_from_code(g, 1, k), quasi_theta(e0 + (e1 - e0) * k / 40.0, h), 1e-14);
  check_round_trips(g, true);
}

// Independent reference for the inverse: bisection on Theta in long double.
long double reference_eta(long double theta, long double h) {
  const long double pi = 3.141592653589793238462643383279502884L;
  long double lo = 0, hi = pi;
  for (int i = 0; i < 100; ++i) {  // 2^-100 pi: below long double resolution of eta
    const long double mid = 0.5L * (lo + hi);
    const long double t = mid + 2 * h * mid * (pi - 2 * mid) * (pi - mid) / (pi * pi);
    if (t < theta) lo = mid; else hi = mid;
  }
  return 0.5L * (lo + hi);
}

std::vector<double> theta_samples() {
  std::vector<double> th;
  for (int k = 0; k <= 20000; ++k) th.push_back(std::numbers::pi * k / 20000.0);
  for (int e = 1; e <= 15; ++e) {  // clustered at the poles and the equator
    const double d = std::pow(10.0, -e);
    th.insert(th.end(), {d, std::numbers::pi - d, std::numbers::pi / 2 - d, std::numbers::pi / 2 + d});
  }
  th.push_back(1e-300);
  th.push_back(std::nextafter(std::numbers::pi / 2, 0.0));
  th.push_back(std::nextafter(std::numbers::pi / 2, 4.0));
  return th;
}

TEST(QuasiTheta, SlopeAndMonotonicity) {
  // d theta/d eta = 1 + 2h at the poles and 1 - h at the equator (derivation in metric.hpp).
  for (double h : {-1.0, -0.5, 0.0, 0.3, 0.5, 1.0}) {
    EXPECT_NEAR(quasi_dtheta_deta(0.0, h), 1 + 2 * h, 1e-15);
    EXPECT_NEAR(quasi_dtheta_deta(std::numbers::pi, h), 1 + 2 * h, 1e-15);
    EXPECT_NEAR(quasi_dtheta_deta(std::numbers::pi / 2, h), 1 - h, 1e-15);
    for (int k = 1; k < 1000; ++k) {  // analytic slope against a central difference
      const double eta = std::numbers::pi * k / 1000.0, step = 1e-6;
      const double fd = (quasi_theta(eta + step, h) - quasi_theta(eta - step, h)) / (2 * step);
      EXPECT_NEAR(quasi_dtheta_deta(eta, h), fd, 1e-8);
    }
  }
  // Within [-1/2, 1] Theta never decreases; at h = -1 it dips below zero next to the pole.
  for (double h : {-0.5, 0.3, 1.0}) {
    double prev = -1.0;
    for (int k = 0; k <= 100000; ++k) {
      const double t = quasi_theta(std::numbers::pi * k / 100000.0, h);
      EXPECT_GT(t, prev);
      prev = t;
    }
  }
  EXPECT_LT(quasi_theta(0.01, -1.0), 0.0);
  EXPECT_LT(quasi_theta(std::numbers::pi / 2 + 0.01, 1.2), quasi_theta(std::numbers::pi / 2 - 0.01, 1.2));
}

TEST(QuasiTheta, InverseOverTheWholeRange) {
  for (double h : {-0.5, 0.0, 0.3, 0.5, 1.0}) {
    for (double theta : theta_samples()) {
      const double eta = quasi_eta(theta, h);
      ASSERT_GE(eta, 0.0);
      ASSERT_LE(eta, std::numbers::pi);
      // Residual: Theta(eta(theta)) = theta to 1e-12 relative, down to theta = 1e-300.
      EXPECT_NEAR(quasi_theta(eta, h), theta, 1e-12 * theta) << "h=" << h << " theta=" << theta;
      // Against the long-double reference wherever the reference itself is sharp (the
      // reference's own error is ~1e-19 / slope); the flat points have closed forms below.
      const long double ref = reference_eta(theta, h);
      if (quasi_dtheta_deta(static_cast<double>(ref), h) > 1e-3 && theta > 1e-6) {
        EXPECT_NEAR(eta, static_cast<double>(ref), 1e-12 * static_cast<double>(ref)) << "h=" << h << " theta=" << theta;
      }
    }
  }
}

TEST(QuasiTheta, EtaRoundTripAwayFromFlatPoints) {
  for (double h : {-0.5, 0.0, 0.3, 0.5, 1.0}) {
    for (int k = 0; k <= 20000; ++k) {
      const double eta = std::numbers::pi * k / 20000.0;
      // theta is a double: eta is pinned only to ~ulp(theta) / slope (relative: by the
      // condition number theta / (eta slope)); ask 1e-12 where that allows it.
      const double slope = quasi_dtheta_deta(eta, h);
      if (slope < 1e-2) continue;
      EXPECT_NEAR(quasi_eta(quasi_theta(eta, h), h), eta, 1e-12 * std::max(eta, 1e-300)) << "h=" << h;
    }
    for (int e = 1; e <= 140; e += 7) {  // tiny eta near the pole, relative accuracy (theta
      const double eta = std::pow(10.0, -e);  // ~ eta^2 at h = -1/2 must stay a normal double)
      if (quasi_dtheta_deta(eta, h) < 1e-2 && h != -0.5) continue;
      EXPECT_NEAR(quasi_eta(quasi_theta(eta, h), h), eta, 1e-12 * eta) << "h=" << h << " eta=" << eta;
    }
  }
}

TEST(QuasiTheta, FlatPointsHaveClosedForms) {
  // h = 1: theta - pi/2 = 4 d^3 / pi^2 with d = eta - pi/2, a triple root at the equator.
  for (int e = 1; e <= 16; ++e) {
    for (double sign : {-1.0, 1.0}) {
      const double theta = std::numbers::pi / 2 + sign * std::pow(10.0, -e);
      const double ref = std::numbers::pi / 2 + std::cbrt(std::numbers::pi * std::numbers::pi * (theta - std::numbers::pi / 2) / 4);
      EXPECT_NEAR(quasi_eta(theta, 1.0), ref, 1e-12 * ref) << "theta=" << theta;
    }
  }
  EXPECT_EQ(quasi_eta(std::numbers::pi / 2, 1.0), std::numbers::pi / 2);
  // h = -1/2: theta = pi u^2 (3 - 2u), u = eta/pi, a double root at the pole. Reference by the
  // contraction u = sqrt(theta / (pi (3 - 2u))) in long double.
  for (int e = 1; e <= 300; e += 3) {
    const double theta = std::pow(10.0, -e);
    long double u = 0;
    for (int i = 0; i < 200; ++i) u = std::sqrt(theta / (3.141592653589793238462643383279502884L * (3 - 2 * u)));
    const double ref = static_cast<double>(u * 3.141592653589793238462643383279502884L);
    EXPECT_NEAR(quasi_eta(theta, -0.5), ref, 1e-12 * ref) << "theta=" << theta;
  }
  // The same double root at theta = pi, by the reflection eta(pi - g) = pi - eta(g) (the
  // gap g = pi - theta of a double theta is exact).
  for (int e = 1; e <= 15; ++e) {
    const double theta = std::numbers::pi - std::pow(10.0, -e);
    const double gap = std::numbers::pi - theta;
    long double u = 0;
    for (int i = 0; i < 200; ++i) u = std::sqrt(gap / (3.141592653589793238462643383279502884L * (3 - 2 * u)));
    const double ref = std::numbers::pi - static_cast<double>(u * 3.141592653589793238462643383279502884L);
    EXPECT_NEAR(quasi_eta(theta, -0.5), ref, 1e-12 * ref) << "theta=" << theta;
  }
}

TEST(QuasiTheta, OutOfRangeInputsAreClamped) {
  EXPECT_EQ(quasi_eta(-0.1, 0.3), 0.0);
  EXPECT_EQ(quasi_eta(4.0, 0.3), std::numbers::pi);
  EXPECT_EQ(quasi_eta(std::nan(""), 0.3), 0.0);
}

TEST(Metric, QuasiHOutsideTheMonotoneRangeIsRejected) {
  for (double h : {-1.0, -0.51, 1.01}) {
    const MetricBuild b = make_metric_geometry(grid(Metric::qspherical, {8, 8}, {{1.0, 2.0}, {0.0, std::numbers::pi}}, 0.0, h));
    ASSERT_TRUE(b.error) << h;
    EXPECT_EQ(b.error->key, "grid.metric.qsph_h");
    EXPECT_NE(b.error->message.find("fold"), std::string::npos);
  }
  for (double h : {-0.5, 1.0})
    EXPECT_FALSE(make_metric_geometry(grid(Metric::qkerr_schild, {8, 8}, {{1.0, 2.0}, {0.0, std::numbers::pi}}, 0.0, h)).error);
}

TEST(Metric, KerrHorizon) {
  // 1 + sqrt(1 - a^2), evaluated by hand: a = 0.5 -> 1 + sqrt(3)/2, 0.9 -> 1 + sqrt(0.19),
  // 0.999 -> 1 + sqrt(0.001999).
  const std::vector<std::pair<double, double>> table{
      {0.0, 2.0}, {0.5, 1.8660254037844386}, {0.9, 1.4358898943540672}, {0.999, 1.044710177812216}};
  for (auto [a, rh] : table) {
    EXPECT_NEAR(kerr_horizon_radius(a), rh, 1e-15) << a;
    // The outer root of Delta = r^2 - 2r + a^2.
    const double r = kerr_horizon_radius(a);
    EXPECT_NEAR(r * r - 2 * r + a * a, 0.0, 1e-14);
    for (Metric m : {Metric::kerr_schild, Metric::qkerr_schild}) {
      const MetricGeometry g = build(grid(m, {16, 16}, {{1.0, 10.0}, {0.0, std::numbers::pi}}, 0.0, 0.0, a));
      EXPECT_NEAR(horizon_radius(g), rh, 1e-15);
    }
  }
  EXPECT_EQ(kerr_horizon_radius(1.0), 1.0);
  for (Metric m : {Metric::minkowski, Metric::spherical, Metric::qspherical, Metric::kerr_schild_0})
    EXPECT_EQ(horizon_radius(build(grid(m, {16, 16}, {{1.0, 10.0}, {0.0, 3.0}}, 0.0, 0.0, 0.9))), 0.0);
}

TEST(Metric, BadGridsNameTheirKey) {
  struct Case {
    GridConfig g;
    const char* key;
  };
  const std::vector<Case> cases{
      {grid(Metric::minkowski, {}, {}), "grid.resolution"},
      {grid(Metric::minkowski, {1, 2, 3, 4}, {}), "grid.resolution"},
      {grid(Metric::minkowski, {8, 0}, {{0, 1}, {0, 1}}), "grid.resolution"},
      {grid(Metric::minkowski, {8, 8}, {{0, 1}}), "grid.extent"},
      {grid(Metric::spherical, {8, 8}, {}), "grid.extent"},
      {grid(Metric::minkowski, {8}, {{1, 1}}), "grid.extent"},
      {grid(Metric::minkowski, {8}, {{0, std::nan("")}}), "grid.extent"},
      {grid(Metric::spherical, {8, 8}, {{-1, 1}, {0, std::numbers::pi}}), "grid.extent"},
      {grid(Metric::spherical, {8, 8}, {{1, 2}, {0, 3.5}}), "grid.extent"},
      {grid(Metric::qspherical, {8, 8}, {{1, 2}, {0, std::numbers::pi}}, 1.0), "grid.metric.qsph_r0"},
      {grid(Metric::kerr_schild, {8, 8}, {{1, 2}, {0, std::numbers::pi}}, 0, 0, 1.2), "grid.metric.ks_a"},
  };
  for (const Case& c : cases) {
    const MetricBuild b = make_metric_geometry(c.g);
    ASSERT_TRUE(b.error) << c.key;
    EXPECT_EQ(b.error->key, c.key) << b.error->message;
    EXPECT_FALSE(b.error->message.empty());
  }
  // A pole written with a few digits still means the pole.
  const MetricGeometry g = build(grid(Metric::qspherical, {8, 8}, {{1, 2}, {0.0, 3.1415926536}}, 0.0, 0.2));
  EXPECT_EQ(g.hi[1], std::numbers::pi);
}

}  // namespace
}  // namespace helio
