// Where field-line tracing is hard: nulls, reversals, loops, lines leaving and re-entering,
// the spherical axis, the inner boundary inside a horizon, a zero field, NaN / Inf cells, the
// seed cap. Each case asserts a safe, bounded result: every point finite and inside the
// domain, no jump across the outside, each line within its step and length caps, the whole
// frame within the point budget and quick, and the frame free of garbage.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim_side/geometry/camera.hpp"
#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/fieldlines/fieldline_geometry.hpp"
#include "sim_side/fieldlines/line_fields.hpp"
#include "sim_side/geometry/region.hpp"
#include "tests/fieldlines_support.hpp"
#include "tests/vector_source.hpp"

namespace helio::test {
namespace {

using Clock = std::chrono::steady_clock;

struct Traced3D {
  std::shared_ptr<const CoarseField> field;
  FrameLines lines;
  MetricGeometry grid;
  double step = 0.0, seconds = 0.0;
};

Traced3D trace3d(const std::function<Vec3(const Vec3&)>& f, FieldLinesConfig cfg = {}, std::int64_t n = 32) {
  Traced3D t;
  t.grid = make_grid(Metric::minkowski, {n, n, n}, {{-1, 1}, {-1, 1}, {-1, 1}});
  AnalyticVectorSource src(t.grid, f);
  const CellBox all = whole(t.grid);
  const auto t0 = Clock::now();
  const CoarseBuild cb = build_coarse_field(src, VectorField::B, t.grid, cfg.bin, std::span<const CellBox>(&all, 1),
                                            MPI_COMM_NULL);
  EXPECT_TRUE(cb.field) << cb.error;
  t.field = cb.field;
  const Box box = domain_box(t.grid);
  const CameraBuild cam = make_camera(CameraConfig{}, box, 128, 128);
  t.lines = trace_volume_lines(*cb.field, t.grid, box, camera_pixel_world(cam.camera, box), cfg);
  t.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  t.step = CartesianLineField(*cb.field, t.grid, cfg.step_frac).step({});
  return t;
}

// The safety contract shared by every case.
void expect_safe(const LineSet& set, const LineField& domain, double step, const FieldLinesConfig& cfg,
                 double max_length, double seconds, const std::string& name) {
  std::int64_t points = 0;
  for (const FieldLine& l : set.lines) {
    ASSERT_GE(l.points.size(), 2u) << name;
    EXPECT_LE(l.points.size(), static_cast<std::size_t>(2 * cfg.max_steps + 1)) << name;
    EXPECT_LE(l.length, 2.0 * max_length + 1e-9) << name;
    ASSERT_EQ(l.strength.size(), l.points.size()) << name;
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const Vec3& p = l.points[i];
      for (double c : p) ASSERT_TRUE(std::isfinite(c)) << name;
      EXPECT_TRUE(std::isfinite(l.strength[i])) << name;
      EXPECT_TRUE(domain.inside(p)) << name << " point outside the domain";
      // Consecutive points are a step apart at most (a loop's closing segment: 1.5 steps).
      if (i > 0) {
        EXPECT_LE(norm(p - l.points[i - 1]), (l.closed && i + 1 == l.points.size() ? 1.5 : 1.0001) * step)
            << name << ": a jump";
      }
    }
    points += static_cast<std::int64_t>(l.points.size());
  }
  EXPECT_EQ(points, set.points) << name;
  EXPECT_LE(set.points, kMaxLinePoints + 2 * cfg.max_steps + 1) << name;
  EXPECT_LT(seconds, 3.0) << name;
  std::int64_t closed = 0;
  for (const FieldLine& l : set.lines) closed += l.closed;
  std::printf("[fieldlines failure] %-34s %4zu lines, %7lld points, %3lld closed, %6.3f s\n", name.c_str(),
              set.lines.size(), static_cast<long long>(set.points), static_cast<long long>(closed), seconds);
}

void expect_safe3d(const Traced3D& t, const FieldLinesConfig& cfg, const std::string& name) {
  const CartesianLineField lf(*t.field, t.grid, cfg.step_frac);
  expect_safe(t.lines.set, lf, t.step, cfg, cfg.max_length * box_diagonal(domain_box(t.grid)), t.seconds, name);
}

TEST(FieldLinesFailure, XTypeNull) {
  const FieldLinesConfig cfg;
  const Traced3D t = trace3d([](const Vec3& p) { return Vec3{p[0], -p[1], 0.0}; }, cfg);
  expect_safe3d(t, cfg, "X-type null line (x, -y, 0)");
  EXPECT_GT(t.lines.set.lines.size(), 10u);
  // Hyperbolas x y = const: no line crosses a separatrix.
  for (const FieldLine& l : t.lines.set.lines) {
    const Vec3& s = l.points[l.points.size() / 2];
    for (const Vec3& p : l.points) {
      EXPECT_GE(p[0] * s[0], -t.step * 1.01);
      EXPECT_GE(p[1] * s[1], -t.step * 1.01);
    }
  }
}

TEST(FieldLinesFailure, PointNullOfARadialSpine) {
  const FieldLinesConfig cfg;
  const Traced3D t = trace3d([](const Vec3& p) { return Vec3{p[0], p[1], -2.0 * p[2]}; }, cfg);
  expect_safe3d(t, cfg, "point null (x, y, -2z)");
  EXPECT_GT(t.lines.set.lines.size(), 10u);
}

TEST(FieldLinesFailure, OTypeLoopsCloseAfterOneTurn) {
  const FieldLinesConfig cfg;
  const Traced3D t = trace3d([](const Vec3& p) { return Vec3{-p[1], p[0], 0.0}; }, cfg);
  expect_safe3d(t, cfg, "O-type loops (-y, x, 0)");
  int closed = 0;
  for (const FieldLine& l : t.lines.set.lines) {
    if (!l.closed) {
      // Not closed: its circle leaves the box, so both ends are on the boundary.
      EXPECT_EQ(l.stop_forward, LineStop::boundary);
      continue;
    }
    ++closed;
    const double R = std::hypot(l.points[0][0], l.points[0][1]);
    EXPECT_NEAR(l.length, 2.0 * std::numbers::pi * R, 2.0 * t.step);  // one turn, not several
  }
  EXPECT_GT(closed, 5);
}

TEST(FieldLinesFailure, CurrentSheetReversal) {
  const FieldLinesConfig cfg;
  // B_x reverses across a sheet thinner than a coarse cell, with a weak normal component.
  const Traced3D t = trace3d([](const Vec3& p) { return Vec3{std::tanh(p[1] / 0.02), 0.05, 0.1}; }, cfg);
  expect_safe3d(t, cfg, "current sheet tanh(y / 0.02)");
  const Traced3D u = trace3d([](const Vec3& p) { return Vec3{std::tanh(p[1] / 0.02), 0.0, 0.0}; }, cfg);
  expect_safe3d(u, cfg, "pure reversal, null sheet");
}

TEST(FieldLinesFailure, LinesLeavingAndReenteringTheDomain) {
  const FieldLinesConfig cfg;
  // Circles about (0, 1.5): arcs enter through the top face and leave through it again.
  const Traced3D t = trace3d([](const Vec3& p) { return Vec3{-(p[1] - 1.5), p[0], 0.0}; }, cfg);
  expect_safe3d(t, cfg, "circles about a centre outside");
  for (const FieldLine& l : t.lines.set.lines) {
    EXPECT_FALSE(l.closed);
    EXPECT_EQ(l.stop_forward, LineStop::boundary);
    EXPECT_EQ(l.stop_backward, LineStop::boundary);
  }
}

TEST(FieldLinesFailure, ZeroFieldDrawsNothing) {
  const FieldLinesConfig cfg;
  const Traced3D t = trace3d([](const Vec3&) { return Vec3{0.0, 0.0, 0.0}; }, cfg);
  expect_safe3d(t, cfg, "zero field");
  EXPECT_TRUE(t.lines.set.lines.empty());
  EXPECT_EQ(t.field->max_magnitude, 0.0);
}

TEST(FieldLinesFailure, NonFiniteCellsAreLeftOutAndCounted) {
  FieldLinesConfig cfg;
  // NaN in a slab of cells and +-Inf in a few more, in different components.
  int poisoned = 0;
  const MetricGeometry g = make_grid(Metric::minkowski, {32, 32, 32}, {{-1, 1}, {-1, 1}, {-1, 1}});
  auto f = [](const Vec3& p) {
    Vec3 v{1.0, 0.3 * p[0], 0.2};
    if (std::abs(p[2] - 0.1) < 0.06) v[1] = NAN;          // one layer of cells (z centre 0.09375)
    if (std::abs(p[0] + 0.5) < 0.03 && p[1] > 0.5) v[2] = INFINITY;
    if (std::abs(p[0] - 0.53) < 0.03 && p[1] < -0.5) v[0] = -INFINITY;
    return v;
  };
  for (std::int64_t k = 0; k < 32; ++k)
    for (std::int64_t j = 0; j < 32; ++j)
      for (std::int64_t i = 0; i < 32; ++i) {
        const Vec3 v = f(physical_from_code(g, Vec3{i + 0.5, j + 0.5, k + 0.5}));
        poisoned += !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]));
      }
  const Traced3D t = trace3d(f, cfg);
  EXPECT_GT(poisoned, 1024);
  EXPECT_EQ(t.field->non_finite_cells, poisoned);
  for (float v : t.field->values) ASSERT_TRUE(std::isfinite(v));
  expect_safe3d(t, cfg, "NaN slab and Inf cells");
  EXPECT_GT(t.lines.set.lines.size(), 10u);
}

