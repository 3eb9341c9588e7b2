#include "sim_side/geometry/dome_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "proto/tile.hpp"
#include "sim_side/geometry/early_termination.hpp"
#include "sim_side/geometry/lattice_limit.hpp"

namespace helio {
std::int64_t clip_steps(const DomeView& view, double ds) {
  const double r = view.camera.clip_radius;
  if (!(r > 0.0)) return std::numeric_limits<std::int32_t>::max();
  if (!(view.step_size > 0.0)) return view.samples;
  // First k with k * ds >= r, decided by the product itself.
  auto k = static_cast<std::int64_t>(std::ceil(r / ds));
  while (k > 0 && static_cast<double>(k - 1) * ds >= r) --k;
  while (static_cast<double>(k) * ds < r) ++k;
  return k;
}

DomeView make_dome_view(const RenderConfig& render, const DomeCamera& camera, const Box& region, const Box& domain) {
  DomeView v;
  v.camera = camera;
  v.region = region;
  v.domain = domain;
  v.samples = render.volume.samples;
  v.step_size = render.volume.step_size;
  v.early_term_alpha = early_term_threshold(render.volume.early_term_alpha);
  v.preintegrate = render.volume.preintegrate;
  return v;
}

double dome_step(const DomeView& view) {
  if (view.step_size > 0.0) return view.step_size;
  if (view.samples <= 0) return 0.0;
  const double across = view.camera.clip_radius > 0.0 ? view.camera.clip_radius : box_diagonal(view.region);
  return across / view.samples;
}

std::optional<Diagnostic> dome_view_error(const DomeView& view, const MetricGeometry& grid) {
  const DomeCamera& cam = view.camera;
  if (grid.dim != 3 || grid.metric != Metric::minkowski)
    return error_at("grid.metric", "the dome needs a 3D minkowski grid, got " + std::to_string(grid.dim) + "D " +
                                       metric_name(grid.metric));
  if (cam.width <= 0 || cam.width != cam.height || cam.width > static_cast<int>(proto::kMaxCanvasSide))
    return error_at("render.width/height", "the dome needs a square image of at most 65536 pixels a side");
  for (int a = 0; a < 3; ++a)
    if (!(view.region.hi[a] > view.region.lo[a]))
      return error_at("render.extent.x" + std::to_string(a + 1), "the region is empty");
  const double far = farthest_corner(view.region, cam.eye);
  const double reach = cam.clip_radius > 0.0 ? std::min(cam.clip_radius, far) : far;
  return lattice_error(dome_step(view), reach, view.step_size, "along a ray");
}

}  // namespace helio
