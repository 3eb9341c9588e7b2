#pragma once
// The per-frame overlay a run sends with every frame (colorbar, then time label) and the canvas
// it is laid out on. The Renderer and helio-preview both build them here, so a preview shows the
// annotations the run will draw, item for item.
#include <string>

#include "proto/display_list.hpp"
#include "sim_side/canvas_layout.hpp"
#include "sim_side/config.hpp"

namespace helio {

// The PNG canvas of every frame: the region of render.width x render.height plus the colorbar
// margin. A dome master (2D [render.dome] or the 3D dome camera) keeps the colorbar inside, so
// the PNG stays width x height.
CanvasLayout frame_canvas_layout(const RenderConfig& render);

struct FrameOverlayBuild {
  proto::DisplayList list;
  std::string warning;  // "" or what could not be drawn (the rest still is)
};

// The overlay of one frame of `scene` at sim time `time`: its colorbar when layout.colorbar
// (the colormap tabulated at render.n_lut entries, the scene's range, scale, ticks and label),
// then "T = ..." when render.time_label. The colours do not depend on the mode: volume and
// slice LUTs share their RGB and differ only in alpha, which the colorbar ignores.
FrameOverlayBuild build_frame_overlay(const RenderConfig& render, const CanvasLayout& layout,
                                      const SceneConfig& scene, double time);

}  // namespace helio
