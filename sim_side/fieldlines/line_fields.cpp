#include "sim_side/fieldlines/line_fields.hpp"

#include <algorithm>
#include <cmath>

namespace helio {

CartesianLineField::CartesianLineField(const CoarseField& field, const MetricGeometry& grid, double step_frac)
    : field_(&field), grid_(grid) {
  double side = 1e300;
  for (int a = 0; a < grid.dim; ++a)
    side = std::min(side, field.grid.bin * (grid.hi[a] - grid.lo[a]) / grid.cells[a]);
  step_ = step_frac * side;
}

Vec3 CartesianLineField::code(const Vec3& p) const {
  Vec3 c{0.0, 0.0, 0.0};
  for (int a = 0; a < grid_.dim; ++a) c[a] = (p[a] - grid_.lo[a]) * (grid_.cells[a] / (grid_.hi[a] - grid_.lo[a]));
  return c;
}

bool CartesianLineField::inside(const Vec3& p) const {
  for (int a = 0; a < grid_.dim; ++a)
    if (!(p[a] >= grid_.lo[a] && p[a] <= grid_.hi[a])) return false;
  return true;
}

Vec3 CartesianLineField::value(const Vec3& p) const {
  Vec3 v = field_->sample(code(p));
  for (int a = grid_.dim; a < 3; ++a) v[a] = 0.0;  // 2D: the in-plane part only
  return v;
}

MeridionalLineField::MeridionalLineField(const CoarseField& field, const MetricGeometry& grid, double step_frac)
    : field_(&field), grid_(grid), step_frac_(step_frac) {}

Vec3 MeridionalLineField::code(const Vec3& p) const {
  const double r = std::hypot(p[0], p[1]);
  const double th = std::atan2(p[0], p[1]);
  return {code_from_physical(grid_, 0, r), code_from_physical(grid_, 1, th), 0.0};
}

bool MeridionalLineField::inside(const Vec3& p) const {
  if (!(p[0] >= 0.0) || !std::isfinite(p[1])) return false;
  const double r = std::hypot(p[0], p[1]);
  const double th = std::atan2(p[0], p[1]);
  return r >= grid_.lo[0] && r <= grid_.hi[0] && th >= grid_.lo[1] && th <= grid_.hi[1];
}

Vec3 MeridionalLineField::value(const Vec3& p) const {
  const double th = std::atan2(p[0], p[1]);
  const Vec3 b = field_->sample(code(p));
  const double s = std::sin(th), c = std::cos(th);
  return {b[0] * s + b[1] * c, b[0] * c - b[1] * s, 0.0};
}

double MeridionalLineField::step(const Vec3& p) const {
  const Vec3 c = code(p);
  const double half = 0.5 * field_->grid.bin;
  auto width = [&](int axis) {
    const double x = std::clamp(c[axis], 0.0, grid_.cells[axis]);
    const double a = std::max(0.0, x - half), b = std::min(grid_.cells[axis], x + half);
    return std::abs(physical_from_code(grid_, axis, b) - physical_from_code(grid_, axis, a));
  };
  const double dr = width(0);
  const double arc = std::max(std::hypot(p[0], p[1]), dr) * width(1);
  const double h = step_frac_ * std::min(dr, arc);
  return h > 0.0 && std::isfinite(h) ? h : step_frac_ * dr;
}

}  // namespace helio