TEST(FieldLinesFailure, SeedCapWidensTheLattice) {
  FieldLinesConfig cfg;
  cfg.seed_px = 0.5;  // a seed every half pixel: far too many
  cfg.seed_max = 300;
  const Traced3D t = trace3d([](const Vec3& p) { return Vec3{1.0, 0.2 * p[2], -0.2 * p[1]}; }, cfg);
  EXPECT_TRUE(t.lines.lattice.capped);
  EXPECT_LE(t.lines.lattice.count(), 300);
  EXPECT_GE(t.lines.lattice.count(), 100);
  EXPECT_LE(t.lines.set.seeds, 300);
  expect_safe3d(t, cfg, "seed_max 300 at seed_px 0.5");
}

TEST(FieldLinesFailure, StepAndLengthCapsHoldOnLongLines) {
  FieldLinesConfig cfg;
  cfg.max_steps = 50;
  const Traced3D t = trace3d([](const Vec3& p) { return Vec3{-p[1], p[0], 0.01}; }, cfg);
  expect_safe3d(t, cfg, "max_steps 50");
  cfg.max_steps = 4000;
  cfg.max_length = 0.2;
  const Traced3D u = trace3d([](const Vec3& p) { return Vec3{-p[1], p[0], 0.001}; }, cfg);
  expect_safe3d(u, cfg, "max_length 0.2 diagonals");
}

