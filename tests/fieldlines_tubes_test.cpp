// Field-line tubes in the 3D ray-march:
//  - traced through a uniform and a helical field, the drawn tubes lie on the analytic lines
//    (every tube pixel within the radius plus a pixel of one; every pixel on an analytic line
//    drawn);
//  - the kernel equals the double-precision tube reference within 1 LSB;
//  - tubes hide and are hidden by the volume (an opaque slab between two lines);
//  - rendered over 1, 4 and 8 blocks, alone and inside a volume, the frames agree within 1 LSB
//    on the rgba16f wire (rgba8: M + 2 for M tiles along a ray, the fringes being translucent);
//  - under the dome camera, the same against the reference and over 8 and 27 blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/fieldlines/fieldline_geometry.hpp"
#include "sim_side/fieldlines/fieldline_segments.hpp"
#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/fieldlines/line_strength.hpp"
#include "sim_side/fieldlines/line_style.hpp"
#include "tests/reference/tube_reference.hpp"
#include "tests/vector_source.hpp"
#include "sim_side/render/scene_renderer.hpp"
#include "tests/dome_scene.hpp"
#include "tests/support/transparent_bricks.hpp"
#include "tests/volume_scene.hpp"

namespace helio::test {
namespace {


struct TubeCase {
  VolumeScene scene;  // grid (its field: the volume scalar), camera, frame, transfer function
  std::function<Vec3(const Vec3&)> field;
  FieldLinesConfig lines;
  bool volume = false;  // the tubes inside the scene's volume, or alone
};

struct TubeFrame {
  Rgb8Image frame;
  FrameLines lines;
  std::vector<float> strength;  // global fine |B|
  VolumeView view;
  MetricGeometry grid;
  LineStyle style;
  std::string error;
};

// What both marches take for the tubes of `c` over `boxes`: the lines traced (or given), the
// fine |B| per block and globally, the style, and the blocks marched (the volume's, or |B| for
// the tubes alone). Filled in place: `tubes` and `blocks` point into it.
struct TubeInputs {
  FrameLines lines;
  std::vector<ScalarBlock> strength, volume;
  std::vector<float> global_strength;
  LineStyle style;
  VolumeTubes tubes;
  std::vector<const ScalarBlock*> blocks;
};

void prepare_tubes(TubeInputs& in, const TubeCase& c, const MetricGeometry& grid, const std::vector<CellBox>& boxes,
                   const Box& region, double pixel_world, const std::vector<FieldLine>* given_lines = nullptr) {
  const VolumeScene& sc = c.scene;
  AnalyticVectorSource src(grid, c.field ? c.field : [](const Vec3&) { return Vec3{1.0, 0.0, 0.0}; });
  const CoarseBuild cb = build_coarse_field(src, VectorField::B, grid, c.lines.bin, boxes, MPI_COMM_NULL);
  EXPECT_TRUE(cb.field) << cb.error;
  if (given_lines) in.lines.set.lines = *given_lines;
  else in.lines = trace_volume_lines(*cb.field, grid, region, pixel_world, c.lines);
  HaloExchange halo(boxes, sc.field.box, 3, MPI_COMM_NULL);
  std::string err;
  EXPECT_TRUE(prepare_line_strength(VectorField::B, src, halo, 3, in.strength, &err)) << err;
  in.global_strength = make_field(sc.field.box, 3, [&](double x, double y, double z) {
                         return norm(src.field(physical_from_code(grid, Vec3{x, y, z})));
                       }).values;
  const auto range = line_color_range(c.lines, in.lines.set);
  in.style = make_line_style(c.lines, range.first, range.second, 256, &err);
  in.tubes.lines = in.lines.set.lines;
  in.tubes.style = in.style;
  in.tubes.radius_px = c.lines.tube_px;
  in.tubes.volume = c.volume;
  if (c.volume) in.volume = make_blocks(sc.field, boxes);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    in.tubes.strength.push_back(&in.strength[i]);
    in.blocks.push_back(c.volume ? &in.volume[i] : &in.strength[i]);
  }
}

std::array<float, 3> background_of(const VolumeScene& sc) {
  return {static_cast<float>(sc.background[0]), static_cast<float>(sc.background[1]),
          static_cast<float>(sc.background[2])};
}

TubeFrame render_tubes(const TubeCase& c, const std::vector<CellBox>& boxes,
                       const std::vector<FieldLine>* given_lines = nullptr, WireFormat wire = WireFormat::rgba8) {
  TubeFrame out;
  const VolumeScene& sc = c.scene;
  out.grid = sc.grid();
  out.view = sc.view();
  TubeInputs in;
  prepare_tubes(in, c, out.grid, boxes, out.view.region, camera_pixel_world(out.view.camera, out.view.region),
                given_lines);
  out.lines = in.lines;
  out.strength = in.global_strength;
  out.style = in.style;
  const std::vector<Rgba> lut = build_lut(*find_colormap(sc.colormap), sc.ramp, sc.n_lut);
  VolumeRenderer renderer(volume_runtime());
  VolumeFrame f = renderer.render(out.view, out.grid, in.blocks, lut, make_normalization(sc.min, sc.max, sc.log), wire,
                                  visibility(sc, boxes, out.view.camera), &in.tubes);
  out.error = f.error;
  EXPECT_TRUE(f.ok()) << f.error;
  out.frame = composite(f.tiles, static_cast<std::uint32_t>(sc.width), static_cast<std::uint32_t>(sc.height),
                        background_of(sc));
  return out;
}

TubeCase base_case(std::function<Vec3(const Vec3&)> field) {
  TubeCase c;
  c.scene.field = make_field(CellBox{{0, 0, 0}, {48, 48, 48}}, 3, [](double, double, double) { return 0.0; });
  c.scene.width = c.scene.height = 160;
  c.field = std::move(field);
  c.lines.bin = 4;
  c.lines.seed_px = 20;
  c.lines.tube_px = 2.0;
  c.lines.color = std::array<double, 3>{1.0, 1.0, 1.0};
  return c;
}

bool drawn(const Rgb8Image& im, int x, int y) {
  const std::size_t at = 3 * (static_cast<std::size_t>(y) * im.width + x);
  return im.pixels[at] || im.pixels[at + 1] || im.pixels[at + 2];
}

struct LineFigures {
  double max_offset = 0.0;  // px beyond the tube radius, over drawn pixels
  std::int64_t drawn = 0, on_line = 0, missed = 0;
};

// Drawn pixels against analytic polylines (world, inside the region), in screen space: with
// an orthographic camera a ray's distance to a point is the point's projected distance.
LineFigures against_analytic(const TubeFrame& f, const std::vector<std::vector<Vec3>>& analytic, double tube_px) {
  const Camera& cam = f.view.camera;
  const double ds = volume_step(f.view);
  const double pw = cam.ortho_height / cam.height;
  std::vector<LineSegment> segs;
  std::vector<std::uint8_t> near_region_edge;
  for (const auto& line : analytic)
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Projection a = project(cam, line[i]), b = project(cam, line[i + 1]);
      segs.push_back({{a.px, a.py, 0.0}, {b.px, b.py, 0.0}});
      // Within a radius and a step of the region's faces a hit may fall outside the samples.
      double edge = 1e300;
      for (int ax = 0; ax < 3; ++ax)
        edge = std::min({edge, line[i][ax] - f.view.region.lo[ax], f.view.region.hi[ax] - line[i][ax]});
      near_region_edge.push_back(edge < tube_px * pw + 2.0 * ds);
    }
  BucketGrid g;
  g.cell = {8.0, 8.0, 1.0};
  g.n = {(cam.width + 7) / 8, (cam.height + 7) / 8, 1};
  const double reach = tube_px + 3.0;
  const SegmentBuckets b = bucket_segments(segs, g, {reach, reach, 0.0});
  LineFigures out;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double qx = x + 0.5, qy = y + 0.5;
      const std::size_t cell = static_cast<std::size_t>(x / 8 + g.n[0] * (y / 8));
      double d = 1e300;
      bool edge = false;
      for (std::uint32_t it = b.offsets[cell]; it < b.offsets[cell + 1]; ++it) {
        const float* s = b.segments.data() + 8 * b.items[it];
        const double ax = s[4] - s[0], ay = s[5] - s[1], len2 = ax * ax + ay * ay;
        const double t = len2 > 0 ? std::clamp(((qx - s[0]) * ax + (qy - s[1]) * ay) / len2, 0.0, 1.0) : 0.0;
        const double di = std::hypot(qx - s[0] - t * ax, qy - s[1] - t * ay);
        if (di < d) {
          d = di;
          edge = false;
          for (std::size_t k = 0; k < segs.size(); ++k)  // find which analytic segment this is
            if (static_cast<float>(segs[k].a[0]) == s[0] && static_cast<float>(segs[k].a[1]) == s[1]) {
              edge = near_region_edge[k];
              break;
            }
        }
      }
      const bool on = drawn(f.frame, x, y);
      if (on) {
        ++out.drawn;
        out.max_offset = std::max(out.max_offset, d - tube_px);
      }
      if (d <= 0.5 * tube_px && !edge) {
        ++out.on_line;
        out.missed += !on;
      }
    }
  return out;
}

