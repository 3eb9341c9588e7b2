#include "sim_side/overlay/frame_overlay.hpp"

#include "sim_side/overlay/annotation_style.hpp"
#include "sim_side/overlay/colorbar.hpp"
#include "sim_side/overlay/frame_axes.hpp"
#include "sim_side/overlay/time_label.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

CanvasLayout frame_canvas_layout(const Config& config) {
  const RenderConfig& r = config.render;
  const FrameKind kind = frame_kind(config);
  CanvasOptions co;
  co.colorbar = r.colorbar;
  co.colorbar_outside = kind.colorbar_outside;
  co.colorbar_in_corner = kind.dome;  // a dome master's corners carry no data
  co.background = r.background;
  const AxesMargins m = frame_axes_margins(kind, r, annotation_style(r.height, r.background));
  co.margin_left = m.left;
  co.margin_right = m.right;
  co.margin_top = m.top;
  co.margin_bottom = m.bottom;
  return layout_canvas(r.width, r.height, co);
}

std::vector<proto::Rgba> colorbar_colors(const SceneConfig& scene, int n_lut) {
  std::vector<proto::Rgba> out;
  if (const Colormap* map = find_colormap(scene.colormap))
    for (const Rgba& e : build_slice_lut(*map, n_lut)) out.push_back({e.r, e.g, e.b, 1.0f});
  return out;
}

FrameOverlayBuild build_frame_overlay(const FrameSetup& frame, const RenderConfig& r, const CanvasLayout& layout,
                                      const SceneConfig& scene, std::span<const proto::Rgba> colorbar) {
  FrameOverlayBuild out;
  append_frame_axes(out.list, layout, frame, r);
  if (layout.colorbar) {
    ColorbarSpec spec;
    spec.lut.assign(colorbar.begin(), colorbar.end());
    spec.min = scene.min;
    spec.max = scene.max;
    spec.log = scene.log;
    spec.ticks = scene.colorbar_ticks;
    spec.nice_ticks = r.colorbar_nice_ticks;
    spec.label = scene.label;
    out.warning = append_colorbar(out.list, layout, spec);
  }
  if (r.time_label) append_time_label(out.list, layout, frame.time);
  return out;
}

}  // namespace helio
