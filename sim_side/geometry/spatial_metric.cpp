#include "sim_side/geometry/spatial_metric.hpp"

#include <cmath>

namespace helio {

SpatialMetric kerr_schild_spatial_metric(double r, double theta, double a) {
  const double s = std::sin(theta), c = std::cos(theta);
  const double sigma = r * r + a * a * c * c;
  const double z = 2.0 * r / sigma;
  SpatialMetric m;
  m.rr = 1.0 + z;
  m.rph = -a * (1.0 + z) * s * s;
  m.thth = sigma;
  m.phph = (sigma + a * a * (1.0 + z) * s * s) * s * s;
  m.alpha = 1.0 / std::sqrt(1.0 + z);
  m.beta_r = z / (1.0 + z);
  return m;
}

SpatialMetric flat_spherical_spatial_metric(double r, double theta) {
  const double s = std::sin(theta);
  SpatialMetric m;
  m.rr = 1.0;
  m.thth = r * r;
  m.phph = r * r * s * s;
  return m;
}

SpatialMetric spatial_metric(const MetricGeometry& g, const Vec3& physical) {
  const double r = physical[0];
  const double theta = g.dim >= 2 ? physical[1] : 1.5707963267948966;
  switch (g.metric) {
    case Metric::minkowski: return SpatialMetric{};
    case Metric::spherical:
    case Metric::qspherical:
    case Metric::kerr_schild_0: return flat_spherical_spatial_metric(r, theta);
    case Metric::kerr_schild:
    case Metric::qkerr_schild: return kerr_schild_spatial_metric(r, theta, g.a);
  }
  return SpatialMetric{};
}

Vec3 orthonormal_from_contravariant(const SpatialMetric& h, const Vec3& v) {
  if (!(h.phph > 0.0)) return {std::sqrt(h.rr) * v[0], std::sqrt(h.thth) * v[1], 0.0};
  const double sph = std::sqrt(h.phph);
  return {std::sqrt(h.rr - h.rph * h.rph / h.phph) * v[0], std::sqrt(h.thth) * v[1],
          (h.rph * v[0] + h.phph * v[2]) / sph};
}

}  // namespace helio