// Meridional cases go through the whole 2D path, frame included.
struct Meridional {
  LineSliceFrame frame;
  double seconds = 0.0;
};

Meridional meridional(Metric metric, std::vector<std::array<double, 2>> extent, double spin,
                      std::function<Vec3(const Vec3&)> f) {
  LineSliceCase c;
  c.grid.metric = metric;
  c.grid.resolution = {96, 64};
  c.grid.extent = std::move(extent);
  c.grid.ks_a = spin;
  c.render.width = 192;
  c.render.height = 192;
  c.render.fieldlines.seed_px = 12;
  c.render.fieldlines.color = std::array<double, 3>{1.0, 1.0, 1.0};
  c.field = std::move(f);
  const auto t0 = Clock::now();
  Meridional m;
  m.frame = render_line_slice(c, {whole(c.grid)});
  m.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return m;
}

void expect_safe_meridional(const Meridional& m, const std::string& name) {
  const FieldLinesConfig cfg;
  // The field only matters for inside(); any coarse field of the right grid will do.
  CoarseField dummy;
  dummy.grid = make_coarse_grid(m.frame.geometry, cfg.bin);
  const MeridionalLineField lf(dummy, m.frame.geometry, cfg.step_frac);
  double step = 0.0;
  for (const FieldLine& l : m.frame.lines.lines.set.lines)
    for (std::size_t i = 1; i < l.points.size(); ++i) step = std::max(step, lf.step(l.points[i - 1]));
  expect_safe(m.frame.lines.lines.set, lf, step, cfg, 1e300, m.seconds, name);
  for (const FieldLine& l : m.frame.lines.lines.set.lines)
    for (const Vec3& p : l.points) EXPECT_GE(p[0], 0.0) << name;
}

