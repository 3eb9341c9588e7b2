#include "sim_side/fieldlines/fieldline_tracer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace helio {
namespace {


// An analytic field in the box [-1, 1]^3 with a constant step.
struct BoxField : LineField {
  std::function<Vec3(const Vec3&)> f;
  double h = 0.02;
  bool inside(const Vec3& p) const override {
    for (double c : p)
      if (!(c >= -1.0 && c <= 1.0)) return false;
    return true;
  }
  Vec3 value(const Vec3& p) const override { return f(p); }
  double step(const Vec3&) const override { return h; }
};

bool all_finite(const FieldLine& l) {
  for (const Vec3& p : l.points)
    for (double c : p)
      if (!std::isfinite(c)) return false;
  return true;
}

TEST(FieldLineTracer, StraightLineEndsOnBothFacesOfTheBox) {
  BoxField f;
  f.f = [](const Vec3&) { return Vec3{1.0, 0.5, 0.0}; };
  const FieldLine l = trace_line(f, {0.0, 0.0, 0.0}, {});
  ASSERT_GE(l.points.size(), 3u);
  EXPECT_EQ(l.stop_forward, LineStop::boundary);
  EXPECT_EQ(l.stop_backward, LineStop::boundary);
  // Ends on x = -1 and x = +1 (y = x / 2 stays inside), within the bisection's precision.
  EXPECT_NEAR(l.points.front()[0], -1.0, 1e-9);
  EXPECT_NEAR(l.points.back()[0], 1.0, 1e-9);
  for (const Vec3& p : l.points) EXPECT_NEAR(p[1], 0.5 * p[0], 1e-12);
  EXPECT_NEAR(l.length, 2.0 * std::hypot(1.0, 0.5), 1e-9);
}

TEST(FieldLineTracer, CircleClosesAfterOneTurn) {
  BoxField f;
  f.f = [](const Vec3& p) { return Vec3{-p[1], p[0], 0.0}; };
  const double R = 0.5;
  const FieldLine l = trace_line(f, {R, 0.0, 0.0}, {});
  EXPECT_TRUE(l.closed);
  EXPECT_EQ(l.stop_forward, LineStop::loop);
  EXPECT_EQ(l.points.front(), l.points.back());
  // One turn: the length of the circle (the polygon is a hair shorter), not two.
  EXPECT_NEAR(l.length, 2.0 * std::numbers::pi * R, 2.0 * f.h);
  EXPECT_LE(l.points.size(), static_cast<std::size_t>(2.0 * std::numbers::pi * R / f.h) + 3);
  for (const Vec3& p : l.points) EXPECT_NEAR(std::hypot(p[0], p[1]), R, 1e-7);
}

TEST(FieldLineTracer, StepAndLengthCapsBoundTheLine) {
  BoxField f;
  f.f = [](const Vec3& p) { return Vec3{-p[1], p[0], 0.0}; };
  TraceLimits lim;
  lim.max_steps = 10;
  const FieldLine a = trace_line(f, {0.5, 0.0, 0.0}, lim);
  EXPECT_EQ(a.points.size(), 21u);  // 10 each way plus the seed
  EXPECT_EQ(a.stop_forward, LineStop::steps);
  EXPECT_EQ(a.stop_backward, LineStop::steps);
  lim.max_steps = 4000;
  lim.max_length = 0.105;  // 5 steps and a quarter
  const FieldLine b = trace_line(f, {0.5, 0.0, 0.0}, lim);
  EXPECT_EQ(b.stop_forward, LineStop::length);
  EXPECT_NEAR(b.length, 2.0 * 0.105, 1e-12);
  EXPECT_EQ(b.points.size(), 2u * 6u + 1u);
}

TEST(FieldLineTracer, NullStopsTheLineWithoutCrossing) {
  BoxField f;
  f.f = [](const Vec3& p) { return Vec3{p[0], -p[1], 0.0}; };  // X-point at the origin
  // On the separatrix y = 0 the backward direction runs straight into the null.
  const FieldLine l = trace_line(f, {0.5, 0.0, 0.0}, {});
  ASSERT_TRUE(all_finite(l));
  EXPECT_TRUE(l.stop_backward == LineStop::null || l.stop_backward == LineStop::turn)
      << line_stop_name(l.stop_backward);
  for (const Vec3& p : l.points) EXPECT_GE(p[0], -f.h);
  EXPECT_LT(l.points.size(), 200u);
}

TEST(FieldLineTracer, ReversalAcrossTheLineStopsIt) {
  BoxField f;
  // B_x flips sign at y = 0 with no normal component: a line on the sheet has no direction,
  // a line crossing it is turned back.
  f.f = [](const Vec3& p) { return Vec3{p[1] > 0 ? 1.0 : -1.0, -0.2 * p[1], 0.0}; };
  const FieldLine l = trace_line(f, {0.0, 0.3, 0.0}, {});
  ASSERT_TRUE(all_finite(l));
  for (const Vec3& p : l.points) EXPECT_GE(p[1], -f.h);
  EXPECT_LT(l.points.size(), 500u);
}

TEST(FieldLineTracer, SeedOutsideOrAtANullGivesNoSegment) {
  BoxField f;
  f.f = [](const Vec3&) { return Vec3{0.0, 0.0, 0.0}; };
  EXPECT_LE(trace_line(f, {0.0, 0.0, 0.0}, {}).points.size(), 1u);
  f.f = [](const Vec3&) { return Vec3{1.0, 0.0, 0.0}; };
  EXPECT_TRUE(trace_line(f, {2.0, 0.0, 0.0}, {}).points.empty());
  EXPECT_TRUE(trace_line(f, {NAN, 0.0, 0.0}, {}).points.empty());
  f.f = [](const Vec3&) { return Vec3{NAN, 0.0, 0.0}; };
  EXPECT_LE(trace_line(f, {0.0, 0.0, 0.0}, {}).points.size(), 1u);
}

TEST(SeedLattice, SpacingGrowsToStayWithinTheCap) {
  const SeedLattice l = make_seed_lattice({0, 0, 0}, {1, 1, 1}, 3, 0.01, 4096);
  EXPECT_TRUE(l.capped);
  EXPECT_LE(l.count(), 4096);
  EXPECT_GE(l.count(), 4096 / 4);  // widened only as far as needed
  EXPECT_EQ(l.requested_count, 100 * 100 * 100);  // what the log line says was asked for
  const SeedLattice u = make_seed_lattice({0, 0, 0}, {2, 1, 0}, 2, 0.25, 4096);
  EXPECT_FALSE(u.capped);
  EXPECT_EQ(u.requested_count, u.count());
  EXPECT_EQ(u.n[0], 8);
  EXPECT_EQ(u.n[1], 4);
  EXPECT_EQ(u.n[2], 1);
  EXPECT_DOUBLE_EQ(u.seed(0, 0, 0)[0], 0.125);
  EXPECT_EQ(make_seed_lattice({0, 0, 0}, {1, 1, 1}, 3, 0.0, 10).count(), 0);
  EXPECT_EQ(make_seed_lattice({0, 0, 0}, {1, 1, 1}, 3, NAN, 10).count(), 0);
}

TEST(TraceLines, SeedsOnAnExistingLineAreSkipped) {
  BoxField f;
  f.f = [](const Vec3&) { return Vec3{1.0, 0.0, 0.0}; };
  const SeedLattice l = make_seed_lattice({-1, -1, -1}, {1, 1, 1}, 3, 0.25, 4096);
  const LineSet s = trace_lines(f, l, {}, 1 << 20);
  // One line per (y, z) row of the lattice: every other seed of its row lies on it.
  EXPECT_EQ(s.lines.size(), static_cast<std::size_t>(l.n[1] * l.n[2]));
  EXPECT_EQ(s.seeds, l.count());
  EXPECT_EQ(s.seeds_skipped, l.count() - static_cast<std::int64_t>(s.lines.size()));
}

TEST(TraceLines, PointBudgetStopsTracing) {
  BoxField f;
  f.f = [](const Vec3& p) { return Vec3{-p[1], p[0], 0.1}; };
  const SeedLattice l = make_seed_lattice({-1, -1, -1}, {1, 1, 1}, 3, 0.1, 4096);
  const LineSet s = trace_lines(f, l, {}, 500);
  EXPECT_TRUE(s.point_budget_hit);
  EXPECT_LT(s.points, 500 + 2 * 4000 + 1);
  EXPECT_LT(s.seeds, l.count());
}

}  // namespace
}  // namespace helio
