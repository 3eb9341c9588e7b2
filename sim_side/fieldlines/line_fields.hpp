#pragma once
// The coarse field seen as a LineField (fieldline_tracer.hpp), for the two traced modes.
//
// Cartesian (3D minkowski): points are world (x, y, z); the field is the coarse field's
// trilinear value; the domain is the grid's box; the step is step_frac times the smallest
// coarse-cell side.
//
// Meridional (2D spherical-type grids): points are (X, Z, 0) in the meridional half-plane
// X >= 0, r = sqrt(X^2 + Z^2), theta = atan2(X, Z). The domain is the grid's wedge (r and
// theta within the grid's extent). The field is the poloidal part of the coarse
// physical-basis (B_r, B_theta) rotated into the plane:
//   F_X = B_r sin(theta) + B_theta cos(theta),   F_Z = B_r cos(theta) - B_theta sin(theta).
// Components are orthonormal-basis values, as FieldSource delivers them; a GR source that
// holds contravariant B^i converts them first (orthonormal_from_contravariant in
// spatial_metric.hpp: B^(theta) = sqrt(h_thth) B^theta). The step is step_frac times the
// local coarse cell's smaller side (radial width, arc width r dtheta), so it follows a
// log-radius grid from the inner boundary out.
#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/geometry/metric.hpp"

namespace helio {

class CartesianLineField final : public LineField {
 public:
  CartesianLineField(const CoarseField& field, const MetricGeometry& grid, double step_frac);
  bool inside(const Vec3& p) const override;
  Vec3 value(const Vec3& p) const override;
  double step(const Vec3&) const override { return step_; }
  Vec3 code(const Vec3& p) const;

 private:
  const CoarseField* field_;
  MetricGeometry grid_;
  double step_ = 1.0;
};

class MeridionalLineField final : public LineField {
 public:
  MeridionalLineField(const CoarseField& field, const MetricGeometry& grid, double step_frac);
  bool inside(const Vec3& p) const override;
  Vec3 value(const Vec3& p) const override;
  double step(const Vec3& p) const override;
  Vec3 code(const Vec3& p) const;  // (c_r, c_theta, 0)

 private:
  const CoarseField* field_;
  MetricGeometry grid_;
  double step_frac_ = 0.5;
};

}  // namespace helio
