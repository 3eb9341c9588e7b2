// helio-preview's geometry against what the renderers really draw: the 3D region box lines
// against the spine the ray-march kernel paints (a field with no opacity, so only the spine
// shows), and the 2D outlines against the edge of the data the slice kernel paints. The
// measured positions come from the rendered pixels alone; the preview's lines only say where
// to look.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim_side/config/config.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/overlay/frame_overlay.hpp"
#include "sim_side/overlay/preview.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/scene_renderer.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {
namespace {

OpenClRuntime& preview_runtime() {
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  return *rt;
}

Config load(const std::string& text) {
  LoadResult r = load_config_string(text, "preview_test");
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == Severity::error) ADD_FAILURE() << format(d, "preview_test");
  return r.config;
}

GlobalField constant_field(const GridConfig& g, double value) {
  CellBox box;
  for (int a = 0; a < g.dim(); ++a) box.n[a] = g.resolution[static_cast<std::size_t>(a)];
  return make_field(box, g.dim(), [value](double, double, double) { return value; });
}

// One frame of scene 0 as the Renderer's background thread makes it (renderer.cpp, process),
// on one block.
Rgb8Image render_frame(const Config& cfg, double time) {
  const RenderConfig& r = cfg.render;
  const FrameSetupResult fs = resolve_frame_setup(cfg, time);
  EXPECT_FALSE(fs.error.has_value());
  const FrameSetup& frame = fs.setup;
  const SceneConfig& scene = r.scenes.at(0);
  const Colormap* map = find_colormap(scene.colormap);
  EXPECT_NE(map, nullptr);
  const GlobalField field = constant_field(cfg.simulation.grid, 1.0);
  const std::vector<ScalarBlock> blocks = make_blocks(field, {field.box});
  const std::vector<const ScalarBlock*> ptrs{&blocks[0]};
  const std::vector<std::uint32_t> order{0};
  const ValueNormalization norm = make_normalization(scene.min, scene.max, scene.log);
  const std::array<float, 3> bg{static_cast<float>(r.background[0]), static_cast<float>(r.background[1]),
                                static_cast<float>(r.background[2])};
  const std::vector<Rgba> lut = frame.kind.mode == RenderMode::volume ? build_lut(*map, scene.alpha, r.n_lut)
                                                                      : build_slice_lut(*map, r.n_lut);
  const std::unique_ptr<SceneRenderer> renderer = make_scene_renderer(frame.kind, preview_runtime());
  const SceneOutput f =
      renderer->render({.frame = frame, .blocks = ptrs, .lut = lut, .norm = norm, .wire = WireFormat::rgba8,
                        .order = order});
  return composite(f.tiles, static_cast<std::uint32_t>(r.width), static_cast<std::uint32_t>(r.height), bg);
}

struct Pt {
  double x = 0, y = 0;
};
Pt operator-(Pt a, Pt b) { return {a.x - b.x, a.y - b.y}; }

