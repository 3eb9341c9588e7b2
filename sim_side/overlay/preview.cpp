#include "sim_side/overlay/preview.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <utility>

#include "sim_side/frame/auto_range.hpp"
#include "sim_side/fieldlines/fieldline_geometry.hpp"
#include "sim_side/fieldlines/frame_fieldlines.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/geometry/volume_view.hpp"
#include "sim_side/overlay/annotation_style.hpp"
#include "sim_side/overlay/frame_overlay.hpp"

namespace helio {
namespace {


struct P2 {
  double x = 0, y = 0;
};

struct LineStyle {
  float width = 1;
  proto::Rgba color;
};

// Lines are kept inside the canvas grown by its own size on every side: far enough that
// nothing visible is cut, close enough that coordinates stay well inside what a display list
// accepts.
struct ClipRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool inside(const P2& p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

ClipRect clip_rect(const CanvasLayout& layout) {
  const double m = std::max(layout.width, layout.height);
  return {-m, -m, layout.width + m, layout.height + m};
}

// Liang-Barsky: the part of a -> b inside the rectangle; false when none is.
bool clip_segment(P2& a, P2& b, const ClipRect& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const P2 a0 = a;
  a = {a0.x + t0 * dx, a0.y + t0 * dy};
  b = {a0.x + t1 * dx, a0.y + t1 * dy};
  return true;
}

proto::Point to_point(const P2& p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

// A polyline as one primitive when it lies inside the clip rectangle (round joins), else as
// its clipped segments.
void add_polyline(proto::DisplayList& out, const std::vector<P2>& pts, bool closed, const LineStyle& s,
                  const ClipRect& clip) {
  if (pts.size() < 2) return;
  for (const P2& p : pts)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  if (std::all_of(pts.begin(), pts.end(), [&](const P2& p) { return clip.inside(p); })) {
    proto::Polyline line;
    for (const P2& p : pts) line.points.push_back(to_point(p));
    line.width = s.width;
    line.color = s.color;
    line.closed = closed;
    out.items.push_back(std::move(line));
    return;
  }
  const std::size_t n = closed ? pts.size() : pts.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    P2 a = pts[i], b = pts[(i + 1) % pts.size()];
    if (!clip_segment(a, b, clip)) continue;
    out.items.push_back(proto::Polyline{{to_point(a), to_point(b)}, s.width, s.color, false});
  }
}

// --- 3D ------------------------------------------------------------------------------------

// One box edge as the camera draws it: the part in front (t >= 0 orthographic; in front of the
// eye in perspective, cut a hair in front of it, where the projection is still finite),
// projected and clipped.
void add_edge(proto::DisplayList& out, const Camera& cam, Vec3 a, Vec3 b, double ox, double oy,
              const LineStyle& s, const ClipRect& clip) {
  double fa = dot(a - cam.eye, cam.forward), fb = dot(b - cam.eye, cam.forward);
  const double near =
      cam.mode == CameraMode::perspective ? 1e-9 * std::max({norm(a - cam.eye), norm(b - cam.eye), 1e-300}) : 0.0;
  if (fa < near && fb < near) return;
  if (fa < near) {
    a = a + ((near - fa) / (fb - fa)) * (b - a);
    fa = near;
  } else if (fb < near) {
    b = b + ((near - fb) / (fa - fb)) * (a - b);
    fb = near;
  }
  const Projection pa = project(cam, a), pb = project(cam, b);
  add_polyline(out, {{ox + pa.px, oy + pa.py}, {ox + pb.px, oy + pb.py}}, false, s, clip);
}

void add_box_edges(proto::DisplayList& out, const Camera& cam, const Box& box, double ox, double oy,
                   const LineStyle& s, const ClipRect& clip) {
  const std::vector<Vec3> c = box_corners(box);
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < 8; ++k)
      if (!(k & (1 << axis))) add_edge(out, cam, c[static_cast<std::size_t>(k)], c[static_cast<std::size_t>(k | (1 << axis))], ox, oy, s, clip);
}

// --- 2D ------------------------------------------------------------------------------------

// World (x, y) or (X, Z) to canvas pixels: the inverse of the slice view's pixel map.
struct WindowMap {
  Window w;
  int width = 1, height = 1;
  double ox = 0, oy = 0;
  P2 operator()(double x, double y) const {
    const double cx = 0.5 * (w.lo[0] + w.hi[0]), cy = 0.5 * (w.lo[1] + w.hi[1]);
    return {ox + 0.5 * width + (x - cx) * width / (w.hi[0] - w.lo[0]),
            oy + 0.5 * height - (y - cy) * height / (w.hi[1] - w.lo[1])};
  }
  double pixels_per_unit() const { return width / (w.hi[0] - w.lo[0]); }
};

void add_rect(proto::DisplayList& out, const WindowMap& m, const Box& b, const LineStyle& s, const ClipRect& clip) {
  add_polyline(out, {m(b.lo[0], b.lo[1]), m(b.hi[0], b.lo[1]), m(b.hi[0], b.hi[1]), m(b.lo[0], b.hi[1])}, true, s,
               clip);
}

// Points of the arc of radius r (world) about (cx, cz) from signed angle phi0 to phi1, at
// X = cx + r sin(phi), Z = cz + r cos(phi): short enough chords to look round.
void append_arc(std::vector<P2>& pts, const WindowMap& m, double cx, double cz, double r, double phi0,
                double phi1) {
  const double chord_px = 1.5;
  const double len_px = std::fabs(phi1 - phi0) * r * m.pixels_per_unit();
  const int n = std::clamp(static_cast<int>(std::ceil(len_px / chord_px)), 1, 8192);
  for (int i = 0; i <= n; ++i) {
    const double phi = phi0 + (phi1 - phi0) * i / n;
    pts.push_back(m(cx + r * std::sin(phi), cz + r * std::cos(phi)));
  }
}

// The wedge r in [r0, r1] between signed angles phi0 < phi1 (phi measured from +Z towards +X),
// shifted by (dx, dz): a full turn gives its circles, anything less one closed outline.
void add_wedge(proto::DisplayList& out, const WindowMap& m, double r0, double r1, double phi0, double phi1,
               double dx, double dz, const LineStyle& s, const ClipRect& clip) {
  if (phi1 - phi0 >= 2 * std::numbers::pi - 1e-12) {
    std::vector<P2> outer;
    append_arc(outer, m, dx, dz, r1, 0, 2 * std::numbers::pi);
    outer.pop_back();
    add_polyline(out, outer, true, s, clip);
    if (r0 > 0) {
      std::vector<P2> inner;
      append_arc(inner, m, dx, dz, r0, 0, 2 * std::numbers::pi);
      inner.pop_back();
      add_polyline(out, inner, true, s, clip);
    }
    return;
  }
  std::vector<P2> pts;
  append_arc(pts, m, dx, dz, r1, phi0, phi1);
  if (r0 > 0) append_arc(pts, m, dx, dz, r0, phi1, phi0);
  else pts.push_back(m(dx, dz));
  add_polyline(out, pts, true, s, clip);
}

// The meridional outline of r in [r0, r1], theta in [th0, th1], with its mirror image: the
// mirrored half spans signed angles [-th1, -th0]; halves touching on the axis (th0 = 0 on top,
// th1 = pi below) join into one outline without the shared ray, which is not an edge of the disk.
void add_meridional(proto::DisplayList& out, const WindowMap& m, double r0, double r1, double th0, double th1,
                    bool mirror, double dx, double dz, const LineStyle& s, const ClipRect& clip) {
  if (!mirror) return add_wedge(out, m, r0, r1, th0, th1, dx, dz, s, clip);
  const bool top = th0 <= 0.0, bottom = th1 >= std::numbers::pi;
  if (top && bottom) return add_wedge(out, m, r0, r1, 0, 2 * std::numbers::pi, dx, dz, s, clip);
  if (top) return add_wedge(out, m, r0, r1, -th1, th1, dx, dz, s, clip);
  if (bottom) return add_wedge(out, m, r0, r1, th0, 2 * std::numbers::pi - th0, dx, dz, s, clip);
  add_wedge(out, m, r0, r1, th0, th1, dx, dz, s, clip);
  add_wedge(out, m, r0, r1, -th1, -th0, dx, dz, s, clip);
}

// --- styles --------------------------------------------------------------------------------

LineStyle outline_style(const RenderConfig& r) {
  const std::array<float, 3> c = spine_colour(r.background);
  return {static_cast<float>(std::clamp(r.spine_width, 0.01, 1000.0)), {c[0], c[1], c[2], 1.0f}};
}

LineStyle context_style(const RenderConfig& r) {
  LineStyle s = outline_style(r);
  s.width = std::max(1.0f, 0.5f * s.width);
  s.color.a = 0.45f;
  return s;
}

LineStyle horizon_style(const RenderConfig& r) {
  LineStyle s = context_style(r);
  s.color = {0.95f, 0.45f, 0.1f, 0.9f};  // orange reads on dark and light backgrounds alike
  return s;
}

bool same_box(const Box& a, const Box& b, int dim) {
  for (int i = 0; i < dim; ++i)
    if (a.lo[i] != b.lo[i] || a.hi[i] != b.hi[i]) return false;
  return true;
}

// A world curve point(u), u in [0, 1], through the fisheye: `chords` chords, short enough to
// look round, broken where it leaves the field of view (or, at a 360 degree dome's nadir,
// jumps across the rim).
void add_dome_curve(proto::DisplayList& out, const DomeCamera& cam, const std::function<Vec3(double)>& point,
                    int chords, double ox, double oy, const LineStyle& s, const ClipRect& clip) {
  const double jump = 0.25 * cam.width;
  std::vector<P2> run;
  auto flush = [&] {
    if (run.size() >= 2) add_polyline(out, run, false, s, clip);
    run.clear();
  };
  for (int i = 0; i <= chords; ++i) {
    const std::optional<DomePoint> q = dome_project(cam, point(static_cast<double>(i) / chords));
    if (!q || q->zenith_angle > cam.half_fov) {
      flush();
      continue;
    }
    const P2 pt{ox + q->px, oy + q->py};
    if (!run.empty() && std::hypot(pt.x - run.back().x, pt.y - run.back().y) > jump) flush();
    run.push_back(pt);
  }
  flush();
}

// A box edge from a to b, only its part within the far clip (clip_radius > 0): the dome
// samples nothing beyond it.
void add_dome_edge(proto::DisplayList& out, const DomeCamera& cam, const Vec3& a, const Vec3& b, double ox, double oy,
                   const LineStyle& s, const ClipRect& clip) {
  double s0 = 0.0, s1 = 1.0;
  const Vec3 d = b - a;
  if (cam.clip_radius > 0.0) {  // |a + u d - eye| <= R: a quadratic in u
    const Vec3 f = a - cam.eye;
    const double A = dot(d, d), B = 2.0 * dot(f, d), C = dot(f, f) - cam.clip_radius * cam.clip_radius;
    const double disc = B * B - 4.0 * A * C;
    if (!(A > 0.0) || !(disc > 0.0)) return;
    const double root = std::sqrt(disc);
    s0 = std::max(0.0, (-B - root) / (2.0 * A));
    s1 = std::min(1.0, (-B + root) / (2.0 * A));
    if (!(s1 > s0)) return;
  }
  const Vec3 from = a + s0 * d, along = (s1 - s0) * d;
  add_dome_curve(out, cam, [&](double u) { return from + u * along; },
                 std::max(2, static_cast<int>(std::ceil(256.0 * (s1 - s0)))), ox, oy, s, clip);
}

// Where the far clip's sphere cuts the box's faces: on each face plane closer to the eye
// than clip_radius, the arcs of its circle that lie on the face. Together with the clipped
// edges they outline what the dome draws, the box within the clip.
void add_dome_clip_arcs(proto::DisplayList& out, const DomeCamera& cam, const Box& box, double ox, double oy,
                        const LineStyle& s, const ClipRect& clip) {
  const double R = cam.clip_radius;
  if (!(R > 0.0)) return;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  for (int a = 0; a < 3; ++a)
    for (const double plane : {box.lo[a], box.hi[a]}) {
      const double h = plane - cam.eye[a];
      if (!(std::abs(h) < R)) continue;
      const double rho = std::sqrt(R * R - h * h);
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      auto at = [&](double th) {
        Vec3 p = cam.eye;
        p[a] = plane;
        p[u] += rho * std::cos(th);
        p[v] += rho * std::sin(th);
        return p;
      };
      auto on_face = [&](double th) {
        const Vec3 p = at(th);
        return p[u] >= box.lo[u] && p[u] <= box.hi[u] && p[v] >= box.lo[v] && p[v] <= box.hi[v];
      };
      // The circle crosses the face's sides at these angles; between two of them it is on the
      // face throughout or off it throughout.
      std::vector<double> cuts{0.0, kTwoPi};
      for (const double side : {box.lo[u], box.hi[u]}) {
        const double c = (side - cam.eye[u]) / rho;
        if (std::abs(c) <= 1.0)
          for (const double th : {std::acos(c), kTwoPi - std::acos(c)}) cuts.push_back(th);
      }
      for (const double side : {box.lo[v], box.hi[v]}) {
        const double c = (side - cam.eye[v]) / rho;
        if (std::abs(c) <= 1.0)
          for (const double th : {std::asin(c), std::numbers::pi - std::asin(c)})
            cuts.push_back(th < 0.0 ? th + kTwoPi : th);
      }
      std::sort(cuts.begin(), cuts.end());
      for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double t0 = cuts[i], t1 = cuts[i + 1];
        if (!(t1 > t0) || !on_face(0.5 * (t0 + t1))) continue;
        add_dome_curve(out, cam, [&](double w) { return at(t0 + w * (t1 - t0)); },
                       std::max(2, static_cast<int>(std::ceil(256.0 * (t1 - t0) / kTwoPi))), ox, oy, s, clip);
      }
    }
}

void add_dome_box(proto::DisplayList& out, const DomeCamera& cam, const Box& box, double ox, double oy,
                  const LineStyle& s, const ClipRect& clip) {
  const std::vector<Vec3> c = box_corners(box);
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < 8; ++k)
      if (!(k & (1 << axis)))
        add_dome_edge(out, cam, c[static_cast<std::size_t>(k)], c[static_cast<std::size_t>(k | (1 << axis))], ox, oy, s,
                      clip);
  add_dome_clip_arcs(out, cam, box, ox, oy, s, clip);
}