// The analytic line through a traced line's middle point, sampled finely inside the region.
std::vector<Vec3> analytic_line(const Vec3& p0, const std::function<Vec3(const Vec3&, double)>& along, const Box& region,
                                double step) {
  std::vector<Vec3> out;
  auto inside = [&](const Vec3& p) {
    for (int a = 0; a < 3; ++a)
      if (p[a] < region.lo[a] || p[a] > region.hi[a]) return false;
    return true;
  };
  std::vector<Vec3> back;
  for (double s = 0.0; s > -20.0; s -= step) {
    const Vec3 p = along(p0, s);
    if (!inside(p)) break;
    back.push_back(p);
  }
  out.assign(back.rbegin(), back.rend());
  for (double s = step; s < 20.0; s += step) {
    const Vec3 p = along(p0, s);
    if (!inside(p)) break;
    out.push_back(p);
  }
  return out;
}

TEST(FieldLinesTubes, UniformFieldTubesLieOnTheAnalyticLines) {
  const Vec3 b{1.0, 0.5, 0.25};
  const TubeCase c = base_case([&](const Vec3&) { return b; });
  const TubeFrame f = render_tubes(c, {c.scene.field.box});
  ASSERT_TRUE(f.error.empty());
  const Vec3 u = normalized(b);
  std::vector<std::vector<Vec3>> analytic;
  for (const FieldLine& l : f.lines.set.lines)
    analytic.push_back(analytic_line(l.points[l.points.size() / 2], [&](const Vec3& p, double s) { return p + s * u; },
                                     f.view.region, 0.01));
  const LineFigures m = against_analytic(f, analytic, c.lines.tube_px);
  std::printf("[fieldlines tubes] uniform B, %zu lines, %lld px drawn: farthest %.2f px beyond the tube radius; "
              "%lld / %lld on-line px drawn\n",
              f.lines.set.lines.size(), static_cast<long long>(m.drawn), m.max_offset,
              static_cast<long long>(m.on_line - m.missed), static_cast<long long>(m.on_line));
  EXPECT_GT(f.lines.set.lines.size(), 20u);
  EXPECT_GT(m.drawn, 2000);
  EXPECT_LE(m.max_offset, 1.0);
  EXPECT_EQ(m.missed, 0);
  save_artifact(f.frame, "fieldlines_tubes_uniform");
}

