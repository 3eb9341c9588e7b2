#include "sim_side/config/cadence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace helio {
namespace {

Config with(std::uint64_t interval, double interval_time, std::uint64_t out_interval = 0,
            double out_time = -1.0, bool enable = true) {
  Config c;
  c.render.enable = enable;
  c.render.interval = interval;
  c.render.interval_time = interval_time;
  c.simulation.output_interval = out_interval;
  c.simulation.output_interval_time = out_time;
  return c;
}

TEST(CadenceResolve, RenderStepInterval) {
  std::string w;
  const Cadence c = resolve_cadence(with(10, -1.0), &w);
  EXPECT_EQ(c.interval, 10u);
  EXPECT_FALSE(c.interval_time > 0);
  EXPECT_TRUE(c.active());
  EXPECT_TRUE(w.empty());
}

TEST(CadenceResolve, RenderTimeInterval) {
  std::string w;
  const Cadence c = resolve_cadence(with(0, 0.5), &w);
  EXPECT_EQ(c.interval, 0u);
  EXPECT_EQ(c.interval_time, 0.5);
  EXPECT_TRUE(w.empty());
}

TEST(CadenceResolve, RenderCadenceBeatsOutputCadence) {
  const Cadence c = resolve_cadence(with(3, -1.0, 100, 7.0), nullptr);
  EXPECT_EQ(c.interval, 3u);
  const Cadence t = resolve_cadence(with(0, 0.25, 100, 7.0), nullptr);
  EXPECT_EQ(t.interval, 0u);
  EXPECT_EQ(t.interval_time, 0.25);
}

TEST(CadenceResolve, FallsBackToOutputInterval) {
  std::string w;
  const Cadence c = resolve_cadence(with(0, -1.0, 25, -1.0), &w);
  EXPECT_EQ(c.interval, 25u);
  EXPECT_TRUE(w.empty());
}

TEST(CadenceResolve, FallsBackToOutputIntervalTime) {
  std::string w;
  const Cadence c = resolve_cadence(with(0, -1.0, 0, 2.0), &w);
  EXPECT_EQ(c.interval, 0u);
  EXPECT_EQ(c.interval_time, 2.0);
  EXPECT_TRUE(w.empty());
}

TEST(CadenceResolve, NothingSetWarnsOnceWhenEnabled) {
  std::string w;
  const Cadence c = resolve_cadence(with(0, -1.0), &w);
  EXPECT_FALSE(c.active());
  EXPECT_NE(w.find("render.interval"), std::string::npos) << w;
  EXPECT_NE(w.find("output.interval"), std::string::npos) << w;

  std::string quiet;
  EXPECT_FALSE(resolve_cadence(with(0, -1.0, 0, -1.0, false), &quiet).active());
  EXPECT_TRUE(quiet.empty()) << "no warning while rendering is off";
  // No sink: no crash.
  EXPECT_FALSE(resolve_cadence(with(0, -1.0), nullptr).active());
  // A zero time interval is "not set", not a cadence to divide by.
  EXPECT_FALSE(resolve_cadence(with(0, 0.0, 0, 0.0), nullptr).active());
}

TEST(CadenceClock, StepCadence) {
  CadenceClock clock(Cadence{10, -1.0});
  std::vector<std::uint64_t> due;
  for (std::uint64_t step = 0; step <= 35; ++step)
    if (clock.due(step, 0.001 * step)) due.push_back(step);
  EXPECT_EQ(due, (std::vector<std::uint64_t>{0, 10, 20, 30}));
}

TEST(CadenceClock, StepCadenceWinsOverTime) {
  CadenceClock clock(Cadence{4, 0.001});
  EXPECT_FALSE(clock.due(5, 1.0));
  EXPECT_TRUE(clock.due(8, 1.0));
}

// Simulation time accumulates t += dt, so after n steps it is n*dt only up to rounding; the
// frame at each multiple of interval_time must still land on that step, not the next one.
TEST(CadenceClock, TimeCadenceWithAccumulatedTime) {
  const double dt = 0.01, interval = 0.1;  // neither is exact in binary
  CadenceClock clock(Cadence{0, interval});
  double t = 0.0;
  std::vector<int> due;
  for (int step = 0; step <= 1000; ++step) {
    if (clock.due(static_cast<std::uint64_t>(step), t)) due.push_back(step);
    t += dt;
  }
  ASSERT_EQ(due.size(), 101u);
  for (std::size_t k = 0; k < due.size(); ++k) EXPECT_EQ(due[k], static_cast<int>(10 * k));
}

TEST(CadenceClock, TimeCadenceWithStepsThatDoNotDivideTheInterval) {
  // dt = 0.3, interval 1.0: frames at the first step at or past each multiple of 1.0.
  CadenceClock clock(Cadence{0, 1.0});
  std::vector<int> due;
  for (int step = 0; step <= 12; ++step)
    if (clock.due(static_cast<std::uint64_t>(step), 0.3 * step)) due.push_back(step);
  // t = 0, 1.2, 2.1, 3.0, 3.3 -> steps 0, 4, 7, 10 (0.3 * 10 is 3.0000000000000004 or 3)
  EXPECT_EQ(due, (std::vector<int>{0, 4, 7, 10}));
}

TEST(CadenceClock, FirstCallIsDueAndAJumpGivesOneFrame) {
  CadenceClock clock(Cadence{0, 1.0});
  EXPECT_TRUE(clock.due(0, 3.4));  // a restart mid-run renders at once
  EXPECT_FALSE(clock.due(1, 3.9));
  EXPECT_TRUE(clock.due(2, 7.5));  // several intervals skipped: one frame, not a burst
  EXPECT_FALSE(clock.due(3, 7.6));
  EXPECT_TRUE(clock.due(4, 8.0));
}

TEST(CadenceClock, InactiveOrBadTimeNeverDueAndNeverDivides) {
  CadenceClock none(Cadence{});
  CadenceClock zero(Cadence{0, 0.0});
  CadenceClock time(Cadence{0, 1.0});
  for (std::uint64_t step = 0; step < 5; ++step) {
    EXPECT_FALSE(none.due(step, static_cast<double>(step)));
    EXPECT_FALSE(zero.due(step, static_cast<double>(step)));
  }
  EXPECT_FALSE(time.due(0, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(time.due(0, std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(time.due(1, 0.0));
}

}  // namespace
}  // namespace helio
