#include "sim_side/fieldlines/slice_lines.hpp"

#include <algorithm>
#include <cmath>

namespace helio {

std::array<double, 2> meridional_pixel(const SliceView& v, double X, double Z) {
  if (v.kind == SliceKind::meridional_dome) {
    // (X, Z) = rim (u, v), u = 2 a / width, v = -2 b / height (slice_view.hpp).
    return {X * v.width / (2.0 * v.rim_radius) + 0.5 * v.width, -Z * v.height / (2.0 * v.rim_radius) + 0.5 * v.height};
  }
  const Window& w = v.window;
  const double mid0 = 0.5 * (w.lo[0] + w.hi[0]), mid1 = 0.5 * (w.lo[1] + w.hi[1]);
  const double step0 = (w.hi[0] - w.lo[0]) / v.width, step1 = (w.hi[1] - w.lo[1]) / v.height;
  return {(X - mid0) / step0 + 0.5 * v.width, -(Z - mid1) / step1 + 0.5 * v.height};
}

std::vector<LineSegment> meridional_pixel_segments(std::span<const FieldLine> lines, const SliceView& view) {
  const bool mirror = view.mirror || view.kind == SliceKind::meridional_dome;
  std::vector<LineSegment> out;
  for (int side = 0; side < (mirror ? 2 : 1); ++side) {
    const double sx = side == 0 ? 1.0 : -1.0;
    auto map = [&](const Vec3& p) {
      const auto q = meridional_pixel(view, sx * p[0], p[1]);
      return Vec3{q[0], q[1], 0.0};
    };
    const auto s = line_segments(lines, map);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

double slice_pixel_world(const SliceView& v) {
  switch (v.kind) {
    case SliceKind::flat:
    case SliceKind::meridional:
      return std::max((v.window.hi[0] - v.window.lo[0]) / v.width, (v.window.hi[1] - v.window.lo[1]) / v.height);
    case SliceKind::meridional_dome: return 2.0 * v.rim_radius / std::min(v.width, v.height);
    case SliceKind::flat_dome: return 2.0 * v.dome_radius / std::min(v.width, v.height);
  }
  return 1.0;
}

}  // namespace helio
