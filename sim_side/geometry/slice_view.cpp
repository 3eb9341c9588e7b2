#include "sim_side/geometry/slice_view.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sim_side/geometry/render_mode.hpp"

namespace helio {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

double dome_profile(DomeProjection projection, double psi) {
  switch (projection) {
    case DomeProjection::equidistant: return psi;
    case DomeProjection::gnomonic: return std::tan(psi);
    case DomeProjection::stereographic: return std::tan(0.5 * psi);
    case DomeProjection::orthographic: return std::sin(psi);
  }
  return psi;
}

SliceViewResult resolve_slice_view(const RenderConfig& render, const MetricGeometry& grid, double time) {
  SliceViewResult out;
  RegionResult region = resolve_region(render.extent, domain_box(grid), grid.dim);
  if (region.error) {
    out.error = region.error;
    out.warnings = std::move(region.warnings);
    return out;
  }
  const PanResult pan = moving_view_offset(render.moving_view, grid.dim, time);
  if (pan.error) {
    out.error = pan.error;
    out.warnings = std::move(region.warnings);
    return out;
  }
  out = make_slice_view(render, grid, region.box, pan.offset);
  out.warnings.insert(out.warnings.begin(), region.warnings.begin(), region.warnings.end());
  return out;
}

SliceViewResult make_slice_view(const RenderConfig& render, const MetricGeometry& grid, const Box& region,
                                const Vec3& pan) {
  SliceViewResult out;
  SliceView& v = out.view;
  const RenderMode mode = choose_render_mode(grid.dim, grid.metric).mode;
  if (mode != RenderMode::flat_slice && mode != RenderMode::meridional_slice) {
    out.error = make_diagnostic(Severity::error, "grid.resolution",
                          std::string("a 2D slice needs a 2D grid; this one is a ") + std::to_string(grid.dim) +
                              "D " + metric_name(grid.metric) + " grid");
    return out;
  }
  if (render.width <= 0 || render.height <= 0) {
    out.error = make_diagnostic(Severity::error, "render.width",
                          "frame of " + std::to_string(render.width) + " x " + std::to_string(render.height) +
                              " pixels (render.width x render.height) has no area");
    return out;
  }
  v.width = render.width;
  v.height = render.height;
  v.mirror = render.mirror;
  const Box domain = domain_box(grid);

  const bool meridional = mode == RenderMode::meridional_slice;
  if (!render.dome.enable) {
    v.kind = meridional ? SliceKind::meridional : SliceKind::flat;
    v.window = slice_window(mode, region, render.mirror, pan, render.width, render.height);
    return out;
  }

  const DomeConfig& dome = render.dome;
  if (render.width != render.height) {
    out.error = make_diagnostic(Severity::error, "render.dome.enable",
                          "the dome needs a square frame, but render.width = " + std::to_string(render.width) +
                              " and render.height = " + std::to_string(render.height) +
                              " differ (set render.resolution, or width equal to height)");
    return out;
  }
  if (meridional) {
    v.kind = SliceKind::meridional_dome;
    v.mirror = true;
    v.rim_radius = region.hi[0];
    if (!render.mirror)
      out.warnings.push_back(make_diagnostic(Severity::warning, "render.mirror",
                                       "= false is ignored with render.dome.enable: the dome shows the full "
                                       "(mirrored) disk"));
    return out;
  }

  v.kind = SliceKind::flat_dome;
  v.projection = dome.projection;
  v.dome_fov = dome.fov;
  if (!(dome.fov > 0.0 && dome.fov <= 180.0)) {
    out.error = make_diagnostic(Severity::error, "render.dome.fov", "= " + num(dome.fov) + " must lie in (0, 180] degrees");
    return out;
  }
  if (dome.projection == DomeProjection::gnomonic && !(dome.fov < 180.0)) {
    out.error = make_diagnostic(Severity::error, "render.dome.fov",
                          "= " + num(dome.fov) +
                              " with projection = \"gnomonic\": the tangent plane reaches the rim only for a "
                              "field of view below 180 degrees");
    return out;
  }
  const double side = std::min(domain.hi[0] - domain.lo[0], domain.hi[1] - domain.lo[1]);
  v.dome_radius = dome.radius ? *dome.radius : 0.5 * side;
  if (!(v.dome_radius > 0.0) || !std::isfinite(v.dome_radius)) {
    out.error = make_diagnostic(Severity::error, "render.dome.radius", "= " + num(v.dome_radius) + " must be > 0");
    return out;
  }
  if (dome.center) {
    v.dome_center = *dome.center;
    if (!std::isfinite(v.dome_center[0]) || !std::isfinite(v.dome_center[1])) {
      out.error = make_diagnostic(Severity::error, "render.dome.center", "must be finite");
      return out;
    }
  } else {
    v.dome_center = {0.5 * (domain.lo[0] + domain.hi[0]), 0.5 * (domain.lo[1] + domain.hi[1])};
  }
  v.dome_center[0] += pan[0];
  v.dome_center[1] += pan[1];
  return out;
}

}  // namespace helio
