#pragma once
// What helio-preview draws: the frame a run would produce, without data and without a
// ray-march, from the same camera, region, slice-view and overlay code the Renderer uses.
//
// Everything is a display list in canvas pixels (proto/display_list.hpp), drawn over the
// background in this order: `context` (the whole domain, thin and dimmed, only when the framed
// region differs from it; the Kerr-Schild horizon; the 3D dome's rim and zenith), `outline`
// (the framed region), `seeds` (the field-line seed lattice, when a scene draws lines), then
// `overlay` (the run's own per-frame overlay, frame_overlay.hpp: its axes, colorbars and
// labels). Lines are clipped to a band around the canvas, so every coordinate stays in the
// range a display list allows.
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
//  - 3D dome: the region's 12 edges through the fisheye (dome_camera.hpp dome_project), as
//    polylines of short chords, broken where an edge leaves the field of view. With a far
//    clip, only what the dome samples: the edges within dome_radius of the eye and the arcs
//    where the clip's sphere cuts the faces, or the disk's rim when the sphere lies inside
//    the region. The rim and a cross at the zenith as context. The eye and zenith are
//    reported (dome_camera).
//  - seeds: a dot at every lattice point the tracer starts from (fieldline_geometry.hpp): the
//    3D region's lattice through the camera (the dome's: those in its field of view and clip
//    radius), the meridional lattice inside the region crop. 2D Cartesian flux contours have
//    levels, not seeds.
//  - none (1D, 3D non-Cartesian): nothing; `inactive` says why.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proto/display_list.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/geometry/dome_camera.hpp"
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
  std::optional<DomeCamera> dome_camera;  // volume mode, dome camera
  std::optional<SliceView> slice;   // slice modes
  proto::DisplayList context, outline, seeds, overlay;
  std::int64_t seed_count = 0;      // seed dots drawn
  std::string inactive;             // mode none: why nothing is rendered
  std::vector<Diagnostic> warnings;
  std::optional<Diagnostic> error;  // names the key at fault; nothing is drawn then
  bool ok() const { return !error.has_value(); }
};

// The preview of `config` at sim time `time` for scene `scene` (an index into
// config.render.scenes; it picks the colorbar, the geometry does not depend on it). With no
// scenes, or an index past the last one (accepted, as the spec's render.py does, with a
// warning), the overlay has the axes and labels but no colorbar.
Preview build_preview(const Config& config, std::size_t scene, double time);

// The 8 corners of a box, corner c taking hi on axis a when bit a of c is set.
std::vector<Vec3> box_corners(const Box& b);

}  // namespace helio
