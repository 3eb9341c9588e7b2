#include "sim_side/fieldlines/fieldline_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "sim_side/fieldlines/line_fields.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/fieldlines/slice_lines.hpp"

namespace helio {

double camera_pixel_world(const Camera& cam, const Box& region) {
  if (cam.mode == CameraMode::perspective) {
    const double dist = std::max(norm(box_center(region) - cam.eye), 1e-12 * box_diagonal(region));
    return 2.0 * cam.tan_half_fov * dist / cam.height;
  }
  return cam.ortho_height / cam.height;
}

double dome_pixel_world(const DomeCamera& cam, const Box& region) {
  const double reach = cam.clip_radius > 0.0 ? cam.clip_radius : 0.5 * box_diagonal(region);
  const double dist = std::max(norm(box_center(region) - cam.eye), 0.5 * reach);
  return 2.0 * cam.half_fov / cam.width * dist;
}

SeedLattice volume_seed_lattice(const Box& region, double pixel_world, const FieldLinesConfig& config) {
  const double spacing = config.seed_px * pixel_world;
  return make_seed_lattice(region.lo, region.hi, 3, spacing, config.seed_max);
}

SeedLattice meridional_seed_lattice(const SliceView& view, const FieldLinesConfig& config) {
  Window w = view.window;
  if (view.kind == SliceKind::meridional_dome) w = {{-view.rim_radius, -view.rim_radius}, {view.rim_radius, view.rim_radius}};
  const Vec3 lo{std::max(0.0, w.lo[0]), w.lo[1], 0.0}, hi{std::max(0.0, w.hi[0]), w.hi[1], 0.0};
  const double spacing = config.seed_px * slice_pixel_world(view);
  return make_seed_lattice(lo, hi, 2, spacing, config.seed_max);
}

bool in_meridional_region(const Vec3& p, const Box& region) {
  const double r = std::hypot(p[0], p[1]), th = std::atan2(p[0], p[1]);
  return r >= region.lo[0] && r <= region.hi[0] && th >= region.lo[1] && th <= region.hi[1];
}

FrameLines trace_volume_lines(const CoarseField& field, const MetricGeometry& grid, const Box& region,
                              double pixel_world, const FieldLinesConfig& config) {
  FrameLines out;
  const CartesianLineField lf(field, grid, config.step_frac);
  out.lattice = volume_seed_lattice(region, pixel_world, config);
  TraceLimits lim;
  lim.max_steps = config.max_steps;
  lim.max_length = config.max_length * box_diagonal(domain_box(grid));
  lim.null_level = kNullFraction * field.max_magnitude;
  out.set = trace_lines(lf, out.lattice, lim, kMaxLinePoints);
  return out;
}

FrameLines trace_meridional_lines(const CoarseField& field, const MetricGeometry& grid, const SliceView& view,
                                  const Box& region, const FieldLinesConfig& config) {
  FrameLines out;
  const MeridionalLineField lf(field, grid, config.step_frac);
  out.lattice = meridional_seed_lattice(view, config);
  const Window wedge = wedge_bounding_box(std::max(0.0, grid.lo[0]), grid.hi[0], grid.lo[1], grid.hi[1], false);
  TraceLimits lim;
  lim.max_steps = config.max_steps;
  lim.max_length = config.max_length * std::hypot(wedge.hi[0] - wedge.lo[0], wedge.hi[1] - wedge.lo[1]);
  lim.null_level = kNullFraction * field.max_magnitude;
  auto accept = [&](const Vec3& p) { return lf.inside(p) && in_meridional_region(p, region); };
  out.set = trace_lines(lf, out.lattice, lim, kMaxLinePoints, accept);
  return out;
}

std::pair<double, double> line_color_range(const FieldLinesConfig& config, const LineSet& set) {
  double lo = config.min, hi = config.max;
  if (!(lo < hi)) {
    lo = set.strength_min;
    hi = set.strength_max;
    if (config.log) lo = std::max(lo, hi * 1e-6);
  }
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    // One strength everywhere (a uniform field) or no lines: a range around it.
    const double c = std::isfinite(hi) ? hi : 0.0;
    lo = config.log ? (c > 0.0 ? c / 2.0 : 0.5) : c - 0.5 * std::max(std::abs(c), 1.0);
    hi = config.log ? (c > 0.0 ? c * 2.0 : 1.0) : c + 0.5 * std::max(std::abs(c), 1.0);
  }
  return {lo, hi};
}

}  // namespace helio