double segment_distance(Pt p, Pt a, Pt b, double* t_out = nullptr) {
  const Pt ab = b - a, ap = p - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t = len2 > 0 ? std::clamp((ap.x * ab.x + ap.y * ab.y) / len2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = len2 > 0 ? (ap.x * ab.x + ap.y * ab.y) / len2 : 0.0;
  return std::hypot(p.x - (a.x + t * ab.x), p.y - (a.y + t * ab.y));
}

struct Segment {
  Pt a, b;
};

std::vector<Segment> segments_of(const proto::DisplayList& list, float ox = 0, float oy = 0) {
  std::vector<Segment> out;
  for (const proto::Primitive& item : list.items) {
    const auto* line = std::get_if<proto::Polyline>(&item);
    if (!line) continue;
    const std::size_t n = line->points.size();
    for (std::size_t i = 0; i + 1 < n + (line->closed ? 1 : 0); ++i) {
      const proto::Point& p = line->points[i];
      const proto::Point& q = line->points[(i + 1) % n];
      out.push_back({{p.x - ox, p.y - oy}, {q.x - ox, q.y - oy}});
    }
  }
  return out;
}

// A line fitted to the pixels of `img` lit near one preview edge (weighted principal axis).
struct FittedLine {
  Pt centre, dir;
  double weight = 0;
  int pixels = 0;
};

double luminance(const Rgb8Image& img, int x, int y) {
  const std::uint8_t* p = &img.pixels[3 * (static_cast<std::size_t>(y) * img.width + x)];
  return (p[0] + p[1] + p[2]) / (3.0 * 255.0);
}

FittedLine fit_edge(const Rgb8Image& img, const std::vector<Segment>& edges, std::size_t e) {
  const Segment& s = edges[e];
  double sw = 0, sx = 0, sy = 0;
  std::vector<std::array<double, 3>> samples;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Pt p{x + 0.5, y + 0.5};
      double t = 0;
      if (segment_distance(p, s.a, s.b, &t) > 3.0 || t < 0.15 || t > 0.85) continue;
      bool near_other = false;
      for (std::size_t o = 0; o < edges.size() && !near_other; ++o)
        near_other = o != e && segment_distance(p, edges[o].a, edges[o].b) < 4.0;
      if (near_other) continue;
      const double w = luminance(img, x, y);
      if (w <= 0) continue;
      samples.push_back({p.x, p.y, w});
      sw += w;
      sx += w * p.x;
      sy += w * p.y;
    }
  FittedLine f;
  f.pixels = static_cast<int>(samples.size());
  f.weight = sw;
  if (sw <= 0) return f;
  f.centre = {sx / sw, sy / sw};
  double cxx = 0, cxy = 0, cyy = 0;
  for (const auto& q : samples) {
    const double dx = q[0] - f.centre.x, dy = q[1] - f.centre.y;
    cxx += q[2] * dx * dx;
    cxy += q[2] * dx * dy;
    cyy += q[2] * dy * dy;
  }
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  f.dir = {std::cos(angle), std::sin(angle)};
  return f;
}

// The point nearest (least squares) to the given lines.
Pt meet(const std::vector<FittedLine>& lines) {
  double a = 0, b = 0, c = 0, bx = 0, by = 0;
  for (const FittedLine& l : lines) {
    const double m00 = 1 - l.dir.x * l.dir.x, m01 = -l.dir.x * l.dir.y, m11 = 1 - l.dir.y * l.dir.y;
    a += m00;
    b += m01;
    c += m11;
    bx += m00 * l.centre.x + m01 * l.centre.y;
    by += m01 * l.centre.x + m11 * l.centre.y;
  }
  const double det = a * c - b * b;
  return {(c * bx - b * by) / det, (a * by - b * bx) / det};
}

// The render's spine corners, measured where the preview's 12 edges meet, against the
// preview's own line end points; returns the largest distance (pixels).
double spine_corner_error(const Config& cfg, double time, const std::string& name) {
  const Preview p = build_preview(cfg, 0, time);
  EXPECT_TRUE(p.ok()) << (p.error ? p.error->message : "");
  EXPECT_EQ(p.mode.mode, RenderMode::volume);
  const std::vector<Segment> edges = segments_of(p.outline, static_cast<float>(p.layout.region.x),
                                                 static_cast<float>(p.layout.region.y));
  EXPECT_EQ(p.outline.items.size(), 12u) << name;
  EXPECT_EQ(edges.size(), 12u) << name;
  if (edges.size() != 12) return 1e9;
  const Rgb8Image img = render_frame(cfg, time);
  save_artifact(img, "preview_spine_" + name);

  // Every lit pixel belongs to the spine the preview draws: within half its width (and the
  // pixel's half-diagonal) of one of its lines.
  const double reach = 0.5 * cfg.render.spine_width + 0.75;
  int lit = 0, stray = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (luminance(img, x, y) < 0.5) continue;
      ++lit;
      double d = 1e9;
      for (const Segment& s : edges) d = std::min(d, segment_distance({x + 0.5, y + 0.5}, s.a, s.b));
      stray += d > reach;
    }
  EXPECT_GT(lit, 200) << name;
  EXPECT_EQ(stray, 0) << name << ": lit pixels away from every preview line";

  std::vector<FittedLine> fits;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    fits.push_back(fit_edge(img, edges, e));
    EXPECT_GE(fits.back().pixels, 8) << name << ": edge " << e << " barely visible in the render";
  }
  // The 8 corners are the distinct end points, each shared by 3 edges.
  std::vector<Pt> corners;
  std::vector<std::vector<std::size_t>> at_corner;
  for (std::size_t e = 0; e < edges.size(); ++e)
    for (const Pt& q : {edges[e].a, edges[e].b}) {
      std::size_t k = 0;
      while (k < corners.size() && std::hypot(corners[k].x - q.x, corners[k].y - q.y) > 1e-3) ++k;
      if (k == corners.size()) {
        corners.push_back(q);
        at_corner.emplace_back();
      }
      at_corner[k].push_back(e);
    }
  EXPECT_EQ(corners.size(), 8u) << name;
  double worst = 0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    EXPECT_EQ(at_corner[k].size(), 3u) << name;
    std::vector<FittedLine> lines;
    for (std::size_t e : at_corner[k]) lines.push_back(fits[e]);
    const Pt m = meet(lines);
    const double d = std::hypot(m.x - corners[k].x, m.y - corners[k].y);
    worst = std::max(worst, d);
    EXPECT_LE(d, 1.0) << name << ": corner " << k << " preview (" << corners[k].x << ", " << corners[k].y
                      << ") render (" << m.x << ", " << m.y << ")";
  }
  std::printf("[preview vs spine] %-28s %d lit px, 8 corners within %.3f px of the render\n", name.c_str(), lit, worst);
  return worst;
}

