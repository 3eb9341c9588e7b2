#include "sim_side/geometry/metric.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

namespace helio {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;  // exact: halving is exact in binary
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPoleSnap = 1e-9;

// lerp that returns a and b exactly at t = 0 and t = 1, so grid faces at x = 0 and x = N
// land on the configured extent bit for bit.
double lerp_exact(double a, double b, double t) {
  return t <= 0.5 ? a + (b - a) * t : b - (b - a) * (1.0 - t);
}

// Theta on the polar half eta in [0, pi/2], written as eta * ((1 + 2h) - 2h u (3 - 2u)),
// u = eta / pi: for h < 0 both terms are positive, so theta keeps full relative accuracy
// down to eta -> 0 even at h = -1/2, where the first term vanishes.
double theta_polar(double eta, double h) {
  const double u = eta / std::numbers::pi;
  return eta * ((1.0 + 2.0 * h) - 2.0 * h * u * (3.0 - 2.0 * u));
}
double dtheta_polar(double eta, double h) {
  const double u = eta / std::numbers::pi;
  return (1.0 + 2.0 * h) - 12.0 * h * u * (1.0 - u);
}

// Root of an increasing f on [lo, hi] (f(lo) <= 0 <= f(hi)) by Newton from x, taking the
// bisection step whenever Newton would leave the shrinking bracket. fd(x) -> {f, f'}.
template <class F>
double solve_increasing(F fd, double lo, double hi, double x) {
  for (int it = 0; it < 200; ++it) {
    const auto [f, df] = fd(x);
    if (f == 0.0) return x;
    if (f < 0.0) lo = x; else hi = x;
    double next = 0.5 * (lo + hi);
    if (df > 0.0) {
      const double step = f / df;
      if (std::abs(step) <= 2.0 * kEps * std::abs(x)) return x - step;  // converged
      const double newton = x - step;
      if (newton > lo && newton < hi) next = newton;
    }
    if (std::abs(next - x) <= 2.0 * kEps * std::abs(next) || next <= lo || next >= hi) return next;
    x = next;
  }
  return x;
}

struct ValueSlope {
  double f, df;
};

// Polar half: eta in [0, pi/2] with Theta(eta) = theta, theta <= pi/4.
double eta_polar(double theta, double h) {
  // Start from the root of the second-order expansion Theta ~ c1 eta + c2 eta^2
  // (cancellation-free quadratic formula; the discriminant is >= 4h^2 - 2h + 1 > 0 here).
  const double c1 = 1.0 + 2.0 * h, c2 = -6.0 * h / std::numbers::pi;
  const double disc = std::sqrt(std::max(0.0, c1 * c1 + 4.0 * c2 * theta));
  double x = (c1 + disc) > 0.0 ? 2.0 * theta / (c1 + disc) : theta;
  x = std::min(std::max(x, 0.0), kHalfPi);
  return solve_increasing(
      [&](double e) { return ValueSlope{theta_polar(e, h) - theta, dtheta_polar(e, h)}; }, 0.0,
      kHalfPi, x);
}

// Equatorial band: d = eta - pi/2 with (1 - h) d + 4 h d^3 / pi^2 = s, |s| <= pi/4.
double d_equatorial(double s, double h) {
  if (s == 0.0) return 0.0;
  const double c3 = 4.0 * h / (std::numbers::pi * std::numbers::pi);
  double d = s / (1.0 - h);  // h < 1e-3 here: the linear term dominates
  if (h >= 1e-3) {
    // Cardano for d^3 + p d + q = 0, p >= 0 (one real root), in the form
    // d = sign(s) |q| / (A^2 + A B + B^2), A = cbrt(|q|/2 + sqrt(q^2/4 + p^3/27)), B = p/(3A),
    // which has no cancellation (it is exact where h = 1 makes the root triple at s = 0).
    const double p = (1.0 - h) / c3, aq = std::abs(s) / c3;
    const double A = std::cbrt(0.5 * aq + std::sqrt(0.25 * aq * aq + p * p * p / 27.0));
    const double B = p / (3.0 * A);
    d = std::copysign(aq / (A * A + A * B + B * B), s);
  }
  d = std::min(std::max(d, -kHalfPi), kHalfPi);
  return solve_increasing(
      [&](double x) { return ValueSlope{(1.0 - h) * x + c3 * x * x * x - s, (1.0 - h) + 3.0 * c3 * x * x}; },
      -kHalfPi, kHalfPi, d);
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

bool is_quasi(Metric m) { return m == Metric::qspherical || m == Metric::qkerr_schild; }
bool is_kerr_schild_type(Metric m) {
  return m == Metric::kerr_schild || m == Metric::qkerr_schild || m == Metric::kerr_schild_0;
}


double quasi_theta(double eta, double h) {
  // Evaluated on the polar half and reflected, so Theta(pi - eta) = pi - Theta(eta) exactly.
  return eta <= kHalfPi ? theta_polar(eta, h) : std::numbers::pi - theta_polar(std::numbers::pi - eta, h);
}

double quasi_dtheta_deta(double eta, double h) {
  return eta <= kHalfPi ? dtheta_polar(eta, h) : dtheta_polar(std::numbers::pi - eta, h);
}

double quasi_eta(double theta, double h) {
  if (!(theta > 0.0)) return 0.0;  // also maps NaN to the pole rather than propagating it
  if (theta >= std::numbers::pi) return std::numbers::pi;
  if (h == 0.0) return theta;
  // pi - theta and theta - pi/2 below are exact (Sterbenz), so no accuracy is lost in the
  // reductions; only the final eta = pi/2 + d or pi - eta' rounds once.
  if (theta < 0.25 * std::numbers::pi) return eta_polar(theta, h);
  if (theta > 0.75 * std::numbers::pi) return std::numbers::pi - eta_polar(std::numbers::pi - theta, h);
  return kHalfPi + d_equatorial(theta - kHalfPi, h);
}

double kerr_horizon_radius(double a) {
  // (1 - a)(1 + a) rather than 1 - a^2: no cancellation as a -> 1.
  const double aa = std::min(std::abs(a), 1.0);
  return 1.0 + std::sqrt((1.0 - aa) * (1.0 + aa));
}

MetricBuild make_metric_geometry(const GridConfig& grid) {
  MetricBuild out;
  MetricGeometry& g = out.geometry;
  g.metric = grid.metric;
  const int dim = grid.dim();
  const bool sph = is_spherical_type(grid.metric);
  const bool quasi = is_quasi(grid.metric);
  if (dim < 1 || dim > 3) {
    out.error = error_at("grid.resolution", "needs 1 to 3 entries, got " + std::to_string(dim));
    return out;
  }
  g.dim = dim;
  for (int i = 0; i < dim; ++i) {
    if (grid.resolution[i] <= 0) {
      out.error = error_at("grid.resolution", "entry " + std::to_string(i + 1) + " is " +
                                                    std::to_string(grid.resolution[i]) +
                                                    "; cell counts must be > 0");
      return out;
    }
    g.cells[i] = static_cast<double>(grid.resolution[i]);
  }
  const int given = static_cast<int>(grid.extent.size());
  const int needed = sph ? 1 : dim;
  if (given < needed || given > dim) {
    out.error = error_at(
        "grid.extent", "has " + std::to_string(given) + " [lo, hi] pairs for a " + std::to_string(dim) +
                           "D " + metric_name(grid.metric) + " grid; expected " +
                           (sph && dim > 1 ? "1 to " + std::to_string(dim) : std::to_string(dim)));
    return out;
  }
  const std::array<std::array<double, 2>, 3> angular_default{{{0.0, 0.0}, {0.0, std::numbers::pi}, {0.0, 2.0 * std::numbers::pi}}};
  for (int i = 0; i < dim; ++i) {
    const std::array<double, 2> e = i < given ? grid.extent[i] : angular_default[i];
    g.lo[i] = e[0];
    g.hi[i] = e[1];
    if (!std::isfinite(e[0]) || !std::isfinite(e[1]) || !(e[0] < e[1])) {
      out.error = error_at("grid.extent", "axis " + std::to_string(i + 1) + " = [" + num(e[0]) + ", " +
                                                num(e[1]) + "] must be finite with lo < hi");
      return out;
    }
  }
  if (sph) {
    if (!quasi && g.lo[0] < 0.0) {
      out.error = error_at("grid.extent", "the radial range starts at r = " + num(g.lo[0]) + " < 0");
      return out;
    }
    if (dim >= 2) {
      if (std::abs(g.lo[1]) <= kPoleSnap) g.lo[1] = 0.0;
      if (std::abs(g.hi[1] - std::numbers::pi) <= kPoleSnap) g.hi[1] = std::numbers::pi;
      if (g.lo[1] < 0.0 || g.hi[1] > std::numbers::pi) {
        out.error = error_at("grid.extent", "the theta range [" + num(g.lo[1]) + ", " + num(g.hi[1]) +
                                                  "] leaves [0, pi]");
        return out;
      }
    }
  }
  if (quasi) {
    g.r0 = grid.qsph_r0;
    g.h = grid.qsph_h;
    if (!std::isfinite(g.r0) || !(g.lo[0] - g.r0 > 0.0)) {
      out.error = error_at("grid.metric.qsph_r0", "= " + num(g.r0) + " must lie below the inner radius " +
                                                        num(g.lo[0]) + " (r - r0 is taken the log of)");
      return out;
    }
    if (!(g.h >= -0.5 && g.h <= 1.0)) {
      out.error = error_at("grid.metric.qsph_h",
                             "= " + num(g.h) + " is outside [-0.5, 1]: d theta/d eta = 1 + 2h at the poles "
                             "and 1 - h at the equator, so the theta grid would fold over itself");
      return out;
    }
  }
  if (grid.metric == Metric::kerr_schild || grid.metric == Metric::qkerr_schild) {
    g.a = grid.ks_a;
    if (!(std::abs(g.a) <= 1.0)) {
      out.error = error_at("grid.metric.ks_a", "= " + num(g.a) + " exceeds |a| <= 1 (no horizon: naked singularity)");
      return out;
    }
  }
  for (int i = 0; i < dim; ++i) {
    g.map[i] = AxisMap::uniform;
    g.u_lo[i] = g.lo[i];
    g.u_hi[i] = g.hi[i];
  }
  if (quasi) {
    g.map[0] = AxisMap::log_radius;
    g.u_lo[0] = std::log(g.lo[0] - g.r0);
    g.u_hi[0] = std::log(g.hi[0] - g.r0);
    if (dim >= 2) {
      g.map[1] = AxisMap::quasi_theta;
      g.u_lo[1] = quasi_eta(g.lo[1], g.h);
      g.u_hi[1] = quasi_eta(g.hi[1], g.h);
    }
  }
  return out;
}

double physical_from_code(const MetricGeometry& g, int axis, double x) {
  const double u = lerp_exact(g.u_lo[axis], g.u_hi[axis], x / g.cells[axis]);
  switch (g.map[axis]) {
    case AxisMap::uniform: return u;
    case AxisMap::log_radius: return g.r0 + std::exp(u);
    case AxisMap::quasi_theta: return quasi_theta(u, g.h);
  }
  return u;
}

double code_from_physical(const MetricGeometry& g, int axis, double X) {
  double u = X;
  switch (g.map[axis]) {
    case AxisMap::uniform: break;
    case AxisMap::log_radius:
      u = X - g.r0 > 0.0 ? std::log(X - g.r0) : -std::numeric_limits<double>::infinity();
      break;
    case AxisMap::quasi_theta: u = quasi_eta(X, g.h); break;
  }
  return g.cells[axis] * ((u - g.u_lo[axis]) / (g.u_hi[axis] - g.u_lo[axis]));
}

Vec3 physical_from_code(const MetricGeometry& g, const Vec3& x) {
  Vec3 X = x;
  for (int i = 0; i < g.dim; ++i) X[i] = physical_from_code(g, i, x[i]);
  return X;
}

Vec3 code_from_physical(const MetricGeometry& g, const Vec3& X) {
  Vec3 x = X;
  for (int i = 0; i < g.dim; ++i) x[i] = code_from_physical(g, i, X[i]);
  return x;
}

double horizon_radius(const MetricGeometry& g) {
  if (g.metric == Metric::kerr_schild || g.metric == Metric::qkerr_schild) return kerr_horizon_radius(g.a);
  return 0.0;
}

}  // namespace helio
