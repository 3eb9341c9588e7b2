#include "sim_side/frame_axes.hpp"

#include "sim_side/axes_3d.hpp"
#include "sim_side/axes_cartesian.hpp"
#include "sim_side/axes_polar.hpp"
#include "sim_side/camera.hpp"
#include "sim_side/metric.hpp"
#include "sim_side/region.hpp"
#include "sim_side/render_mode.hpp"
#include "sim_side/slice_view.hpp"

namespace helio {
namespace {

bool is_dome(const RenderConfig& r, RenderMode mode) {
  return mode == RenderMode::volume ? r.camera.mode == CameraMode::dome : r.dome.enable;
}

AxesSpec spec_of(const RenderConfig& r) {
  AxesSpec s;
  s.names = r.axis_labels;
  s.target_ticks = r.axis_ticks;
  return s;
}

std::string why(const Diagnostic& d) { return "axes not drawn: " + d.key + ": " + d.message; }

}  // namespace

AxesMargins frame_axes_margins(const Config& config, const AnnotationStyle& style) {
  const RenderConfig& r = config.render;
  const RenderMode mode = choose_render_mode(config.simulation.grid).mode;
  if (!r.axes || is_dome(r, mode)) return {};
  if (mode == RenderMode::flat_slice) return cartesian_axes_margins(style);
  if (mode == RenderMode::meridional_slice) return polar_axes_margins(style, r.mirror);
  if (mode == RenderMode::volume) return volume_axes_margins(style);
  return {};
}

std::string append_frame_axes(proto::DisplayList& out, const CanvasLayout& layout, const Config& config,
                              double time) {
  const RenderConfig& r = config.render;
  const RenderMode mode = choose_render_mode(config.simulation.grid).mode;
  if (!r.axes || mode == RenderMode::none || is_dome(r, mode)) return "";
  const MetricBuild mb = make_metric_geometry(config.simulation.grid);
  if (mb.error) return why(*mb.error);
  const AxesSpec spec = spec_of(r);

  if (mode == RenderMode::volume) {
    const Box domain = domain_box(mb.geometry);
    const RegionResult region = resolve_region(r.extent, domain, 3);
    if (region.error) return why(*region.error);
    const PanResult pan = moving_view_offset(r.moving_view, 3, time);
    if (pan.error) return why(*pan.error);
    const CameraBuild cam = make_camera(r.camera, region.box, r.width, r.height, pan.offset);
    if (cam.error) return why(*cam.error);
    append_3d_axes(out, layout, cam.camera, box_shifted(region.box, pan.offset), spec);
    return "";
  }

  const SliceViewResult v = resolve_slice_view(r, mb.geometry, time);
  if (v.error) return why(*v.error);
  if (mode == RenderMode::flat_slice) {
    append_cartesian_axes(out, layout, v.view.window, spec);
    return "";
  }
  const RegionResult region = resolve_region(r.extent, domain_box(mb.geometry), 2);
  if (region.error) return why(*region.error);
  const PanResult pan = moving_view_offset(r.moving_view, 2, time);
  if (pan.error) return why(*pan.error);
  PolarFrame f;
  f.window = v.view.window;
  f.r_lo = region.box.lo[0];
  f.r_hi = region.box.hi[0];
  f.theta_lo = region.box.lo[1];
  f.theta_hi = region.box.hi[1];
  f.mirror = r.mirror;
  f.centre = {pan.offset[0], pan.offset[1]};
  append_polar_axes(out, layout, f, spec);
  return "";
}

}  // namespace helio