// The 3D dome: the region (and the domain, when it differs) through the fisheye, the rim of
// the disk and a cross at the zenith.
void preview_dome(Preview& p, const RenderConfig& r, const FrameSetup& f) {
  const DomeCamera& cam = f.dome->camera;
  p.dome_camera = cam;
  p.region = f.dome->region;
  const ClipRect clip = clip_rect(p.layout);
  const double ox = p.layout.region.x, oy = p.layout.region.y;
  const LineStyle ctx = context_style(r);
  WindowMap disk{{{-1.0, -1.0}, {1.0, 1.0}}, cam.width, cam.height, ox, oy};
  add_wedge(p.context, disk, 0.0, std::max(0.0, 1.0 - ctx.width / cam.width), 0.0, 2 * std::numbers::pi, 0.0, 0.0,
            ctx, clip);
  const double arm = 0.02;  // of the disk's radius
  add_polyline(p.context, {disk(-arm, 0.0), disk(arm, 0.0)}, false, ctx, clip);
  add_polyline(p.context, {disk(0.0, -arm), disk(0.0, arm)}, false, ctx, clip);
  if (!same_box(p.region, f.domain, 3)) add_dome_box(p.context, cam, f.domain, ox, oy, ctx, clip);
  add_dome_box(p.outline, cam, p.region, ox, oy, outline_style(r), clip);
  // A clip sphere inside the region (no edge or face within reach): the dome draws its
  // whole disk, and the disk's rim is the outline.
  bool ball_inside = cam.clip_radius > 0.0;
  for (int a = 0; a < 3; ++a)
    ball_inside = ball_inside && cam.eye[a] - cam.clip_radius >= p.region.lo[a] &&
                  cam.eye[a] + cam.clip_radius <= p.region.hi[a];
  if (ball_inside)
    add_wedge(p.outline, disk, 0.0, std::max(0.0, 1.0 - outline_style(r).width / cam.width), 0.0,
              2 * std::numbers::pi, 0.0, 0.0, outline_style(r), clip);
}

