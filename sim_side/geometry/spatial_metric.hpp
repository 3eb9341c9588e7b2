#pragma once
// The spatial part of each metric in physical coordinates, and the map from contravariant
// vector components to an orthonormal (physical) triad: what a renderer needs to turn a
// simulation's coordinate-basis vectors into lengths it can take the magnitude of.
//
// Kerr-Schild (unit mass, spin a; coordinates r, theta, phi), 3+1 form:
//   Sigma = r^2 + a^2 cos^2 theta,   z = 2 r / Sigma
//   h_rr = 1 + z                      h_rphi = -a (1 + z) sin^2 theta
//   h_thth = Sigma                    h_phph = (Sigma + a^2 (1 + z) sin^2 theta) sin^2 theta
//   lapse alpha = 1 / sqrt(1 + z),    shift beta^r = z / (1 + z)   (beta^theta = beta^phi = 0)
// (S. S. Komissarov 2004, MNRAS 350, 427, sec. 2; J. C. McKinney & C. F. Gammie 2004, ApJ 611,
// 977, appendix). h_phph equals the Boyer-Lindquist g_phph = A sin^2 theta / Sigma with
// A = (r^2 + a^2)^2 - a^2 Delta sin^2 theta, and det h = Sigma^2 (1 + z) sin^2 theta
// (sqrt(-g) = Sigma sin theta = alpha sqrt(det h)); a = 0 is Schwarzschild in KS form,
// h_rr = 1 + 2/r. kerr_schild_0 (zero mass) and the SR spherical metrics are flat space:
// h = diag(1, r^2, r^2 sin^2 theta), alpha = 1. Minkowski is the identity in (x, y, z).
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio {

// Spatial metric components in (r, theta, phi); for minkowski the same fields hold the
// (x, y, z) diagonal. h_rtheta = h_thetaphi = 0 for every metric here.
struct SpatialMetric {
  double rr = 1.0, thth = 1.0, phph = 1.0;
  double rph = 0.0;
  double alpha = 1.0;   // lapse
  double beta_r = 0.0;  // contravariant radial shift
};

SpatialMetric kerr_schild_spatial_metric(double r, double theta, double a);
SpatialMetric flat_spherical_spatial_metric(double r, double theta);

// The metric of `g` at a physical point (r, theta[, phi]) or (x, y[, z]). For a 1D spherical
// grid theta is taken as pi/2.
SpatialMetric spatial_metric(const MetricGeometry& g, const Vec3& physical);

// Components of the contravariant v = (v^r, v^theta, v^phi) in the orthonormal triad
// e_(theta) = d_theta / sqrt(h_thth), e_(phi) = d_phi / sqrt(h_phph), and e_(r) the unit
// vector orthogonal to both (it completes the triad when h_rphi != 0):
//   v^(r) = sqrt(h_rr - h_rphi^2 / h_phph) v^r,  v^(theta) = sqrt(h_thth) v^theta,
//   v^(phi) = (h_rphi v^r + h_phph v^phi) / sqrt(h_phph)   (= v_phi / sqrt(h_phph)),
// so |v^(.)|^2 = h_ij v^i v^j and inner products are preserved. On the axis (h_phph = 0)
// phi is degenerate: v^(phi) = 0 and v^(r) = sqrt(h_rr) v^r.
Vec3 orthonormal_from_contravariant(const SpatialMetric& h, const Vec3& v);

}  // namespace helio