TEST(FieldLinesFailure, LinesRunningIntoTheSphericalAxis) {
  // B = -X_hat: horizontal lines towards the axis, where they must end (X = 0), not cross.
  const Meridional m = meridional(Metric::spherical, {{1.0, 10.0}, {0.0, std::numbers::pi}}, 0.0, [](const Vec3& p) {
    return Vec3{-std::sin(p[1]), -std::cos(p[1]), 0.0};
  });
  expect_safe_meridional(m, "towards the axis, -X");
  int at_axis = 0;
  for (const FieldLine& l : m.frame.lines.lines.set.lines) at_axis += std::abs(l.points.back()[0]) < 1e-6;
  EXPECT_GT(at_axis, 5);
  // Along the axis: B = Z_hat, the lines next to it stay straight and bounded.
  const Meridional v = meridional(Metric::spherical, {{1.0, 10.0}, {0.0, std::numbers::pi}}, 0.0, [](const Vec3& p) {
    return Vec3{std::cos(p[1]), -std::sin(p[1]), 0.0};
  });
  expect_safe_meridional(v, "along the axis, Z");
}

TEST(FieldLinesFailure, InnerBoundaryInsideTheHorizon) {
  // Kerr-Schild a = 0.9 (horizon r = 1.44) with the grid from r = 1.2: a monopole's lines
  // run through the horizon and end on the inner boundary.
  const Meridional m = meridional(Metric::kerr_schild, {{1.2, 10.0}, {0.0, std::numbers::pi}}, 0.9,
                                  [](const Vec3& p) { return Vec3{1.0 / (p[0] * p[0]), 0.0, 0.0}; });
  expect_safe_meridional(m, "monopole through the horizon");
  int inner = 0;
  for (const FieldLine& l : m.frame.lines.lines.set.lines)
    inner += std::abs(std::hypot(l.points.front()[0], l.points.front()[1]) - 1.2) < 1e-6;
  EXPECT_GT(inner, 5);
}

TEST(FieldLinesFailure, ZeroAndNonFiniteMeridionalFieldsDrawNoGarbage) {
  const Meridional z = meridional(Metric::spherical, {{1.0, 10.0}, {0.0, std::numbers::pi}}, 0.0,
                                  [](const Vec3&) { return Vec3{0.0, 0.0, 0.0}; });
  expect_safe_meridional(z, "zero field (meridional)");
  EXPECT_TRUE(z.frame.lines.lines.set.lines.empty());
  for (std::uint8_t v : z.frame.frame.pixels) ASSERT_EQ(v, 0) << "a zero field draws nothing";
  const Meridional n = meridional(Metric::spherical, {{1.0, 10.0}, {0.0, std::numbers::pi}}, 0.0, [](const Vec3& p) {
    const double r = p[0], th = p[1];
    if (r > 4.0 && r < 4.5) return Vec3{NAN, INFINITY, 0.0};
    return Vec3{2.0 * std::cos(th) / (r * r * r), std::sin(th) / (r * r * r), 0.0};
  });
  expect_safe_meridional(n, "dipole with a NaN shell");
  EXPECT_GT(n.frame.non_finite_cells, 0);
  EXPECT_GT(n.frame.lines.lines.set.lines.size(), 3u);
}

}  // namespace
}  // namespace helio::test
