#include "sim_side/overlay/axes_3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "sim_side/overlay/nice_ticks.hpp"
#include "sim_side/overlay/text_width.hpp"
#include "sim_side/overlay/tick_format.hpp"

namespace helio {
namespace {

constexpr double kLabelHeight = 1.0;  // em: a tick label's extent across its edge

// Whether the face of `box` with outward normal sign * e_axis is turned towards the eye.
bool faces_eye(const Camera& cam, const Box& box, int axis, int sign) {
  if (cam.mode == CameraMode::perspective) {
    const double plane = sign > 0 ? box.hi[axis] : box.lo[axis];
    return sign * (cam.eye[axis] - plane) > 0.0;
  }
  return sign * cam.forward[axis] < 0.0;
}

// A tick label's rectangle on screen: `w` wide along its reading direction at `rad`, one
// label height across, hanging from (top) or standing on (bottom) its point.
struct LabelBox {
  double cx, cy;   // centre
  double ux, uy;   // reading direction (y down)
  double hw, hh;   // half extents along it and across it

  // Separating axes: two rectangles are apart when some edge direction of either splits them.
  bool overlaps(const LabelBox& o) const {
    const double ddx = o.cx - cx, ddy = o.cy - cy;
    for (const auto& [nx, ny] : {std::pair{ux, uy}, std::pair{-uy, ux}, std::pair{o.ux, o.uy}, std::pair{-o.uy, o.ux}}) {
      const double reach = hw * std::abs(ux * nx + uy * ny) + hh * std::abs(-uy * nx + ux * ny) +
                           o.hw * std::abs(o.ux * nx + o.uy * ny) + o.hh * std::abs(-o.uy * nx + o.ux * ny);
      if (std::abs(ddx * nx + ddy * ny) >= reach) return false;
    }
    return true;
  }
};

LabelBox label_box(double x, double y, double w, double h, double rad, proto::Anchor anchor) {
  const double ux = std::cos(rad), uy = -std::sin(rad);
  const double down = anchor == proto::Anchor::top ? 0.5 * h : -0.5 * h;  // along (sin, cos)
  return {x + down * std::sin(rad), y + down * std::cos(rad), ux, uy, 0.5 * w, 0.5 * h};
}

}  // namespace

AxesMargins volume_axes_margins(const AnnotationStyle& s) {
  const int m = static_cast<int>(std::ceil(s.line_px + s.tick_px + s.gap_px + 2.8 * s.tick_font_px));
  return {m, m, m, m};
}

std::array<std::optional<BoxEdge>, 3> annotated_edges(const Camera& cam, const Box& box, float min_length_px) {
  std::array<std::optional<BoxEdge>, 3> out;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    double best = std::numeric_limits<double>::infinity();
    for (int m = 0; m < 4; ++m) {
      const int sb = (m & 1) ? 1 : -1, sc = (m & 2) ? 1 : -1;
      if (faces_eye(cam, box, b, sb) == faces_eye(cam, box, c, sc)) continue;  // not on the outline
      BoxEdge e;
      e.axis = a;
      e.a[b] = e.b[b] = sb > 0 ? box.hi[b] : box.lo[b];
      e.a[c] = e.b[c] = sc > 0 ? box.hi[c] : box.lo[c];
      e.a[a] = box.lo[a];
      e.b[a] = box.hi[a];
      const Projection pa = project(cam, e.a), pb = project(cam, e.b);
      if (!pa.in_front || !pb.in_front) continue;
      if (std::hypot(pb.px - pa.px, pb.py - pa.py) < min_length_px) continue;
      const double mx = 0.5 * (pa.px + pb.px), my = 0.5 * (pa.py + pb.py);
      const double d = std::hypot(mx, my - cam.height);  // to the bottom-left corner (0, height)
      if (d < best) {
        best = d;
        out[static_cast<std::size_t>(a)] = e;
      }
    }
  }
  return out;
}

