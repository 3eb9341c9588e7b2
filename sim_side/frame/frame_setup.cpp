#include "sim_side/frame/frame_setup.hpp"

#include <string>
#include <utility>

#include "sim_side/geometry/camera.hpp"
#include "sim_side/geometry/dome_camera.hpp"
#include "sim_side/geometry/region.hpp"

namespace helio {

FrameKind frame_kind(const Config& config) {
  const RenderConfig& r = config.render;
  FrameKind k;
  const ModeChoice choice = choose_render_mode(config.simulation.grid);
  k.mode = choice.mode;
  if (k.mode == RenderMode::none) {
    k.inactive = choice.reason;
    return k;
  }
  k.dome = k.mode == RenderMode::volume ? r.camera.mode == CameraMode::dome : r.dome.enable;
  // Only the 3D dome needs depth: a 2D dome master's tiles are disjoint like any slice's.
  k.composite = k.mode == RenderMode::volume && k.dome ? proto::CompositeMode::abuffer : proto::CompositeMode::ordered;
  k.axes = r.axes && !k.dome;
  k.colorbar_outside = r.colorbar_outside && !k.dome;
  return k;
}

Config with_fitted_frame(Config config, std::string* note) {
  RenderConfig& r = config.render;
  if (!r.fit_frame || r.dome.enable) return config;
  const RenderMode mode = choose_render_mode(config.simulation.grid).mode;
  if (mode != RenderMode::flat_slice && mode != RenderMode::meridional_slice) return config;
  const MetricBuild mb = make_metric_geometry(config.simulation.grid);
  if (mb.error) return config;
  const RegionResult region = resolve_region(r.extent, domain_box(mb.geometry), mb.geometry.dim);
  if (region.error) return config;
  const std::array<int, 2> wh = fit_frame_to(data_window(mode, region.box, r.mirror), r.width, r.height);
  if (note && (wh[0] != r.width || wh[1] != r.height))
    *note = "render.fit_frame: frames are " + std::to_string(wh[0]) + " x " + std::to_string(wh[1]) +
            " pixels, the aspect of what the slice draws (render.width x height = " + std::to_string(r.width) +
            " x " + std::to_string(r.height) + " bound it)";
  r.width = wh[0];
  r.height = wh[1];
  return config;
}

FrameSetupResult resolve_frame_setup(const Config& config, double time) {
  const RenderConfig& r = config.render;
  FrameSetupResult out;
  FrameSetup& f = out.setup;
  f.kind = frame_kind(config);
  f.time = time;
  if (f.kind.mode == RenderMode::none) return out;
  const MetricBuild mb = make_metric_geometry(config.simulation.grid);
  if (mb.error) {
    out.error = mb.error;
    return out;
  }
  f.geometry = mb.geometry;
  const int dim = f.geometry.dim;
  f.domain = domain_box(f.geometry);
  RegionResult region = resolve_region(r.extent, f.domain, dim);
  f.warnings = std::move(region.warnings);
  if (region.error) {
    out.error = region.error;
    return out;
  }
  f.region = region.box;
  const PanResult pan = moving_view_offset(r.moving_view, dim, time);
  if (pan.error) {
    out.error = pan.error;
    return out;
  }
  f.pan = pan.offset;

  if (f.kind.mode != RenderMode::volume) {
    SliceViewResult v = make_slice_view(r, f.geometry, f.region, f.pan);
    for (Diagnostic& d : v.warnings) f.warnings.push_back(std::move(d));
    if (v.error) out.error = v.error;
    else f.slice = v.view;
    return out;
  }
  // A camera is built from the unmoved region (or the domain, for the dome), then moved.
  const Box moved = box_shifted(f.region, f.pan);
  if (f.kind.dome) {
    const DomeCameraBuild cam = make_dome_camera(r.camera, f.domain, r.width, r.height, f.pan);
    if (cam.error) {
      out.error = cam.error;
      return out;
    }
    const DomeView view = make_dome_view(r, cam.camera, moved, f.domain);
    if (auto e = dome_view_error(view, f.geometry)) out.error = std::move(e);
    else f.dome = view;
    return out;
  }
  const CameraBuild cam = make_camera(r.camera, f.region, r.width, r.height, f.pan);
  if (cam.error) {
    out.error = cam.error;
    return out;
  }
  const VolumeView view = make_volume_view(r, cam.camera, moved, f.domain);
  if (auto e = volume_view_error(view, f.geometry)) out.error = std::move(e);
  else f.volume = view;
  return out;
}

}  // namespace helio
