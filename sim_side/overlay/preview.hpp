#pragma once
// What helio-preview draws: the frame a run would produce, without data and without a
// ray-march, from the same camera, region, slice-view and overlay code the Renderer uses.
//
// Everything is a display list in canvas pixels (proto/display_list.hpp), drawn over the
// background in this order: `context` (the whole domain, thin and dimmed, only when the framed
// region differs from it; the Kerr-Schild horizon), `outline` (the framed region), `seeds`,
// `axes`, then `overlay` (the run's own per-frame overlay, frame_overlay.hpp). Lines are clipped
// to a band around the canvas, so every coordinate stays in the range a display list allows.
//  - volume: the 12 edges of the region box (moved by the moving view) projected with the
//    ray-march camera (camera.hpp project); each edge is one two-point Polyline in the spine's
//    colour and width, clipped to what the camera draws (t >= 0 orthographic, in front of the
//    eye in perspective), so an edge fully in view ends exactly on its projected corners. The
//    box is drawn whether or not render.axes turns the run's spine on: it shows the framing.
//    All 12 edges show, as the run's spine does over an empty volume.
//  - flat slice: the region rectangle in the aspect-widened slice window (slice_view.hpp).
//  - meridional slice: the wedge r in [r_lo, r_hi], theta in [theta_lo, theta_hi] drawn at
//    X = r sin theta, Z = r cos theta (arcs and rays), with its mirror image when mirror = true
//    (halves that meet on the axis are drawn as one outline); Kerr-Schild grids add the
//    horizon circle.
//  - 2D dome: the disk the dome master fills (the frame's inscribed circle), drawn just inside
//    its rim.
//  - none (1D, 3D non-Cartesian): nothing; `inactive` says why.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "proto/display_list.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/overlay/canvas_layout.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/render_mode.hpp"
#include "sim_side/geometry/slice_view.hpp"

namespace helio {

struct Preview {
  ModeChoice mode;
  Metric metric = Metric::minkowski;
  int dim = 0;
  CanvasLayout layout;
  Box region;                   // the framed region at the preview's time (moved), physical coords
  std::optional<Camera> camera;     // volume mode
  std::optional<SliceView> slice;   // slice modes
  proto::DisplayList context, outline, seeds, axes, overlay;
  std::string inactive;             // mode none: why nothing is rendered
  std::vector<Diagnostic> warnings;
  std::optional<Diagnostic> error;  // names the key at fault; nothing is drawn then
  bool ok() const { return !error.has_value(); }
};

// The preview of `config` at sim time `time` for scene `scene` (an index into
// config.render.scenes; it picks the colorbar, the geometry does not depend on it). With no
// scenes the overlay is left empty (and a warning says so); an index past the end is an error.
Preview build_preview(const Config& config, std::size_t scene, double time);

// The run's axes (ticks, tick labels, axis names) are part of its per-frame overlay
// (build_frame_overlay, frame_axes.hpp), so the preview draws them with `overlay`, item for item;
// this extension point for preview-only guides appends nothing.
void append_preview_axes(proto::DisplayList& out, const Preview& preview, const RenderConfig& render);

// Extension point for the field-line seed lattice (3D): nothing until field lines exist.
void append_preview_seeds(proto::DisplayList& out, const Preview& preview, const RenderConfig& render);

// The 8 corners of a box, corner c taking hi on axis a when bit a of c is set.
std::vector<Vec3> box_corners(const Box& b);

}  // namespace helio