constexpr const char* kBox3d = R"(
[simulation]
name = "spine"
[grid]
resolution = [20, 16, 12]
extent = [[-1.0, 1.0], [-0.8, 0.8], [-0.6, 0.6]]
[render]
enable = true
interval = 1
width = 160
height = 120
axes = true
spine_width = 2.0
time_label = true
[[render.scene]]
field = "N"
alpha = [[0.0, 0.0], [1.0, 0.0]]
)";

TEST(Preview, BoxCornersMatchTheSpineOfTheDefaultView) {
  const Config cfg = load(kBox3d);
  spine_corner_error(cfg, 0.0, "default_view");
}

TEST(Preview, BoxCornersMatchTheSpineOfAPannedPerspectiveCrop) {
  const Config cfg = load(std::string(kBox3d) + R"(
[render.extent]
x1 = [-0.7, 0.6]
x3 = [-0.5, 0.3]
[render.moving_view]
velocity = [0.05, 0.03, 0.02]
start_time = 1.0
[render.camera]
mode = "perspective"
position = [2.6, -2.1, 1.5]
look_at = [0.1, 0.05, -0.05]
fov = 45.0
)");
  const Preview p = build_preview(cfg, 0, 3.0);
  ASSERT_TRUE(p.ok());
  // The framed region is the crop moved by velocity * (3 - 1), and the domain is drawn too.
  EXPECT_NEAR(p.region.lo[0], -0.7 + 0.1, 1e-12);
  EXPECT_NEAR(p.region.hi[2], 0.3 + 0.04, 1e-12);
  EXPECT_EQ(p.context.items.size(), 12u);
  spine_corner_error(cfg, 3.0, "perspective_panned_crop");
}

TEST(Preview, OverlayIsTheRunsFrameOverlay) {
  const Config cfg = load(kBox3d);
  const Preview p = build_preview(cfg, 0, 2.0);
  ASSERT_TRUE(p.ok());
  const CanvasLayout layout = frame_canvas_layout(cfg);
  EXPECT_EQ(p.layout.width, layout.width);
  EXPECT_GT(p.layout.width, cfg.render.width);  // the outside colorbar margin
  const FrameOverlayBuild o = frame_overlay_at(cfg, layout, 2.0);
  EXPECT_EQ(p.overlay, o.list);
  // Gradient (the colormap from its first to its last entry) and the time label are in it.
  const Colormap* map = find_colormap("viridis");
  ASSERT_NE(map, nullptr);
  bool gradient = false, label = false;
  for (const proto::Primitive& item : p.overlay.items) {
    if (const auto* g = std::get_if<proto::Gradient>(&item)) {
      gradient = true;
      ASSERT_EQ(g->colors.size(), static_cast<std::size_t>(cfg.render.n_lut));
      EXPECT_FLOAT_EQ(g->colors.front().r, map->entries.front().r);
      EXPECT_FLOAT_EQ(g->colors.back().g, map->entries.back().g);
    }
    if (const auto* t = std::get_if<proto::Text>(&item)) label = label || t->utf8 == "T = 2.00";
  }
  EXPECT_TRUE(gradient);
  EXPECT_TRUE(label);
}

// A pixel centre inside the closed outlines (even-odd), and its distance to them.
bool inside_outlines(const std::vector<Segment>& segs, Pt p, double* dist) {
  bool in = false;
  double d = 1e9;
  for (const Segment& s : segs) {
    d = std::min(d, segment_distance(p, s.a, s.b));
    if ((s.a.y > p.y) != (s.b.y > p.y) && p.x < s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y)) in = !in;
  }
  *dist = d;
  return in;
}

