#pragma once
// Ticks and labels of the 3D volume, drawn in the foreground on the outline of the projected
// region box (the box's wireframe spine itself is part of the ray-march, volume_renderer.hpp).
//
// Which edge carries an axis: the silhouette edges are the box edges between a face turned
// towards the eye and one turned away (orthographic: face normal . forward < 0; perspective:
// the eye on the face's outer side; faces seen edge-on count as turned away). Among the
// silhouette edges parallel to an axis, the one whose projected midpoint lies nearest the
// image's bottom-left corner is annotated, so the choice follows the camera. An axis has no
// annotated edge when none of its edges is on the silhouette (its edges seen end-on, or the
// eye inside the box) or when the chosen edge projects shorter than two tick-font em.
//
// Along an annotated edge: ticks at nice world values of that axis (nice_ticks.hpp, at most
// axis_ticks intervals, fewer while neighbouring labels would touch), pointing out of the
// box's outline (away from its projected centre), labels beyond them rotated to run along the
// edge (turned to read left to right, never upside down), and the axis name (axis_labels)
// beyond the labels at the edge's middle.
#include <array>
#include <optional>

#include "proto/display_list.hpp"
#include "sim_side/overlay/axes_style.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/overlay/canvas_layout.hpp"

namespace helio {

struct BoxEdge {
  int axis = 0;  // the edge runs along this axis, from lo to hi
  Vec3 a{}, b{};  // its end points (a at the box's lo along `axis`)
};

// A band on every side of the region: the box outline may touch the image edge, and its labels
// and names reach up to (tick + gap + 2.7 em) beyond it.
AxesMargins volume_axes_margins(const AnnotationStyle& style);

// The annotated edge per axis, as the header describes; the camera's image is width x height.
std::array<std::optional<BoxEdge>, 3> annotated_edges(const Camera& cam, const Box& box, float min_length_px = 0);

void append_3d_axes(proto::DisplayList& out, const CanvasLayout& layout, const Camera& cam, const Box& box,
                    const AxesSpec& spec);

}  // namespace helio