TEST(FieldLinesTubes, HelicalFieldTubesLieOnTheAnalyticHelices) {
  const double c0 = 0.3;
  TubeCase c = base_case([&](const Vec3& p) { return Vec3{-p[1], p[0], c0}; });
  c.lines.max_length = 1.0;  // a few turns each
  const TubeFrame f = render_tubes(c, {c.scene.field.box});
  ASSERT_TRUE(f.error.empty());
  std::vector<std::vector<Vec3>> analytic;
  for (const FieldLine& l : f.lines.set.lines) {
    const Vec3 p = l.points[l.points.size() / 2];
    const double R = std::hypot(p[0], p[1]), phi0 = std::atan2(p[1], p[0]);
    const double speed = std::hypot(R, c0);  // arc length per radian
    analytic.push_back(analytic_line(
        p,
        [&](const Vec3&, double s) {
          const double u = s / speed;
          return Vec3{R * std::cos(phi0 + u), R * std::sin(phi0 + u), p[2] + c0 * u};
        },
        f.view.region, 0.01));
  }
  const LineFigures m = against_analytic(f, analytic, c.lines.tube_px);
  std::printf("[fieldlines tubes] helix (-y, x, 0.3), %zu lines, %lld px drawn: farthest %.2f px beyond the tube "
              "radius; %lld / %lld on-line px drawn\n",
              f.lines.set.lines.size(), static_cast<long long>(m.drawn), m.max_offset,
              static_cast<long long>(m.on_line - m.missed), static_cast<long long>(m.on_line));
  EXPECT_GT(m.drawn, 2000);
  EXPECT_LE(m.max_offset, 1.0);
  // Analytic lines run on past where a traced one stopped at max_length: those pixels are
  // not drawn by design, so only most on-line pixels must be.
  EXPECT_GT(m.on_line - m.missed, m.on_line / 2);
  save_artifact(f.frame, "fieldlines_tubes_helix");
}

