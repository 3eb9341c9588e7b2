// The daemon's limits (CompositorOptions): each one acts, says so in a log line, counts in
// the "stopped" line, and leaves the daemon serving the sessions within them.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/daemon_for_tests.hpp"
#include "proto/pixel_codec.hpp"

namespace helio {
namespace {

using namespace std::chrono_literals;
using testing::DaemonThread;
using testing::wait_until;

proto::SessionBegin begin(std::uint64_t id, std::uint32_t ranks, std::uint32_t side) {
  proto::SessionBegin s;
  s.session_id = id;
  s.simulation_name = "sim" + std::to_string(id);
  s.output_folder = "out";
  s.sim_ranks = ranks;
  s.region_width = s.canvas_width = side;
  s.region_height = s.canvas_height = side;
  proto::SceneInfo sc;
  sc.prefix = "f_";
  s.scenes = {sc};
  return s;
}

// An opaque grey tile of rank r covering w x h pixels of a side x side region.
proto::Tile tile(std::uint64_t id, std::uint64_t cycle, std::uint32_t r, std::uint32_t side, std::uint32_t w,
                 std::uint32_t h) {
  proto::Tile t;
  t.session_id = id;
  t.cycle = cycle;
  t.sim_rank = t.order_position = r;
  t.canvas_width = t.canvas_height = side;
  t.box = {0, 0, w, h};
  std::vector<float> px(4u * w * h, 0.5f);
  for (std::size_t i = 3; i < px.size(); i += 4) px[i] = 1;
  proto::encode_pixels(px.data(), std::size_t{w} * h, t.encoding, t.pixels);
  return t;
}

proto::FrameOverlay overlay(std::uint64_t id, std::uint64_t cycle) {
  proto::FrameOverlay o;
  o.session_id = id;
  o.cycle = cycle;
  return o;
}

std::string frame(const DaemonThread& d, std::uint64_t id, std::uint64_t cycle) {
  char name[32];
  std::snprintf(name, sizeof name, "f_%08llu.png", static_cast<unsigned long long>(cycle));
  return d.frame(name, "sim" + std::to_string(id));
}

bool has(const std::string& log, const std::string& text) { return log.find(text) != std::string::npos; }

// The stopped line holds each count; `what` is the text after the number.
bool counted(const std::string& log, std::uint64_t n, const std::string& what) {
  return has(log, " " + std::to_string(n) + " " + what);
}

// A tile longer than the largest legal tile of its session (an 8x8 rgba8 region: 113 + 256
// bytes) is refused from its header; a legal one of the same session still makes its frame.
TEST(DaemonLimits, TileLongerThanItsSessionAllowsIsRefusedUndecoded) {
  DaemonThread d("limits-oversize");
  d.send(begin(1, 1, 8));
  d.send(tile(1, 1, 0, 64, 64, 64));  // a tile of a 64x64 canvas: 16 KiB of payload
  d.send(tile(1, 2, 0, 8, 8, 8));
  d.send(overlay(1, 2));
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(frame(d, 1, 2)); }, 10s)) << d.log();
  EXPECT_EQ(d.stop(), 0);
  const std::string log = d.log();
  EXPECT_TRUE(has(log, "rejected tile message of 16497 bytes for session 1: its largest legal tile (8x8 rgba8) is 369 bytes"))
      << log;
  EXPECT_FALSE(has(log, "is not the session's region")) << "refused before decoding: " << log;
  EXPECT_TRUE(counted(log, 1, "tile(s) over their session's size")) << log;
  EXPECT_FALSE(std::filesystem::exists(frame(d, 1, 1)));
}

// Beyond --max-sessions a begin is refused (and its frames never made); the open sessions
// are served, and once one ends a new one is admitted.
TEST(DaemonLimits, SessionsBeyondTheLimitAreRefused) {
  CompositorOptions o;
  o.max_sessions = 2;
  o.end_grace_s = 0.1;
  DaemonThread d("limits-sessions", o);
  for (std::uint64_t id : {1, 2, 3}) d.send(begin(id, 1, 8));
  for (std::uint64_t id : {1, 2, 3}) {
    d.send(tile(id, 1, 0, 8, 8, 8));
    d.send(overlay(id, 1));
  }
  // Two writer threads: session 2's frame may land before session 1's.
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(frame(d, 1, 1)) && std::filesystem::exists(frame(d, 2, 1)); },
                         10s))
      << d.log();
  proto::SessionEnd end;
  end.session_id = 1;
  d.send(end);
  ASSERT_TRUE(wait_until([&] { return has(d.log(), "session 1 finished"); }, 10s)) << d.log();
  d.send(begin(4, 1, 8));
  d.send(tile(4, 1, 0, 8, 8, 8));
  d.send(overlay(4, 1));
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(frame(d, 4, 1)); }, 10s)) << d.log();
  EXPECT_EQ(d.stop(), 0);
  const std::string log = d.log();
  EXPECT_FALSE(std::filesystem::exists(frame(d, 3, 1))) << log;
  EXPECT_TRUE(has(log, "rejected session begin 3: 2 sessions are already open (--max-sessions 2)")) << log;
  EXPECT_TRUE(counted(log, 1, "session(s) refused (--max-sessions)")) << log;
}

