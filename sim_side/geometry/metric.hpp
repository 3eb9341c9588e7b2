#pragma once
// The grid's coordinate maps: code coordinates (cell units, x_i in [0, N_i], cell i covering
// [i, i+1)) to physical coordinates and back, for every metric a simulation can declare.
// Physical coordinates are (x, y, z) for minkowski and (r, theta, phi) for the spherical
// family. Everything here is a pure double-precision function of plain data, so the OpenCL
// kernels can mirror it line by line.
//
// Axis maps (t = x_i / N_i, lerp exact at both ends):
//   uniform      X = lerp(lo, hi, t)                              all Cartesian axes, phi,
//                                                                 r and theta of spherical,
//                                                                 kerr_schild, kerr_schild_0
//   log radius   r = r0 + exp(chi), chi = lerp(ln(rmin - r0), ln(rmax - r0), t)
//                                                                 r of qspherical, qkerr_schild
//   quasi theta  theta = Theta(eta), eta = lerp(eta_lo, eta_hi, t)   theta of the q-metrics
// with  Theta(eta) = eta + 2 h eta (pi - 2 eta)(pi - eta) / pi^2  and [eta_lo, eta_hi] the
// eta range that Theta maps onto the grid's theta extent ([0, pi] -> [0, pi]).
//
// Monotonicity of Theta: with u = eta / pi,
//   dTheta/deta = 1 + 2 h g(u),   g(u) = 1 - 6u + 6u^2,   g in [-1/2, 1] on [0, 1]
// (g = 1 at the poles, -1/2 at the equator). So dTheta/deta >= 0 on [0, pi] exactly when
// h in [-1/2, 1]: at h = 1 it vanishes at the equator only, at h = -1/2 at the poles only,
// and Theta stays strictly increasing. For h < -1/2 the slope at the poles is 1 + 2h < 0
// (Theta(eta) < 0 just above eta = 0) and for h > 1 it is 1 - h < 0 at the equator: the grid
// folds over itself and has no inverse, so such h is rejected, not silently inverted.
// Theta is antisymmetric about the equator: Theta(pi - eta) = pi - Theta(eta), and with
// d = eta - pi/2 it is the odd cubic Theta - pi/2 = (1 - h) d + 4 h d^3 / pi^2.
#include <array>
#include <optional>

#include "sim_side/config/config.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio {

// is_spherical_type and metric_name: config.hpp, beside the enum.
bool is_quasi(Metric m);           // qspherical, qkerr_schild: log r and quasi theta
bool is_kerr_schild_type(Metric m);  // the GR metrics: kerr_schild, qkerr_schild, kerr_schild_0

// Theta(eta) and its derivative, for h in [-1/2, 1].
double quasi_theta(double eta, double h);
double quasi_dtheta_deta(double eta, double h);
// The inverse of Theta on [0, pi] (theta is clamped to [0, pi]). Within ~1e-14 relative of
// the exact eta for every theta, the flat points at h = 1 and h = -1/2 included (at most 5
// iterations on a 200001-point sweep of [0, pi]): the equatorial band
// |theta - pi/2| <= pi/4 is solved on the odd cubic in d (no cancellation, Cardano start for
// h > 0), the polar caps on Theta itself (relative accuracy as theta -> 0), by Newton that falls
// back on bisection, so it can neither diverge nor leave [0, pi].
double quasi_eta(double theta, double h);

// Outer horizon of a Kerr black hole of unit mass: 1 + sqrt(1 - a^2), |a| <= 1.
double kerr_horizon_radius(double a);

enum class AxisMap { uniform, log_radius, quasi_theta };

struct MetricGeometry {
  Metric metric = Metric::minkowski;
  int dim = 0;
  std::array<double, 3> cells{1.0, 1.0, 1.0};  // N_i (1 for absent axes)
  std::array<double, 3> lo{0.0, 0.0, 0.0};     // physical extent per axis
  std::array<double, 3> hi{0.0, 0.0, 0.0};
  std::array<AxisMap, 3> map{AxisMap::uniform, AxisMap::uniform, AxisMap::uniform};
  double r0 = 0.0;  // quasi: r = r0 + exp(chi)
  double h = 0.0;   // quasi: theta squeeze towards the equator (h > 0) or poles (h < 0)
  double a = 0.0;   // Kerr spin (kerr_schild, qkerr_schild)
  std::array<double, 3> u_lo{0.0, 0.0, 0.0};  // range of the uniform variable per axis:
  std::array<double, 3> u_hi{0.0, 0.0, 0.0};  // X, chi or eta (equal to lo/hi when uniform)
};

struct MetricBuild {
  MetricGeometry geometry;
  std::optional<Diagnostic> error;  // set when the grid cannot be mapped; names the key
};

// Validates and resolves the grid. Spherical-type grids may leave theta (and phi) out of
// `extent`: they default to [0, pi] (and [0, 2 pi]). Theta bounds within 1e-9 of 0 or pi are
// snapped onto them so a rounded "3.14159265359" still means the pole.
MetricBuild make_metric_geometry(const GridConfig& grid);

// Per-axis maps (axis 0..dim-1) and the whole point (entries beyond dim pass through).
// code_from_physical returns -infinity for r <= r0 on a log-radius axis (outside the grid).
double physical_from_code(const MetricGeometry& g, int axis, double x);
double code_from_physical(const MetricGeometry& g, int axis, double X);
Vec3 physical_from_code(const MetricGeometry& g, const Vec3& x);
Vec3 code_from_physical(const MetricGeometry& g, const Vec3& X);

// Horizon radius of the grid's black hole: 1 + sqrt(1 - a^2) for kerr_schild and
// qkerr_schild; 0 for every other metric (kerr_schild_0 has zero mass, hence no horizon).
double horizon_radius(const MetricGeometry& g);

}  // namespace helio