reference::TubeRefImage reference_of(const TubeFrame& f, const TubeCase& c) {
  reference::TubeRefScene rs;
  rs.lines = f.lines.set.lines;
  rs.strength = f.strength;
  rs.cells = c.scene.field.box.n;
  rs.domain = c.scene.domain();
  rs.region = f.view.region;
  rs.ds = volume_step(f.view);
  rs.radius_px = c.lines.tube_px;
  rs.colormap = f.style.mono ? nullptr : find_colormap(c.lines.colormap);
  rs.norm = f.style.norm;
  if (f.style.mono) rs.mono = {(*f.style.mono)[0], (*f.style.mono)[1], (*f.style.mono)[2]};
  rs.background = c.scene.background;
  return reference::render_tube_reference(ref_camera(f.view.camera), rs);
}

TEST(FieldLinesTubes, TubesMatchTheReference) {
  for (bool perspective : {false, true}) {
    TubeCase c = base_case([](const Vec3& p) { return Vec3{-p[1] + 0.2, p[0], 0.4 + 0.3 * p[2] * p[2]}; });
    c.lines.color.reset();
    c.lines.colormap = "inferno";
    c.scene.background = {0.1, 0.1, 0.2};
    if (perspective) c.scene.camera.mode = CameraMode::perspective;
    const TubeFrame f = render_tubes(c, {c.scene.field.box});
    const reference::TubeRefImage r = reference_of(f, c);
    int worst = 0;
    std::int64_t hits = 0, ties = 0, diff = 0;
    for (std::size_t p = 0; p < r.hit.size(); ++p) {
      hits += r.hit[p];
      if (r.ambiguous[p]) {
        ++ties;
        continue;
      }
      int w = 0;
      for (int ch = 0; ch < 3; ++ch) w = std::max(w, std::abs(int(f.frame.pixels[3 * p + ch]) - int(r.rgb8[3 * p + ch])));
      worst = std::max(worst, w);
      diff += w > 0;
    }
    std::printf("[fieldlines tubes] kernel vs reference (%s): %lld tube px, max %d LSB over the rest "
                "(%lld px differ), %lld tie px left out\n",
                perspective ? "perspective" : "orthographic", static_cast<long long>(hits), worst,
                static_cast<long long>(diff), static_cast<long long>(ties));
    EXPECT_GT(hits, 1500);
    EXPECT_LE(worst, 1);
    EXPECT_LT(ties, hits / 20);
  }
}

TEST(FieldLinesTubes, TubesHideAndAreHiddenByTheVolume) {
  for (const bool preintegrate : {false, true}) {
  // Camera on +z looking down; an opaque slab |z| < 0.1 over x < 0 only; line A above it
  // (z = 0.5, y = 0.4), line B below it (z = -0.5, y = -0.4), both along x.
  TubeCase c = base_case(nullptr);
  c.scene.preintegrate = preintegrate;
  c.scene.field = make_field(CellBox{{0, 0, 0}, {48, 48, 48}}, 3, [](double x, double, double z) {
    const double wz = (z / 48.0) * 2.0 - 1.0, wx = (x / 48.0) * 2.0 - 1.0;
    return std::abs(wz) < 0.1 && wx < 0.0 ? 1.0 : 0.0;
  });
  c.scene.ramp = {{0.0, 0.0}, {0.5, 0.0}, {0.6, 1.0}, {1.0, 1.0}};
  c.scene.colormap = "viridis";  // the slab shows viridis' top: yellow
  c.scene.camera.position = std::array<double, 3>{0.0, 0.0, 5.0};
  c.scene.camera.look_at = std::array<double, 3>{0.0, 0.0, 0.0};
  c.scene.camera.up = std::array<double, 3>{0.0, 1.0, 0.0};
  c.scene.camera.ortho_height = 2.2;
  c.volume = true;
  c.lines.color = std::array<double, 3>{1.0, 0.0, 1.0};  // magenta, unlike anything in viridis
  FieldLine a, b;
  for (int i = 0; i <= 40; ++i) {
    a.points.push_back({-1.0 + i * 0.05, 0.4, 0.5});
    b.points.push_back({-1.0 + i * 0.05, -0.4, -0.5});
  }
  a.strength.assign(a.points.size(), 1.0f);
  b.strength = a.strength;
  const std::vector<FieldLine> lines{a, b};
  const TubeFrame f = render_tubes(c, {c.scene.field.box}, &lines);
  auto magenta = [&](double wx, double wy) {
    const Projection p = project(f.view.camera, {wx, wy, 0.0});
    const std::size_t at = 3 * (static_cast<std::size_t>(p.py) * f.frame.width + static_cast<std::size_t>(p.px));
    return f.frame.pixels[at] > 100 && f.frame.pixels[at + 1] < 60 && f.frame.pixels[at + 2] > 100;
  };
  int a_left = 0, a_right = 0, b_left = 0, b_right = 0, n_left = 0, n_right = 0;
  for (int i = -18; i <= 18; ++i) {
    const double wx = 0.05 * i;
    if (std::abs(wx) < 0.1) continue;  // the slab's edge
    (wx < 0 ? n_left : n_right) += 1;
    (wx < 0 ? a_left : a_right) += magenta(wx, 0.4);
    (wx < 0 ? b_left : b_right) += magenta(wx, -0.4);
  }
  std::printf("[fieldlines tubes] occlusion%s: line in front of the slab seen at %d + %d points, line behind it "
              "at %d (behind the slab) + %d (clear of it)\n",
              preintegrate ? " (pre-integrated)" : "", a_left, a_right, b_left, b_right);
  EXPECT_EQ(a_left, n_left);    // in front of the slab: drawn over it
  EXPECT_EQ(a_right, n_right);
  EXPECT_EQ(b_left, 0);         // behind the slab: hidden
  EXPECT_EQ(b_right, n_right);  // beside it: visible
  }
}