// The data the slice kernel paints fills exactly the domain outline the preview draws (pixels
// within 1 px of the outline excused); returns the number of pixels compared.
void expect_outline_frames_the_data(const Config& cfg, const proto::DisplayList& domain_outline, const Preview& p,
                                    const std::string& name) {
  const std::vector<Segment> segs = segments_of(domain_outline, static_cast<float>(p.layout.region.x),
                                                static_cast<float>(p.layout.region.y));
  ASSERT_FALSE(segs.empty()) << name;
  const Rgb8Image img = render_frame(cfg, 0.0);
  save_artifact(img, "preview_slice_" + name);
  const auto& bg = cfg.render.background;
  int compared = 0, inside = 0, wrong = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      double d = 0;
      const bool in = inside_outlines(segs, {x + 0.5, y + 0.5}, &d);
      if (d <= 1.0) continue;
      const std::uint8_t* px = &img.pixels[3 * (static_cast<std::size_t>(y) * img.width + x)];
      bool data = false;
      for (int c = 0; c < 3; ++c) data = data || std::abs(px[c] - std::lround(bg[static_cast<std::size_t>(c)] * 255)) > 2;
      ++compared;
      inside += in;
      wrong += data != in;
    }
  std::printf("[preview vs slice] %-28s %d px compared (%d inside), %d disagree\n", name.c_str(), compared, inside, wrong);
  EXPECT_EQ(wrong, 0) << name;
  EXPECT_GT(inside, compared / 10) << name;
  EXPECT_GT(compared - inside, compared / 20) << name;
}

TEST(Preview, FlatSliceDomainRectangleFramesTheData) {
  const Config cfg = load(R"(
[simulation]
name = "flat"
[grid]
resolution = [48, 16]
extent = [[-3.0, 3.0], [-1.0, 1.0]]
[render]
enable = true
interval = 1
width = 120
height = 200
background = [0.2, 0.3, 0.4]
[render.extent]
x1 = [-2.5, 1.0]
[[render.scene]]
field = "N"
colormap = "inferno"
)");
  const Preview p = build_preview(cfg, 0, 0.0);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.mode.mode, RenderMode::flat_slice);
  ASSERT_EQ(p.context.items.size(), 1u);  // the domain, since the region is a crop
  ASSERT_EQ(p.outline.items.size(), 1u);
  expect_outline_frames_the_data(cfg, p.context, p, "flat_crop");
  // The region rectangle spans the full frame width (the window is widened along y).
  const auto& rect = std::get<proto::Polyline>(p.outline.items[0]);
  float x0 = 1e9f, x1 = -1e9f;
  for (const proto::Point& q : rect.points) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
  EXPECT_NEAR(x0, p.layout.region.x, 1e-3);
  EXPECT_NEAR(x1, p.layout.region.x + 120, 1e-3);
}

TEST(Preview, MeridionalWedgeFramesTheData) {
  const std::string base = R"(
[simulation]
name = "wedge"
[grid]
resolution = [40, 32]
extent = [[1.5, 10.0], [0.0, 3.141592653589793]]
[grid.metric]
metric = "qspherical"
qsph_r0 = 0.0
qsph_h = 0.2
[render]
enable = true
interval = 1
width = 128
height = 160
background = [0.1, 0.1, 0.15]
mirror = MIRROR
[[render.scene]]
field = "N"
)";
  for (const bool mirror : {false, true}) {
    std::string text = base;
    text.replace(text.find("MIRROR"), 6, mirror ? "true" : "false");
    const Config cfg = load(text);
    const Preview p = build_preview(cfg, 0, 0.0);
    ASSERT_TRUE(p.ok()) << (p.error ? p.error->key + ": " + p.error->message : "");
    EXPECT_EQ(p.mode.mode, RenderMode::meridional_slice);
    EXPECT_TRUE(p.context.items.empty());  // no crop: the outline is the domain
    // Mirrored over the full theta range: the outer and inner circles; else one closed wedge.
    EXPECT_EQ(p.outline.items.size(), mirror ? 2u : 1u);
    expect_outline_frames_the_data(cfg, p.outline, p, mirror ? "meridional_mirror" : "meridional_half");
  }
}