void preview_volume(Preview& p, const RenderConfig& r, const FrameSetup& f) {
  if (!f.volume) return preview_dome(p, r, f);
  const Camera& cam = f.volume->camera;
  p.camera = cam;
  p.region = f.volume->region;
  const ClipRect clip = clip_rect(p.layout);
  const double ox = p.layout.region.x, oy = p.layout.region.y;
  if (!same_box(p.region, f.domain, 3)) add_box_edges(p.context, cam, f.domain, ox, oy, context_style(r), clip);
  add_box_edges(p.outline, cam, p.region, ox, oy, outline_style(r), clip);
}

void preview_slice(Preview& p, const RenderConfig& r, const FrameSetup& f) {
  p.slice = *f.slice;
  const MetricGeometry& g = f.geometry;
  const Box& domain = f.domain;
  const Box& region = f.region;
  const Vec3& pan = f.pan;
  const ClipRect clip = clip_rect(p.layout);
  const SliceView& view = *f.slice;
  const bool meridional = p.mode.mode == RenderMode::meridional_slice;
  p.region = meridional ? region : box_shifted(region, pan);

  if (view.kind == SliceKind::flat_dome || view.kind == SliceKind::meridional_dome) {
    // The dome master is the frame's inscribed disk (q = 1 in slice_view.hpp); the outline runs
    // just inside its rim, so the frame edges do not cut it.
    const LineStyle s = outline_style(r);
    WindowMap disk{{{-1.0, -1.0}, {1.0, 1.0}}, view.width, view.height, 1.0 * p.layout.region.x, 1.0 * p.layout.region.y};
    const double rim = std::max(0.0, 1.0 - s.width / std::min(view.width, view.height));
    add_wedge(p.outline, disk, 0.0, rim, 0.0, 2 * std::numbers::pi, 0.0, 0.0, s, clip);
    return;
  }
  const WindowMap m{view.window, view.width, view.height, 1.0 * p.layout.region.x, 1.0 * p.layout.region.y};
  const bool moved = pan[0] != 0.0 || pan[1] != 0.0;
  if (!meridional) {
    if (moved || !same_box(region, domain, 2)) add_rect(p.context, m, domain, context_style(r), clip);
    add_rect(p.outline, m, p.region, outline_style(r), clip);
    return;
  }
  if (moved || !same_box(region, domain, 2))
    add_meridional(p.context, m, domain.lo[0], domain.hi[0], domain.lo[1], domain.hi[1], view.mirror, 0, 0,
                   context_style(r), clip);
  if (const double rh = horizon_radius(g); rh > 0.0) {
    if (view.mirror) add_wedge(p.context, m, 0.0, rh, 0.0, 2 * std::numbers::pi, 0, 0, horizon_style(r), clip);
    else {
      std::vector<P2> half;
      append_arc(half, m, 0, 0, rh, 0, std::numbers::pi);
      add_polyline(p.context, half, false, horizon_style(r), clip);
    }
  }
  // The framed wedge moves with the window; the data (the domain) stays where it is.
  add_meridional(p.outline, m, region.lo[0], region.hi[0], region.lo[1], region.hi[1], view.mirror, pan[0], pan[1],
                 outline_style(r), clip);
}