// Tubes are surfaces, not strings of beads: along a straight line of short segments tilted
// towards the camera the brightness on the axis is constant (the segments' joints show no
// bands, no holes, no speckles), and across a line lying square to the view every pixel holds
// the analytic coverage clamp(1/2 + (R - d) / px) times the headlight shading of a cylinder, so
// the silhouette is anti-aliased rather than stair-stepped.
TEST(FieldLinesTubes, TubesAreSmoothAlongAndAntiAliasedAcross) {
  TubeCase c = base_case(nullptr);
  c.scene.camera.position = std::array<double, 3>{0.0, 0.0, 5.0};
  c.scene.camera.look_at = std::array<double, 3>{0.0, 0.0, 0.0};
  c.scene.camera.up = std::array<double, 3>{0.0, 1.0, 0.0};
  c.scene.camera.ortho_height = 2.2;
  c.lines.tube_px = 2.5;
  FieldLine square, tilted;
  for (int i = 0; i <= 32; ++i) square.points.push_back({-0.8 + i * 0.05, 0.3, 0.0});
  for (int i = 0; i <= 70; ++i) tilted.points.push_back({-0.7 + i * 0.02, -0.4, -0.7 + i * 0.02});
  square.strength.assign(square.points.size(), 1.0f);
  tilted.strength.assign(tilted.points.size(), 1.0f);
  const std::vector<FieldLine> lines{square, tilted};
  const TubeFrame f = render_tubes(c, {c.scene.field.box}, &lines);
  ASSERT_TRUE(f.error.empty());
  const Camera& cam = f.view.camera;
  const double px = cam.ortho_height / cam.height, R = c.lines.tube_px;  // R in pixels
  ASSERT_GT(R * px, 0.5 * volume_step(f.view));                      // not widened to ds / 2
  auto value = [&](int x, int y) { return int(f.frame.pixels[3 * (static_cast<std::size_t>(y) * f.frame.width + x)]); };
  // Along the tilted line: the row of pixels nearest its projected axis, clear of its ends.
  const Projection t0 = project(cam, tilted.points.front()), t1 = project(cam, tilted.points.back());
  int lo = 255, hi = 0, along = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      if (std::abs(cy - t0.py) > 0.5 || cx < std::min(t0.px, t1.px) + 3 * R || cx > std::max(t0.px, t1.px) - 3 * R)
        continue;
      lo = std::min(lo, value(x, y)), hi = std::max(hi, value(x, y));
      ++along;
    }
  // Across the square line: coverage times shading, from the pixel's distance to the axis.
  const Projection s0 = project(cam, square.points.front()), s1 = project(cam, square.points.back());
  int worst = 0, fringe = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const double dist = std::abs(cy - s0.py);
      if (dist > R + 1.0 || cx < s0.px + 2 * R || cx > s1.px - 2 * R) continue;
      const double alpha = std::clamp(0.5 + (R - dist), 0.0, 1.0);
      const double q = dist / R;
      const double shade = 0.45 + 0.55 * (q < 1.0 ? std::sqrt(1.0 - q * q) : 0.0);
      const int expect = static_cast<int>(std::lround(255.0 * alpha * shade));
      worst = std::max(worst, std::abs(value(x, y) - expect));
      fringe += value(x, y) > 0 && value(x, y) < 115;  // partly covered, dimmer than any full pixel
    }
  std::printf("[fieldlines tubes] tilted line: %d px on its axis span %d..%d; square line: worst %d LSB from the "
              "analytic coverage x shading, %d fringe px\n",
              along, lo, hi, worst, fringe);
  EXPECT_GT(along, 50);
  EXPECT_LE(hi - lo, 2);
  EXPECT_LE(worst, 2);
  EXPECT_GT(fringe, 100);
}