TEST(Preview, KerrSchildShowsTheHorizonAndTheMirroredCrop) {
  const Config cfg = load(R"(
[simulation]
name = "ks"
[grid]
resolution = [64, 32]
extent = [[1.0, 12.0], [0.0, 3.141592653589793]]
[grid.metric]
metric = "kerr_schild"
ks_a = 0.6
[render]
enable = true
interval = 1
width = 160
height = 160
[render.extent]
x2 = [0.4, 1.2]
[[render.scene]]
field = "N"
)");
  const Preview p = build_preview(cfg, 0, 0.0);
  ASSERT_TRUE(p.ok());
  // Region: two wedges (theta in [0.4, 1.2] and its mirror image); context: the domain disk's
  // two circles and the horizon circle at r = 1 + sqrt(1 - a^2) = 1.8.
  EXPECT_EQ(p.outline.items.size(), 2u);
  ASSERT_EQ(p.context.items.size(), 3u);
  const auto& horizon = std::get<proto::Polyline>(p.context.items[2]);
  float x0 = 1e9f, x1 = -1e9f;
  for (const proto::Point& q : horizon.points) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
  ASSERT_TRUE(p.slice.has_value());
  const double px_per_unit = 160.0 / (p.slice->window.hi[0] - p.slice->window.lo[0]);
  EXPECT_NEAR((x1 - x0) / 2.0, 1.8 * px_per_unit, 0.01 * px_per_unit);
}

TEST(Preview, DomeIsItsInscribedDisk) {
  const Config cfg = load(R"(
[simulation]
name = "dome"
[grid]
resolution = [32, 32]
extent = [[-1.0, 1.0], [-1.0, 1.0]]
[render]
enable = true
interval = 1
resolution = 128
[render.dome]
enable = true
[[render.scene]]
field = "N"
)");
  const Preview p = build_preview(cfg, 0, 0.0);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.layout.width, 128);  // a dome master keeps its colorbar inside
  const std::vector<Segment> segs = segments_of(p.outline);
  ASSERT_GT(segs.size(), 16u);
  for (const Segment& s : segs) {
    const double r = std::hypot(s.a.x - 64.0, s.a.y - 64.0);
    EXPECT_LE(r, 64.0);
    EXPECT_GE(r, 64.0 - cfg.render.spine_width - 0.01);
  }
}

TEST(Preview, InactiveGridsDrawNothing) {
  for (const std::string grid : {"resolution = [64]\nextent = [[0.0, 1.0]]\n",
                                 "resolution = [16, 16, 16]\nextent = [[1.0, 2.0], [0.0, 3.14159], [0.0, 6.28]]\n"
                                 "[grid.metric]\nmetric = \"spherical\"\n"}) {
    const Config cfg = load("[simulation]\nname = \"x\"\n[grid]\n" + grid +
                            "[render]\nenable = true\ninterval = 1\n[[render.scene]]\nfield = \"N\"\n");
    const Preview p = build_preview(cfg, 0, 0.0);
    EXPECT_TRUE(p.ok());
    EXPECT_EQ(p.mode.mode, RenderMode::none);
    EXPECT_FALSE(p.inactive.empty());
    EXPECT_TRUE(p.outline.items.empty() && p.context.items.empty() && p.overlay.items.empty());
  }
}

TEST(Preview, SceneIndexPastTheLastIsAcceptedAndBadCameraNamesItsKey) {
  const Config cfg = load(kBox3d);
  // Past the last scene: accepted for parity with render.py, the geometry and the axes drawn,
  // a warning naming the key, no colorbar.
  const Preview far = build_preview(cfg, 1, 0.0);
  ASSERT_TRUE(far.ok());
  EXPECT_FALSE(far.outline.items.empty());
  ASSERT_FALSE(far.warnings.empty());
  EXPECT_EQ(far.warnings.front().key, "render.scene");
  EXPECT_NE(far.warnings.front().message.find("0 to 0"), std::string::npos) << far.warnings.front().message;
  for (const proto::Primitive& item : far.overlay.items) EXPECT_FALSE(std::holds_alternative<proto::Gradient>(item));
  const Config bad = load(std::string(kBox3d) + "[render.camera]\nposition = [0.0, 0.0, 0.0]\nlook_at = [0.0, 0.0, 0.0]\n");
  const Preview p = build_preview(bad, 0, 0.0);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->key, "render.camera.position");
  EXPECT_TRUE(p.outline.items.empty());
}

