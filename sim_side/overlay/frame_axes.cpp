#include "sim_side/overlay/frame_axes.hpp"

#include "sim_side/overlay/axes_3d.hpp"
#include "sim_side/overlay/axes_cartesian.hpp"
#include "sim_side/overlay/axes_polar.hpp"

namespace helio {
namespace {

AxesSpec spec_of(const RenderConfig& r) {
  AxesSpec s;
  s.names = r.axis_labels;
  s.target_ticks = r.axis_ticks;
  return s;
}

}  // namespace

AxesMargins frame_axes_margins(const FrameKind& kind, const RenderConfig& r, const AnnotationStyle& style) {
  if (!kind.axes) return {};
  if (kind.mode == RenderMode::flat_slice) return cartesian_axes_margins(style);
  if (kind.mode == RenderMode::meridional_slice) return polar_axes_margins(style, r.mirror);
  if (kind.mode == RenderMode::volume) return volume_axes_margins(style);
  return {};
}

void append_frame_axes(proto::DisplayList& out, const CanvasLayout& layout, const FrameSetup& frame,
                       const RenderConfig& r) {
  if (!frame.kind.axes) return;
  const AxesSpec spec = spec_of(r);
  if (frame.volume) return append_3d_axes(out, layout, frame.volume->camera, frame.volume->region, spec);
  if (!frame.slice) return;
  if (frame.kind.mode == RenderMode::flat_slice) return append_cartesian_axes(out, layout, frame.slice->window, spec);
  PolarFrame f;
  f.window = frame.slice->window;
  f.r_lo = frame.region.lo[0];
  f.r_hi = frame.region.hi[0];
  f.theta_lo = frame.region.lo[1];
  f.theta_hi = frame.region.hi[1];
  f.mirror = r.mirror;
  f.centre = {frame.pan[0], frame.pan[1]};
  append_polar_axes(out, layout, f, spec);
}

}  // namespace helio