// The volume renderer's contract (tests/volume_seamless_test.cpp): <= 1 LSB on the rgba16f
// wire; on rgba8 each tile along a ray adds up to 1 LSB (M + 2 for M tiles). Tubes alone
// follow the same rule: their anti-aliased fringes are translucent. early_term_alpha = 1 keeps every block's march to the
// single-block rule (a block only sees its own alpha).
void expect_tubes_seamless(TubeCase c, const std::string& name) {
  c.scene.early_term_alpha = 1.0;
  const CellBox g = c.scene.field.box;
  const std::vector<std::vector<CellBox>> splits{
      {g},
      split_at(g, {{{g.n[0] * 41 / 100}, {g.n[1] / 2 + 3}, {}}}),
      split_at(g, {{{g.n[0] * 37 / 100}, {g.n[1] * 55 / 100}, {g.n[2] * 29 / 100}}})};
  const int crossing[] = {1, 3, 4};  // most blocks a ray crosses
  const TubeFrame one = render_tubes(c, splits[0], nullptr, WireFormat::rgba16f);
  const TubeFrame one8 = render_tubes(c, splits[0]);
  for (std::size_t s = 1; s < splits.size(); ++s) {
    const TubeFrame many = render_tubes(c, splits[s], nullptr, WireFormat::rgba16f);
    const TubeFrame many8 = render_tubes(c, splits[s]);
    const ImageDiff d = compare(one.frame, many.frame), d8 = compare(one8.frame, many8.frame);
    std::printf("[fieldlines seamless] %-34s %zu blocks vs 1: rgba16f %s | rgba8 %s\n", name.c_str(), splits[s].size(),
                d.summary().c_str(), d8.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << name;
    EXPECT_LE(d8.max_lsb, crossing[s] + 2) << name;
  }
}

TEST(FieldLinesTubes, SeamlessOverBlocks) {
  TubeCase alone = base_case([](const Vec3& p) { return Vec3{-p[1] + 0.2, p[0], 0.4 + 0.3 * p[2] * p[2]}; });
  alone.lines.color.reset();
  expect_tubes_seamless(alone, "tubes alone (by |B|)");
  TubeCase in = alone;
  in.scene.field = gaussian_blobs(48);
  in.volume = true;
  expect_tubes_seamless(in, "tubes inside a volume");
  in.scene.camera.mode = CameraMode::perspective;
  expect_tubes_seamless(in, "tubes inside a volume, perspective");
  // Pre-integrated, the march stops at a tube's sample as point sampling does: the segments
  // up to it, then the tube.
  in.scene.preintegrate = true;
  expect_tubes_seamless(in, "tubes in a pre-integrated volume, persp");
}

// --- under the 3D dome camera ------------------------------------------------------------

// The tubes of `c` under a dome camera, rendered over `boxes` by the dome renderer and merged
// by depth as the compositor does (early termination off, as for the seams above).
struct DomeTubeFrame {
  Rgb8Image frame;
  std::vector<proto::Tile> tiles;  // the blocks' fragments
  FrameLines lines;
  std::vector<float> strength;  // global fine |B|
  DomeView view;
  LineStyle style;
};

DomeTubeFrame render_dome_tubes(const TubeCase& c, const CameraConfig& camera, const std::vector<CellBox>& boxes,
                                WireFormat wire = WireFormat::rgba16f, bool skip_empty = true) {
  DomeTubeFrame out;
  const VolumeScene& sc = c.scene;
  const MetricGeometry grid = sc.grid();
  const DomeCameraBuild cb = make_dome_camera(camera, sc.domain(), sc.width, sc.width);
  EXPECT_FALSE(cb.error.has_value()) << (cb.error ? cb.error->message : "");
  out.view.camera = cb.camera;
  set_march_view(out.view, sc);
  out.view.early_term_alpha = 1.0;
  out.view.skip_empty = skip_empty;
  TubeInputs in;
  prepare_tubes(in, c, grid, boxes, out.view.region, dome_pixel_world(cb.camera, out.view.region));
  out.lines = in.lines;
  out.strength = in.global_strength;
  out.style = in.style;
  DomeRenderer renderer(volume_runtime());
  DomeFrame f = renderer.render(out.view, grid, in.blocks, build_lut(*find_colormap(sc.colormap), sc.ramp, sc.n_lut),
                                make_normalization(sc.min, sc.max, sc.log), wire, &in.tubes);
  EXPECT_TRUE(f.ok()) << f.error;
  out.frame = composite(f.tiles, static_cast<std::uint32_t>(sc.width), static_cast<std::uint32_t>(sc.width),
                        background_of(sc));
  out.tiles = std::move(f.tiles);
  return out;
}

CameraConfig dome_camera(double fov, double radius, std::array<double, 3> eye, std::array<double, 3> look_at) {
  CameraConfig cam;
  cam.mode = CameraMode::dome;
  cam.dome_fov = fov;
  cam.dome_radius = radius;
  cam.position = eye;
  cam.look_at = look_at;
  return cam;
}

// Under the dome the tubes are what the double reference draws with the fisheye's rays and
// pixel: the hemisphere from inside the box with a clip radius, and the full sphere from an
// eye off-centre without one.
TEST(FieldLinesTubes, DomeTubesMatchTheReference) {
  TubeCase c = base_case([](const Vec3& p) { return Vec3{-p[1] + 0.2, p[0], 0.4 + 0.3 * p[2] * p[2]}; });
  c.lines.color.reset();
  c.lines.colormap = "inferno";
  c.lines.seed_px = 20;
  c.scene.width = 128;
  c.scene.samples = 200;
  c.scene.background = {0.1, 0.1, 0.2};
  // (seed_px: the full sphere's pixel is wider, so its seeds are spaced wider)
  for (const auto& [cam, seed_px] : {std::pair{dome_camera(180.0, 0.9, {0.05, -0.1, 0.0}, {0.05, -0.1, 1.0}), 20.0},
                                     std::pair{dome_camera(360.0, 0.0, {0.23, -0.31, 0.12}, {0.9, 0.2, 0.8}), 8.0}}) {
    c.lines.seed_px = seed_px;
    const DomeTubeFrame f = render_dome_tubes(c, cam, {c.scene.field.box});
    reference::TubeRefScene rs;
    rs.lines = f.lines.set.lines;
    rs.strength = f.strength;
    rs.cells = c.scene.field.box.n;
    rs.domain = c.scene.domain();
    rs.region = f.view.region;
    rs.ds = dome_step(f.view);
    rs.radius_px = c.lines.tube_px;
    rs.colormap = find_colormap(c.lines.colormap);
    rs.norm = f.style.norm;
    rs.background = c.scene.background;
    reference::DomeRefCamera rc;
    rc.eye = f.view.camera.eye;
    rc.zenith = f.view.camera.zenith;
    rc.right = f.view.camera.right;
    rc.up = f.view.camera.up;
    rc.fov_deg = f.view.camera.fov_deg;
    rc.clip_radius = f.view.camera.clip_radius;
    rc.size = c.scene.width;
    reference::MarchRefScene ms;
    set_march_reference(ms, c.scene);
    const reference::TubeRefImage r = reference::render_tube_reference(rc, rs, reference::dome_ref_lattice(rc, ms).k_clip);
    int worst = 0;
    std::int64_t hits = 0, ties = 0;
    for (std::size_t p = 0; p < r.hit.size(); ++p) {
      hits += r.hit[p];
      if (r.ambiguous[p]) {
        ++ties;
        continue;
      }
      for (int ch = 0; ch < 3; ++ch)
        worst = std::max(worst, std::abs(int(f.frame.pixels[3 * p + ch]) - int(r.rgb8[3 * p + ch])));
    }
    std::printf("[fieldlines dome tubes] fov %.0f, clip %.2f: %zu lines, %lld tube px, max %d LSB against the "
                "reference, %lld tie px left out\n",
                cam.dome_fov, f.view.camera.clip_radius, f.lines.set.lines.size(), static_cast<long long>(hits), worst,
                static_cast<long long>(ties));
    EXPECT_GT(hits, 1500);
    EXPECT_LE(worst, 1);
    EXPECT_LT(ties, hits / 20);
    save_artifact(f.frame, std::string("fieldlines_dome_tubes_") + (cam.dome_fov > 180 ? "360" : "180"));
  }
}

// The dome's tube scenes: the lines of a swirling field, seeds 14 pixels apart, 200 samples;
// alone or inside a volume of blobs.
TubeCase dome_tube_case(int width, bool volume) {
  TubeCase c = base_case([](const Vec3& p) { return Vec3{-p[1] + 0.2, p[0], 0.4 + 0.3 * p[2] * p[2]}; });
  c.lines.color.reset();
  c.lines.seed_px = 14;
  c.scene.width = width;
  c.scene.samples = 200;
  if (volume) {
    c.scene.field = gaussian_blobs(48);
    c.volume = true;
  }
  return c;
}

// Split into 8 and 27 blocks, merged by depth, the dome's tubes (alone, inside a volume, and
// in a pre-integrated one) equal the one-block dome within 1 LSB on the default wire.
TEST(FieldLinesTubes, DomeTubesSeamlessOverBlocks) {
  const TubeCase alone = dome_tube_case(128, false);
  const TubeCase in = dome_tube_case(128, true);
  TubeCase pre = in;
  pre.scene.preintegrate = true;
  const CameraConfig cam = dome_camera(360.0, 0.0, {0.23, -0.31, 0.12}, {0.9, 0.2, 0.8});
  const CellBox g = alone.scene.field.box;
  const std::vector<std::vector<CellBox>> splits{split_at(g, {{{29}, {17}, {26}}}),
                                                 split_at(g, {{{11, 30}, {16, 33}, {7, 29}}})};
  for (const auto& [name, c] : {std::pair{"alone", alone}, std::pair{"inside a volume", in},
                                std::pair{"in a pre-integrated volume", pre}}) {
    const DomeTubeFrame one = render_dome_tubes(c, cam, {g});
    for (const auto& boxes : splits) {
      const DomeTubeFrame many = render_dome_tubes(c, cam, boxes);
      const ImageDiff d = compare(one.frame, many.frame);
      std::printf("[fieldlines dome seamless] tubes %-26s %zu blocks vs 1: %s\n", name, boxes.size(),
                  d.summary().c_str());
      EXPECT_LE(d.max_lsb, 1) << name << ", " << boxes.size() << " blocks";
    }
  }
}

// With tubes the dome's point samples run between the tubes' events; skipping leaves out the
// runs in transparent bricks, and the fragments stay the same bytes (both wires, 1 and 27
// blocks, tubes inside a volume of blobs with empty space around them).
TEST(FieldLinesTubes, DomeTubesSkippingChangesNoBit) {
  const TubeCase c = dome_tube_case(96, true);
  const VolumeScene& sc = c.scene;
  EXPECT_GT(transparent_bricks(sc.field, sc.ramp, make_normalization(sc.min, sc.max, sc.log)), 0)
      << "the scene has nothing to skip";
  const CameraConfig cam = dome_camera(360.0, 0.0, {0.23, -0.31, 0.12}, {0.9, 0.2, 0.8});
  const CellBox g = sc.field.box;
  for (const auto& boxes : {std::vector<CellBox>{g}, split_at(g, {{{11, 30}, {16, 33}, {7, 29}}})})
    for (WireFormat wire : {WireFormat::rgba8, WireFormat::rgba16f}) {
      const DomeTubeFrame on = render_dome_tubes(c, cam, boxes, wire, true);
      const DomeTubeFrame off = render_dome_tubes(c, cam, boxes, wire, false);
      ASSERT_EQ(on.tiles.size(), off.tiles.size());
      EXPECT_GT(on.lines.set.lines.size(), 0u);
      for (std::size_t t = 0; t < on.tiles.size(); ++t) {
        EXPECT_EQ(on.tiles[t].box, off.tiles[t].box) << boxes.size() << " blocks, tile " << t;
        EXPECT_TRUE(on.tiles[t].pixels == off.tiles[t].pixels) << boxes.size() << " blocks, tile " << t;
      }
    }
}

// The run's dome scenes trace and draw the lines (they drew none before, silently).
TEST(FieldLinesTubes, TheDomeScenesDrawLines) {
  FrameKind kind;
  kind.mode = RenderMode::volume;
  kind.dome = true;
  kind.composite = proto::CompositeMode::abuffer;
  EXPECT_TRUE(make_scene_renderer(kind, volume_runtime())->draws_lines());
}

}  // namespace
}  // namespace helio::test