// --- seeds ---------------------------------------------------------------------------------

// Whether the dot was drawn (inside the band around the canvas).
bool add_seed(proto::DisplayList& out, const P2& q, const ClipRect& clip) {
  constexpr float kHalf = 1.5f;  // a 3 x 3 pixel dot
  if (!clip.inside(q)) return false;
  const float x = static_cast<float>(q.x), y = static_cast<float>(q.y);
  // In place: a FilledRect pushed as a temporary variant drew GCC 12 maybe-uninitialized
  // warnings about the variant's other members.
  out.items.emplace_back(std::in_place_type<proto::FilledRect>, x - kHalf, y - kHalf, x + kHalf, y + kHalf,
                         proto::Rgba{0.3f, 0.85f, 1.0f, 0.85f});
  return true;
}

// The lattice the run's tracer starts from, a dot per seed (the tracer skips seeds a line
// already covers, which only the data decides). At most kMaxSeedDots, so the display list
// stays within its limit.
void add_seeds(Preview& p, const RenderConfig& r, const FrameSetup& f) {
  constexpr std::int64_t kMaxSeedDots = 50000;
  if (!r.fieldlines_needed()) return;
  const ClipRect clip = clip_rect(p.layout);
  const double ox = p.layout.region.x, oy = p.layout.region.y;
  // The lattice and where a seed lands on the canvas (none: not seen, or not a seed).
  SeedLattice l;
  std::function<std::optional<P2>(const Vec3&)> to_canvas;
  if (f.dome) {
    const DomeCamera& cam = f.dome->camera;
    l = volume_seed_lattice(f.dome->region, dome_pixel_world(cam, f.dome->region), r.fieldlines);
    to_canvas = [&](const Vec3& w) -> std::optional<P2> {
      const std::optional<DomePoint> q = dome_project(cam, w);
      if (!q || q->zenith_angle > cam.half_fov || (cam.clip_radius > 0.0 && q->distance > cam.clip_radius))
        return std::nullopt;
      return P2{ox + q->px, oy + q->py};
    };
  } else if (f.volume) {
    const Camera& cam = f.volume->camera;
    l = volume_seed_lattice(f.volume->region, camera_pixel_world(cam, f.volume->region), r.fieldlines);
    to_canvas = [&](const Vec3& w) -> std::optional<P2> {
      if (cam.mode == CameraMode::perspective && dot(w - cam.eye, cam.forward) <= 0.0) return std::nullopt;  // behind
      const Projection q = project(cam, w);
      return P2{ox + q.px, oy + q.py};
    };
  } else if (f.slice && (f.slice->kind == SliceKind::meridional || f.slice->kind == SliceKind::meridional_dome)) {
    const SliceView& v = *f.slice;
    l = meridional_seed_lattice(v, r.fieldlines);
    const double rr = v.rim_radius;  // the meridional dome master: the rim at rim_radius
    const WindowMap m{v.kind == SliceKind::meridional ? v.window : Window{{-rr, -rr}, {rr, rr}}, v.width, v.height, ox,
                      oy};
    to_canvas = [&, m](const Vec3& w) -> std::optional<P2> {
      if (!in_meridional_region(w, f.region)) return std::nullopt;
      return m(w[0], w[1]);
    };
  } else {
    return;  // 2D Cartesian contours have levels, not seeds
  }
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j)
      for (int i = 0; i < l.n[0] && p.seed_count < kMaxSeedDots; ++i)
        if (const std::optional<P2> q = to_canvas(l.seed(i, j, k))) p.seed_count += add_seed(p.seeds, *q, clip);
}

}  // namespace