TEST(Preview, AnEyeInsideTheBoxDrawsOnlyWhatIsInFront) {
  // Orthographic from the centre looking down +x: the image is a cut at x = 0; the 4 edges
  // along x are cut there and the face at x = -1 (behind the eye) is not drawn.
  const Config cfg = load(std::string(kBox3d) +
                          "[render.camera]\nposition = [0.0, 0.0, 0.0]\nlook_at = [1.0, 0.0, 0.0]\n");
  const Preview p = build_preview(cfg, 0, 0.0);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.outline.items.size(), 8u);
  for (const std::vector<Segment> segs = segments_of(p.outline); const Segment& s : segs)
    for (const Pt& q : {s.a, s.b}) {
      EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
    }
}

// The 3D dome: the region's edges through the fisheye frame what the dome renderer draws. An
// eye below an opaque box sees its near face's edges as the silhouette: every pixel on the
// rim of the rendered blob lies within 1.5 pixels of a preview line (the silhouette passes
// within a pixel of a rim pixel's centre; a ray that grazes the box may also miss its samples
// there).
// A 3D dome run over the box [-1, 1] x [-0.8, 0.8] x [-0.6, 0.6], 160² frames; `camera` goes
// on under [render.camera] (mode = "dome") and holds the rest of the file.
std::string dome_box_toml(const std::string& camera) {
  return R"(
[simulation]
name = "dome3d"
[grid]
resolution = [20, 16, 12]
extent = [[-1.0, 1.0], [-0.8, 0.8], [-0.6, 0.6]]
[render]
enable = true
interval = 1
resolution = 160
[render.camera]
mode = "dome"
)" + camera;
}

TEST(Preview, DomeEdgesFrameTheBoxTheDomeDraws) {
  const Config cfg = load(dome_box_toml(R"(position = [0.2, -0.1, -2.5]
look_at = [0.2, -0.1, 0.0]
dome_radius = 0.0
[render.volume]
samples = 100
[[render.scene]]
field = "N"
min = 0.0
max = 1.0
alpha = [[0.0, 1.0], [1.0, 1.0]]
)"));
  const Preview p = build_preview(cfg, 0, 0.0);
  ASSERT_TRUE(p.ok()) << (p.error ? p.error->message : "");
  ASSERT_TRUE(p.dome_camera);
  const std::vector<Segment> edges = segments_of(p.outline, static_cast<float>(p.layout.region.x),
                                                 static_cast<float>(p.layout.region.y));
  ASSERT_GT(edges.size(), 12u * 8);  // 12 edges of many chords each
  EXPECT_FALSE(p.context.items.empty());  // the rim and the zenith cross
  const Rgb8Image img = render_frame(cfg, 0.0);
  save_artifact(img, "preview_dome3d");
  auto lit = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < img.width && y < img.height && luminance(img, x, y) > 0.2;
  };
  int rim = 0, stray = 0;
  double worst = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (!lit(x, y) || (lit(x - 1, y) && lit(x + 1, y) && lit(x, y - 1) && lit(x, y + 1))) continue;
      ++rim;
      double d = 1e9;
      for (const Segment& s : edges) d = std::min(d, segment_distance({x + 0.5, y + 0.5}, s.a, s.b));
      worst = std::max(worst, d);
      stray += d > 1.5;
    }
  std::printf("[preview vs dome] %d rim px of the rendered box, farthest %.2f px from a preview edge\n", rim, worst);
  EXPECT_GT(rim, 150);
  EXPECT_EQ(stray, 0);
}