void append_3d_axes(proto::DisplayList& out, const CanvasLayout& layout, const Camera& cam, const Box& box,
                    const AxesSpec& spec) {
  const AnnotationStyle& s = layout.style;
  const float lw = s.line_px, em = s.tick_font_px;
  const double ox = layout.region.x, oy = layout.region.y;
  const Projection centre = project(cam, box_center(box));
  if (!centre.in_front) return;
  const auto edges = annotated_edges(cam, box, 2.0f * em);
  // Two annotated edges may meet at a corner of the outline, where their end labels would
  // print over each other: a label that would touch one already placed is left out (its
  // tick stays).
  std::vector<LabelBox> placed;
  for (int a = 0; a < 3; ++a) {
    const auto& edge = edges[static_cast<std::size_t>(a)];
    if (!edge) continue;
    const Projection pa = project(cam, edge->a), pb = project(cam, edge->b);
    const double ex = pb.px - pa.px, ey = pb.py - pa.py, len = std::hypot(ex, ey);
    // Outwards: the normal of the projected edge on the side away from the projected centre.
    double nx = -ey / len, ny = ex / len;
    const double mx = 0.5 * (pa.px + pb.px), my = 0.5 * (pa.py + pb.py);
    if (nx * (mx - centre.px) + ny * (my - centre.py) < 0) {
      nx = -nx;
      ny = -ny;
    }
    // Along the edge, turned to read left to right: the angle in (-90, 90] degrees.
    double angle = std::atan2(-ey, ex) * 180.0 / std::numbers::pi;
    if (angle > 90.0) angle -= 180.0;
    if (angle <= -90.0) angle += 180.0;
    const double rad = angle * std::numbers::pi / 180.0;
    // The text's own downward direction on screen; labels hang from their point when the
    // outward normal points that way, else they stand on it.
    const proto::Anchor anchor = nx * std::sin(rad) + ny * std::cos(rad) > 0 ? proto::Anchor::top : proto::Anchor::bottom;

    const double lo = box.lo[a], hi = box.hi[a];
    const double px_per_unit = len / (hi - lo);
    NiceTicks nt;
    std::vector<std::string> labels;
    for (int n = std::max(spec.target_ticks, 1); n >= 1; --n) {
      nt = nice_ticks(lo, hi, n);
      labels = format_ticks(nt.values);
      if (nt.step * px_per_unit >= widest_em(labels) * em + 0.8 * em) break;
    }
    // Perspective: a world value's point on the edge, projected (not linear along the screen).
    const float reach = 0.5f * lw + s.tick_px;
    for (std::size_t i = 0; i < nt.values.size(); ++i) {
      Vec3 w = edge->a;
      w[static_cast<std::size_t>(a)] = nt.values[i];
      const Projection p = project(cam, w);
      const float x = static_cast<float>(ox + p.px), y = static_cast<float>(oy + p.py);
      out.items.push_back(proto::Polyline{
          {{x, y}, {x + static_cast<float>(nx) * reach, y + static_cast<float>(ny) * reach}}, lw, s.ink, false});
      const float at = reach + s.gap_px;
      const float lx = x + static_cast<float>(nx) * at, ly = y + static_cast<float>(ny) * at;
      const LabelBox b = label_box(lx, ly, (text_width_em(labels[i]) + 0.2) * em, kLabelHeight * em, rad, anchor);
      if (std::any_of(placed.begin(), placed.end(), [&](const LabelBox& o) { return b.overlaps(o); })) continue;
      placed.push_back(b);
      out.items.push_back(proto::Text{labels[i], lx, ly, em, static_cast<float>(angle), anchor, s.ink});
    }
    const std::string& name = spec.names[static_cast<std::size_t>(a)];
    if (!name.empty()) {
      const float at = reach + s.gap_px + static_cast<float>((kLabelHeight + 0.3) * em);
      out.items.push_back(proto::Text{name, static_cast<float>(ox + mx + nx * at), static_cast<float>(oy + my + ny * at),
                                      s.label_font_px, static_cast<float>(angle), anchor, s.ink});
    }
  }
}

}  // namespace helio