// --max-frames counts per session: one session's backlog forces out its own oldest frame,
// never another session's.
TEST(DaemonLimits, FramesInFlightAreLimitedPerSession) {
  CompositorOptions o;
  o.max_frames_in_flight = 2;
  o.frame_timeout_s = 30;
  DaemonThread d("limits-frames", o);
  d.send(begin(1, 2, 8));
  d.send(begin(2, 2, 8));
  d.send(tile(2, 1, 0, 8, 8, 8));  // session 2: one frame waiting for rank 1
  for (std::uint64_t c : {1, 2, 3}) d.send(tile(1, c, 0, 8, 8, 8));  // session 1: three
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(frame(d, 1, 1)); }, 10s)) << d.log();
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(std::filesystem::exists(frame(d, 1, 2)));
  EXPECT_FALSE(std::filesystem::exists(frame(d, 2, 1))) << "another session's frame is not forced out";
  EXPECT_EQ(d.stop(), 0);
  const std::string log = d.log();
  EXPECT_TRUE(has(log, "INCOMPLETE (more than 2 frames in flight in session 1)")) << log;
  EXPECT_TRUE(counted(log, 1, "frame(s) written early (--max-frames)")) << log;
  EXPECT_TRUE(std::filesystem::exists(frame(d, 2, 1))) << "written at the stop";
}

// --max-fragment-mib 1: session 2 (128x128 tiles, 256 KiB decoded each) waits with three
// frames; a fourth makes room by giving up session 2's oldest, not session 1's small frame.
// A piece bigger than the whole budget is refused outright.
TEST(DaemonLimits, FragmentMemoryGivesUpTheBiggestSessionsOldestFrame) {
  CompositorOptions o;
  o.max_fragment_bytes = 1u << 20;
  o.frame_timeout_s = 30;
  DaemonThread d("limits-memory", o);
  d.send(begin(1, 2, 8));
  d.send(begin(2, 2, 128));
  d.send(begin(3, 1, 512));
  d.send(tile(1, 1, 0, 8, 8, 8));
  for (std::uint64_t c = 1; c <= 3; ++c) d.send(tile(2, c, 0, 128, 128, 128));
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(std::filesystem::exists(frame(d, 2, 1))) << "three fit (with session 1's 1 KiB)";
  d.send(tile(2, 4, 0, 128, 128, 128));
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(frame(d, 2, 1)); }, 10s)) << d.log();
  d.send(tile(3, 1, 0, 512, 512, 512));  // 4 MiB decoded
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(std::filesystem::exists(frame(d, 1, 1)));
  EXPECT_FALSE(std::filesystem::exists(frame(d, 2, 2)));
  EXPECT_EQ(d.stop(), 0);
  const std::string log = d.log();
  EXPECT_TRUE(has(log, "session 2 cycle 1 scene 0 given up early to stay within --max-fragment-mib")) << log;
  EXPECT_TRUE(has(log, "INCOMPLETE (memory budget)")) << log;
  EXPECT_TRUE(has(log, "alone exceed --max-fragment-mib")) << log;
  EXPECT_TRUE(counted(log, 1, "frame(s) cut and 1 piece(s) refused for memory")) << log;
  EXPECT_FALSE(std::filesystem::exists(frame(d, 3, 1)));
}

// Pieces of sessions not yet begun get a quarter of the budget: beyond it the oldest make
// room for the newest, and the session that does begin is served.
TEST(DaemonLimits, HoldForSessionsNotYetBegunIsBounded) {
  CompositorOptions o;
  o.max_fragment_bytes = 4u << 20;  // the hold: 1 MiB, four 128x128 tiles
  DaemonThread d("limits-hold", o);
  for (std::uint64_t c = 1; c <= 10; ++c) d.send(tile(9, c, 0, 128, 128, 128));
  d.send(begin(1, 1, 8));
  d.send(tile(1, 1, 0, 8, 8, 8));
  d.send(overlay(1, 1));
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(frame(d, 1, 1)); }, 10s)) << d.log();
  EXPECT_EQ(d.stop(), 0);
  const std::string log = d.log();
  EXPECT_TRUE(has(log, "the hold for pieces of sessions not yet begun is full: 1 of its oldest piece(s) dropped")) << log;
  EXPECT_TRUE(counted(log, 6, "piece(s) refused for memory")) << log;
}

TEST(DaemonLimits, ZeroLimitsAreRefusedByName) {
  CompositorOptions o;
  o.max_sessions = 0;
  EXPECT_NE(check_options(o).find("--max-sessions"), std::string::npos);
  o = {};
  o.max_fragment_bytes = 1000;
  EXPECT_NE(check_options(o).find("--max-fragment-mib"), std::string::npos);
  o = {};
  o.receive_queue = 0;
  EXPECT_NE(check_options(o).find("--queue"), std::string::npos);
}

}  // namespace
}  // namespace helio