std::vector<Vec3> box_corners(const Box& b) {
  std::vector<Vec3> c(8);
  for (int k = 0; k < 8; ++k)
    c[static_cast<std::size_t>(k)] = {(k & 1) ? b.hi[0] : b.lo[0], (k & 2) ? b.hi[1] : b.lo[1],
                                      (k & 4) ? b.hi[2] : b.lo[2]};
  return c;
}

Preview build_preview(const Config& given, std::size_t scene, double time) {
  Preview p;
  const Config config = with_fitted_frame(given);  // the frame the run draws
  const RenderConfig& r = config.render;
  const GridConfig& grid = config.simulation.grid;
  p.mode = choose_render_mode(grid);
  p.metric = grid.metric;
  p.dim = grid.dim();
  if (p.mode.mode == RenderMode::none) {
    p.inactive = p.mode.reason;
    return p;
  }
  if (!r.enable)
    p.warnings.push_back(make_diagnostic(Severity::warning, "render.enable",
                                   "is false: the run renders nothing; previewing its geometry anyway"));
  const bool no_scene = scene >= r.scenes.size();
  if (!r.scenes.empty() && no_scene)
    p.warnings.push_back(make_diagnostic(Severity::warning, "render.scene",
                                         "scene " + std::to_string(scene) + " does not exist (the file has " +
                                             std::to_string(r.scenes.size()) + ", 0 to " +
                                             std::to_string(r.scenes.size() - 1) +
                                             "): the geometry is the same for every scene; no colorbar"));
  p.layout = frame_canvas_layout(config);
  if (const std::string note = dropped_colorbar_note(p.layout); !note.empty())
    p.warnings.push_back(make_diagnostic(Severity::warning, "render.colorbar", note.substr(note.find(": ") + 2)));
  FrameSetupResult fs = resolve_frame_setup(config, time);
  for (Diagnostic& d : fs.setup.warnings) p.warnings.push_back(std::move(d));
  if (fs.error) {
    p.error = fs.error;
    return p;
  }
  const FrameSetup& frame = fs.setup;
  if (p.mode.mode == RenderMode::volume) preview_volume(p, r, frame);
  else preview_slice(p, r, frame);
  if (p.error) return p;
  add_seeds(p, r, frame);
  if (r.scenes.empty())
    p.warnings.push_back(make_diagnostic(Severity::warning, "render.scene", "no scene to render: no colorbar"));
  // Without data an automatic range has nothing to come from: the colorbars show what a run
  // maps before its first usable value, and the preview says so.
  const FieldLinesConfig& fl = r.fieldlines;
  AutoRangeState no_lines;
  const bool lines_auto = !(fl.min < fl.max);
  const ValueRange line_range = lines_auto ? resolve_range(line_range_scene(fl), std::nullopt, no_lines)
                                           : ValueRange{fl.min, fl.max};
  const std::string at = "render.scene[" + std::to_string(scene) + "]";
  auto stand_in = [&](const ValueRange& v, const std::string& what) {
    char range[96];
    std::snprintf(range, sizeof range, "[%g, %g]", v.lo, v.hi);
    p.warnings.push_back(make_diagnostic(Severity::warning, at, what + " comes from the data each frame; the "
                                                                       "preview's colorbar shows a stand-in " + range));
  };
  CanvasLayout layout = p.layout;
  SceneConfig shown;  // no scene: an empty one, for the axes and labels alone
  std::vector<proto::Rgba> colors;
  std::optional<LinesColorbar> lines;
  if (no_scene) {
    layout.colorbar = false;
  } else if (r.scenes[scene].request.quantity == Quantity::FieldLines) {
    // The lines alone: their colorbar is the scene's, in the line colormap (none for one colour).
    const std::optional<SceneConfig> s =
        fieldline_colorbar_scene(r.scenes[scene], fl, line_range.lo, line_range.hi);
    if (s) {
      shown = *s;
      colors = colorbar_colors(shown, r.n_lut);
      if (lines_auto) stand_in(line_range, "the lines' colour range");
    } else {
      shown = r.scenes[scene];
      layout.colorbar = false;
    }
  } else {
    AutoRangeState none;
    const ValueRange v = resolve_range(r.scenes[scene], std::nullopt, none);
    shown = with_range(r.scenes[scene], v);
    if (shown.auto_min || shown.auto_max) stand_in(v, "its range");
    colors = colorbar_colors(shown, r.n_lut);
    // The lines' colorbar too, over their fixed range or the stand-in a run starts from.
    lines = lines_colorbar(shown, fl, line_range.lo, line_range.hi, r.n_lut);
    if (lines && lines_auto) stand_in(line_range, "the lines' colour range");
  }
  FrameOverlayBuild o = build_frame_overlay(frame, r, layout, shown, colors, lines ? &*lines : nullptr);
  if (!o.warning.empty()) p.warnings.push_back(make_diagnostic(Severity::warning, at, o.warning));
  p.overlay = std::move(o.list);
  return p;
}

}  // namespace helio
