#include "sim_side/frame_overlay.hpp"

#include "sim_side/colorbar.hpp"
#include "sim_side/colormap.hpp"
#include "sim_side/time_label.hpp"
#include "sim_side/transfer_function.hpp"

namespace helio {

CanvasLayout frame_canvas_layout(const RenderConfig& r) {
  const bool dome = r.dome.enable || r.camera.mode == CameraMode::dome;
  CanvasOptions co;
  co.colorbar = r.colorbar;
  co.colorbar_outside = r.colorbar_outside && !dome;
  co.background = r.background;
  return layout_canvas(r.width, r.height, co);
}

FrameOverlayBuild build_frame_overlay(const RenderConfig& r, const CanvasLayout& layout, const SceneConfig& scene,
                                      double time) {
  FrameOverlayBuild out;
  if (layout.colorbar) {
    ColorbarSpec spec;
    if (const Colormap* map = find_colormap(scene.colormap)) {
      for (const Rgba& e : build_slice_lut(*map, r.n_lut)) spec.lut.push_back({e.r, e.g, e.b, 1.0f});
    }
    spec.min = scene.min;
    spec.max = scene.max;
    spec.log = scene.log;
    spec.ticks = scene.colorbar_ticks;
    spec.label = scene.label;
    out.warning = append_colorbar(out.list, layout, spec);
  }
  if (r.time_label) append_time_label(out.list, layout, time);
  return out;
}

}  // namespace helio
