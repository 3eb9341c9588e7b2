#pragma once
// The per-frame overlay a run sends with every frame (axes, colorbar, then time label) and the
// canvas it is laid out on. The Renderer and helio-preview both build them here, so a preview
// shows the annotations the run will draw, item for item.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "proto/display_list.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/overlay/canvas_layout.hpp"

namespace helio {

// The PNG canvas of every frame: the region of render.width x render.height plus the colorbar
// margin and the margins the mode's axes need (frame_axes.hpp). A dome master (FrameKind::dome)
// keeps the colorbar inside and has no axes, so the PNG stays width x height.
CanvasLayout frame_canvas_layout(const Config& config);

// The colorbar's colours for `scene`: its colormap tabulated at n_lut entries, opaque (the
// volume and slice LUTs share their RGB and differ only in alpha, which the colorbar ignores).
// Empty for an unknown colormap. A run builds them once per scene.
std::vector<proto::Rgba> colorbar_colors(const SceneConfig& scene, int n_lut);

struct FrameOverlayBuild {
  proto::DisplayList list;
  std::string warning;  // "" or what could not be drawn (the rest still is)
};

// The overlay of one frame of `scene`: the axes when the frame kind has them (they follow the
// moving view), its colorbar when layout.colorbar (`colorbar` colours, the scene's range,
// scale, ticks and label), then "T = ..." at the frame's time when render.time_label.
// `lines` (optional): what the field lines drawn over the scene are coloured by (their own
// colormap and range, lines.label its title); its colorbar then shares the column, the
// scene's in the upper part and the lines' below it, so each colour on the picture is told.
// Where the column is too short for two bars of six tick fonts each, the scene's goes alone.
struct LinesColorbar {
  SceneConfig scene;
  std::vector<proto::Rgba> colors;
};
FrameOverlayBuild build_frame_overlay(const FrameSetup& frame, const RenderConfig& render, const CanvasLayout& layout,
                                      const SceneConfig& scene, std::span<const proto::Rgba> colorbar,
                                      const LinesColorbar* lines = nullptr);

// The colorbar of the lines drawn over `scene`, when they are coloured by strength (not one
// colour, not a lines-only scene, whose own colorbar is theirs) over [color_min, color_max].
std::optional<LinesColorbar> lines_colorbar(const SceneConfig& scene, const FieldLinesConfig& config,
                                            double color_min, double color_max, int n_lut);

}  // namespace helio
