#include "sim_side/geometry/volume_view.hpp"

#include <algorithm>
#include <string>

#include "proto/tile.hpp"
#include "sim_side/geometry/early_termination.hpp"
#include "sim_side/geometry/lattice_limit.hpp"

namespace helio {

VolumeView make_volume_view(const RenderConfig& render, const Camera& camera, const Box& region,
                            const Box& domain) {
  VolumeView v;
  v.camera = camera;
  v.region = region;
  v.domain = domain;
  v.samples = render.volume.samples;
  v.step_size = render.volume.step_size;
  v.early_term_alpha = early_term_threshold(render.volume.early_term_alpha);
  v.preintegrate = render.volume.preintegrate;
  v.shading = render.volume.shading && !v.preintegrate;
  v.ambient = render.volume.ambient;
  v.diffuse = render.volume.diffuse;
  v.specular = render.volume.specular;
  v.shininess = render.volume.shininess;
  v.spine = render.axes;
  v.spine_width = render.spine_width;
  v.background = render.background;
  return v;
}

double volume_step(const VolumeView& view) {
  if (view.step_size > 0.0) return view.step_size;
  if (view.samples <= 0) return 0.0;
  return box_diagonal(view.region) / view.samples;
}

std::optional<Diagnostic> volume_view_error(const VolumeView& view, const MetricGeometry& grid) {
  const Camera& cam = view.camera;
  if (grid.dim != 3 || grid.metric != Metric::minkowski)
    return error_at("grid.metric", "volume rendering needs a 3D minkowski grid, got " + std::to_string(grid.dim) +
                                       "D " + metric_name(grid.metric));
  if (cam.mode != CameraMode::orthographic && cam.mode != CameraMode::perspective)
    return error_at("render.camera.mode", "the ray-march takes an orthographic or perspective camera");
  if (cam.width <= 0 || cam.height <= 0 || cam.width > static_cast<int>(proto::kMaxCanvasSide) ||
      cam.height > static_cast<int>(proto::kMaxCanvasSide))
    return error_at("render.width/height", "image size out of range");
  for (int a = 0; a < 3; ++a)
    if (!(view.region.hi[a] > view.region.lo[a]))
      return error_at("render.extent.x" + std::to_string(a + 1), "the region is empty");
  // The farthest lattice index any ray can reach inside the region must stay exact in float.
  double t_max = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{(c & 1) ? view.region.hi[0] : view.region.lo[0], (c & 2) ? view.region.hi[1] : view.region.lo[1],
                 (c & 4) ? view.region.hi[2] : view.region.lo[2]};
    const Vec3 d = p - cam.eye;
    t_max = std::max(t_max, cam.mode == CameraMode::perspective ? norm(d) : dot(d, cam.forward));
  }
  return lattice_error(volume_step(view), t_max, view.step_size, "from the eye at this camera distance");
}

std::array<float, 3> spine_colour(const std::array<double, 3>& bg) {
  const double luminance = 0.2126 * bg[0] + 0.7152 * bg[1] + 0.0722 * bg[2];
  const float c = luminance < 0.5 ? 1.0f : 0.0f;
  return {c, c, c};
}

}  // namespace helio