// With a far clip the dome samples the box only within dome_radius of the eye, so the outline
// is the box's edges inside that ball and the arcs where its sphere cuts the box's faces. The
// eye sits inside the box, where every direction leaves the box at one point: each outline
// vertex, turned back into its direction, must leave the box no farther than the clip, and
// the arcs must lie on the sphere. A clip sphere that fits inside the box (as in
// examples/dome_3d) leaves the disk's rim as the outline; with the clip off, a box behind
// the eye leaves no outline at all.
TEST(Preview, DomeOutlineStopsAtTheFarClip) {
  const std::string head = dome_box_toml(R"(position = [0.2, -0.1, 0.0]
look_at = [0.2, -0.1, 1.0]
)");
  const std::string tail = R"(
[[render.scene]]
field = "N"
)";
  for (const double R : {1.05, 0.5}) {
    const Config cfg = load(head + "dome_radius = " + std::to_string(R) + "\n" + tail);
    const Preview p = build_preview(cfg, 0, 0.0);
    ASSERT_TRUE(p.ok()) << (p.error ? p.error->message : "");
    ASSERT_TRUE(p.dome_camera);
    const DomeCamera& cam = *p.dome_camera;
    const Box box{{-1.0, -0.8, -0.6}, {1.0, 0.8, 0.6}};
    int vertices = 0, on_sphere = 0, inside = 0;
    double farthest = 0.0;
    for (const Segment& sg : segments_of(p.outline, static_cast<float>(p.layout.region.x),
                                         static_cast<float>(p.layout.region.y)))
      for (const auto& q : {sg.a, sg.b}) {
        const std::optional<Vec3> d = dome_direction(cam, q.x, q.y);
        if (!d) continue;  // on the rim, a float's width outside the disk
        double t_exit = 1e300;
        for (int a = 0; a < 3; ++a)
          if ((*d)[a] != 0.0)
            t_exit = std::min(t_exit, (((*d)[a] > 0.0 ? box.hi[a] : box.lo[a]) - cam.eye[a]) / (*d)[a]);
        ++vertices;
        farthest = std::max(farthest, t_exit / R);
        on_sphere += std::abs(t_exit / R - 1.0) < 0.01;
        inside += t_exit < 0.92 * R;
      }
    std::printf("[preview dome clip] radius %.2f: %d vertices, %d on the sphere, %d well inside, farthest %.4f R\n", R,
                vertices, on_sphere, inside, farthest);
    ASSERT_GT(vertices, 0);
    if (R > 1.0) {
      EXPECT_LE(farthest, 1.01);  // nothing drawn beyond the clip
      EXPECT_GT(on_sphere, 50);   // the arcs on the faces
      EXPECT_GT(inside, 10);      // and parts of the edges that pass within the clip
    } else {
      EXPECT_EQ(p.outline.items.size(), 1u);  // a ball within the box: the disk's rim alone
    }
  }
  // The eye above the box looking up, no clip: nothing of the region is in view.
  std::string away = head;
  away.replace(away.find("position = [0.2, -0.1, 0.0]"), 27, "position = [0.2, -0.1, 3.0]");
  away.replace(away.find("look_at = [0.2, -0.1, 1.0]"), 26, "look_at = [0.2, -0.1, 4.0]");
  const Preview behind = build_preview(load(away + "dome_radius = 0.0\n" + tail), 0, 0.0);
  ASSERT_TRUE(behind.ok()) << (behind.error ? behind.error->message : "");
  EXPECT_TRUE(behind.outline.items.empty());
}

// Every example previews: every camera, the seed lattice where a scene draws lines, and a
// field = "fieldlines" scene with its colorbar rather than a warning.
TEST(Preview, EveryExamplePreviews) {
  int examples = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HELIO_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() != ".toml") continue;
    ++examples;
    const LoadResult r = load_config_file(e.path().string());
    for (const Diagnostic& d : r.diagnostics) ASSERT_NE(d.severity, Severity::error) << format(d, e.path().string());
    for (std::size_t s = 0; s < r.config.render.scenes.size(); ++s) {
      const Preview p = build_preview(r.config, s, 0.0);
      ASSERT_TRUE(p.ok()) << e.path() << ": " << (p.error ? p.error->key + ": " + p.error->message : "");
      EXPECT_FALSE(p.outline.items.empty()) << e.path();
      for (const Diagnostic& d : p.warnings) EXPECT_EQ(d.message.find("not rendered"), std::string::npos) << d.message;
      const bool lines = r.config.render.fieldlines_needed();
      const bool traced = p.mode.mode == RenderMode::meridional_slice || p.mode.mode == RenderMode::volume;  // 2D flat: contours
      EXPECT_EQ(p.seed_count > 0, lines && traced) << e.path() << " scene " << s;
      const bool lines_alone = r.config.render.scenes[s].request.quantity == Quantity::FieldLines;
      if (lines_alone && !r.config.render.fieldlines.color) {
        bool bar = false;
        for (const proto::Primitive& item : p.overlay.items) bar = bar || std::holds_alternative<proto::Gradient>(item);
        EXPECT_TRUE(bar) << e.path() << ": the lines' colorbar";
      }
    }
  }
  EXPECT_GE(examples, 9);
}

}  // namespace
}  // namespace helio::test
