#include "sim_side/overlay/frame_overlay.hpp"

#include "sim_side/overlay/annotation_style.hpp"
#include "sim_side/overlay/colorbar.hpp"
#include "sim_side/overlay/frame_axes.hpp"
#include "sim_side/overlay/overlay_extent.hpp"
#include "sim_side/overlay/time_label.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

namespace {

// A fixed 3D view's axes, drawn on a canvas without margins: how far past each side of the
// region they reach (the box's projection often leaves them room inside it), so the canvas
// grows by that and no more. `fallback` where the frame cannot be resolved.
AxesMargins measured_volume_margins(const Config& config, CanvasOptions co, const AxesMargins& fallback) {
  const RenderConfig& r = config.render;
  co.margin_left = co.margin_right = co.margin_top = co.margin_bottom = 0;
  const CanvasLayout bare = layout_canvas(r.width, r.height, co);
  const FrameSetupResult frame = resolve_frame_setup(config, 0.0);
  if (frame.error) return fallback;
  proto::DisplayList axes;
  append_frame_axes(axes, bare, frame.setup, r);
  const BoxF e = overlay_extent(axes);
  if (!(e.x0 <= e.x1)) return {};
  const PixelRect& g = bare.region;
  const float pad = bare.style.gap_px;
  const auto need = [&](float beyond, int most) {
    return beyond > 0.0f ? std::min(most, static_cast<int>(std::ceil(beyond + pad))) : 0;
  };
  return {need(static_cast<float>(g.x) - e.x0, fallback.left), need(e.x1 - static_cast<float>(g.right()), fallback.right),
          need(static_cast<float>(g.y) - e.y0, fallback.top), need(e.y1 - static_cast<float>(g.bottom()), fallback.bottom)};
}

}  // namespace

CanvasLayout frame_canvas_layout(const Config& config) {
  const RenderConfig& r = config.render;
  const FrameKind kind = frame_kind(config);
  CanvasOptions co;
  co.colorbar = r.colorbar;
  co.colorbar_outside = kind.colorbar_outside;
  co.colorbar_in_corner = kind.dome;  // a dome master's corners carry no data
  co.background = r.background;
  AxesMargins m = frame_axes_margins(kind, r, annotation_style(r.height, r.background));
  // A moving view's axes move with it: they keep the margins that hold any frame's.
  if (kind.mode == RenderMode::volume && kind.axes && r.moving_view.velocity.empty())
    m = measured_volume_margins(config, co, m);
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

namespace {

ColorbarSpec colorbar_spec(const SceneConfig& scene, std::span<const proto::Rgba> colors, const RenderConfig& r) {
  ColorbarSpec spec;
  spec.lut.assign(colors.begin(), colors.end());
  spec.min = scene.min;
  spec.max = scene.max;
  spec.log = scene.log;
  spec.ticks = scene.colorbar_ticks;
  spec.nice_ticks = r.colorbar_nice_ticks;
  spec.label = scene.label;
  return spec;
}

// Part `part` of `parts` of the colorbar's column, top first, a gap of 2.5 tick fonts between
// the bars (room for the lower bar's top label and the upper's bottom one).
CanvasLayout colorbar_part(const CanvasLayout& layout, int part, int parts) {
  if (parts == 1) return layout;
  CanvasLayout l = layout;
  ColorbarPlacement& c = l.colorbar_place;
  const float gap = std::round(2.5f * layout.style.tick_font_px);
  const float each = std::floor((c.bar.y1 - c.bar.y0 - gap * (parts - 1)) / parts);
  const float pad_top = c.bar.y0 - c.block.y0, pad_bottom = c.block.y1 - c.bar.y1;
  c.bar.y0 = c.bar.y0 + part * (each + gap);
  c.bar.y1 = c.bar.y0 + each;
  c.block.y0 = c.bar.y0 - pad_top;
  c.block.y1 = c.bar.y1 + pad_bottom;
  c.title_room = std::min(c.title_room, each);
  return l;
}

}  // namespace

std::optional<LinesColorbar> lines_colorbar(const SceneConfig& scene, const FieldLinesConfig& config,
                                            double color_min, double color_max, int n_lut) {
  if (!scene.fieldlines || scene.request.quantity == Quantity::FieldLines || config.color) return std::nullopt;
  LinesColorbar out;
  out.scene = scene;
  out.scene.colormap = config.colormap;
  out.scene.min = color_min;
  out.scene.max = color_max;
  out.scene.log = config.log;
  out.scene.colorbar_ticks.clear();
  const char* names[] = {"|B|", "|E|", "|J|"};
  out.scene.label = std::string(names[static_cast<int>(config.field)]) + " (lines)";
  out.colors = colorbar_colors(out.scene, n_lut);
  return out;
}

FrameOverlayBuild build_frame_overlay(const FrameSetup& frame, const RenderConfig& r, const CanvasLayout& layout,
                                      const SceneConfig& scene, std::span<const proto::Rgba> colorbar,
                                      const LinesColorbar* lines) {
  FrameOverlayBuild out;
  append_frame_axes(out.list, layout, frame, r);
  if (layout.colorbar && lines && layout.colorbar_in_corner) {
    // A dome master: the lines' bar in the other bottom corner, each at full height.
    out.warning = append_colorbar(out.list, layout, colorbar_spec(scene, colorbar, r));
    CanvasLayout left = layout;
    left.colorbar_place = mirrored_corner(layout);
    const std::string w = append_colorbar(out.list, left, colorbar_spec(lines->scene, lines->colors, r));
    if (out.warning.empty()) out.warning = w;
  } else if (layout.colorbar) {
    // Two bars only where each keeps room for its five labels: else the scene's alone.
    const BoxF& bar = layout.colorbar_place.bar;
    if (lines && (bar.y1 - bar.y0 - 2.5f * layout.style.tick_font_px) / 2 < 6.0f * layout.style.tick_font_px)
      lines = nullptr;
    const int parts = lines ? 2 : 1;
    out.warning = append_colorbar(out.list, colorbar_part(layout, 0, parts), colorbar_spec(scene, colorbar, r));
    if (lines) {
      const std::string w =
          append_colorbar(out.list, colorbar_part(layout, 1, 2), colorbar_spec(lines->scene, lines->colors, r));
      if (out.warning.empty()) out.warning = w;
    }
  }
  if (r.time_label) append_time_label(out.list, layout, frame.time);
  return out;
}

}  // namespace helio
