// The daemon loop as the embedded mode runs it: one rank (MPI_COMM_SELF, so no MPI calls and
// no MPI_Init needed), inproc endpoints, on a thread of this test, stopped by the flag.
#include "compositor/daemon.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/support/daemon_for_tests.hpp"
#include "compositor/png_reader.hpp"
#include "proto/tap_header.hpp"
#include "proto/pixel_codec.hpp"
#include "proto/token.hpp"

namespace helio {
namespace {

using namespace std::chrono_literals;

using testing::wait_until;
using Embedded = testing::DaemonThread;

std::map<std::string, std::string> text_of(const std::string& path) {
  std::map<std::string, std::string> m;
  const PngReadResult r = read_png(path);
  for (const PngText& t : r.image.text) m[t.key] = t.value;
  return m;
}

proto::SessionBegin session(std::uint32_t ranks) {
  proto::SessionBegin s;
  s.session_id = 5;
  s.simulation_name = "sim";
  s.output_folder = "out";
  s.sim_ranks = ranks;
  s.region_width = s.canvas_width = 8;
  s.region_height = s.canvas_height = 8;
  s.background = {0, 0, 0};
  proto::SceneInfo sc;
  sc.prefix = "rho_";
  sc.field = "Rho";
  s.scenes = {sc};
  return s;
}

// Rank r covers row r with opaque grey (r + 1) / 10, so each frame's pixels show who arrived.
proto::Tile tile(std::uint64_t cycle, std::uint32_t r) {
  proto::Tile t;
  t.session_id = 5;
  t.cycle = cycle;
  t.sim_rank = r;
  t.order_position = r;
  t.canvas_width = t.canvas_height = 8;
  t.box = {0, r, 8, 1};
  std::vector<float> px(4 * 8);
  for (std::size_t i = 0; i < px.size(); i += 4) px[i] = px[i + 1] = px[i + 2] = 0.1f * static_cast<float>(r + 1), px[i + 3] = 1;
  proto::encode_pixels(px.data(), 8, t.encoding, t.pixels);
  return t;
}

proto::SessionEnd session_end(std::uint64_t last_cycle, std::uint64_t frames_sent) {
  proto::SessionEnd e;
  e.session_id = 5;
  e.last_cycle = last_cycle;
  e.frames_sent = frames_sent;
  return e;
}

proto::FrameOverlay overlay(std::uint64_t cycle) {
  proto::FrameOverlay o;
  o.session_id = 5;
  o.cycle = cycle;
  o.sim_time = 2.5;
  return o;
}

// A complete frame is written with the right rows, published on the tap, and a stop returns 0.
// Its tiles come before the SessionBegin, as they may across connections: they are held.
TEST(Daemon, EmbeddedModeWritesAndPublishesFrames) {
  CompositorOptions o;
  o.tap = "inproc://daemon-test-tap";
  Embedded d("daemon-test-1", o);
  zmq::socket_t sub(d.context(), zmq::socket_type::sub);
  sub.set(zmq::sockopt::subscribe, "");
  sub.set(zmq::sockopt::rcvtimeo, 10000);
  // The tap exists once the loop started; connect (inproc allows it before the bind, too).
  sub.connect("inproc://daemon-test-tap");
  std::this_thread::sleep_for(100ms);

  d.send(tile(7, 1));
  d.send(session(2));
  d.send(tile(7, 0));
  d.send(overlay(7));
  const std::string path = d.frame("rho_00000007.png");
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(path); }, 10s)) << d.log();
  const PngReadResult png = read_png(path);
  ASSERT_TRUE(png.ok()) << png.error;
  EXPECT_EQ(png.image.pixel(3, 0)[0], 26);  // round(0.1 * 255)
  EXPECT_EQ(png.image.pixel(3, 1)[0], 51);
  EXPECT_EQ(png.image.pixel(3, 2)[0], 0);  // background
  EXPECT_EQ(text_of(path)["time"], "2.5");

  zmq::message_t topic, header, bytes;
  ASSERT_TRUE(sub.recv(topic)) << "no frame on the tap\n" << d.log();
  ASSERT_TRUE(sub.recv(header));
  ASSERT_TRUE(sub.recv(bytes));
  EXPECT_EQ(topic.to_string(), "rho_");
  const proto::TapHeaderParse h = proto::parse_tap_header(header.to_string());
  ASSERT_TRUE(h.ok()) << h.error;
  EXPECT_EQ(h.header.cycle, 7u);
  EXPECT_EQ(h.header.field, "Rho");
  EXPECT_TRUE(h.header.missing_ranks.empty());
  EXPECT_EQ(bytes.size(), std::filesystem::file_size(path));
  EXPECT_EQ(d.stop(), 0);
}

// With at most 2 frames in flight, a third incomplete frame forces the oldest out as
// incomplete long before its 30 s timeout; the stop writes the other two.
TEST(Daemon, TooManyFramesInFlightWritesTheOldest) {
  CompositorOptions o;
  o.max_frames_in_flight = 2;
  o.frame_timeout_s = 30;
  Embedded d("daemon-test-2", o);
  d.send(session(2));
  for (std::uint64_t c : {1, 2, 3}) {
    d.send(tile(c, 0));
    d.send(overlay(c));
  }
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(d.frame("rho_00000001.png")); }, 10s)) << d.log();
  EXPECT_EQ(text_of(d.frame("rho_00000001.png"))["incomplete"], "missing sim ranks: 1");
  EXPECT_FALSE(std::filesystem::exists(d.frame("rho_00000002.png")));
  EXPECT_EQ(d.stop(), 0);
  EXPECT_TRUE(std::filesystem::exists(d.frame("rho_00000002.png")));
  EXPECT_TRUE(std::filesystem::exists(d.frame("rho_00000003.png")));
  const std::string log = d.log();
  EXPECT_NE(log.find("more than 2 frames in flight"), std::string::npos) << log;
  EXPECT_NE(log.find("INCOMPLETE (shutdown)"), std::string::npos) << log;
}

// SessionEnd gives a frame still missing a tile only the end grace, not the whole timeout,
// and the session's summary follows.
TEST(Daemon, SessionEndFlushesItsFrames) {
  CompositorOptions o;
  o.end_grace_s = 0.2;
  o.frame_timeout_s = 30;
  Embedded d("daemon-test-3", o);
  d.send(session(2));
  d.send(tile(4, 1));
  d.send(overlay(4));
  const auto t0 = std::chrono::steady_clock::now();
  d.send(session_end(4, 1));
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(d.frame("rho_00000004.png")); }, 10s)) << d.log();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_EQ(text_of(d.frame("rho_00000004.png"))["incomplete"], "missing sim ranks: 0");
  ASSERT_TRUE(wait_until([&] { return d.log().find("session 5 finished: 1 frame(s) written, 1 incomplete") != std::string::npos; }, 10s))
      << d.log();
  d.send(tile(5, 0));  // after the end: refused, not a new frame
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(d.stop(), 0);
  EXPECT_FALSE(std::filesystem::exists(d.frame("rho_00000005.png")));
  EXPECT_NE(d.log().find("the session has ended"), std::string::npos) << d.log();
}

// Session 5 with two ranks and rank 0's half of `cycle` (tile and overlay); true once the
// daemon has logged the session's begin.
bool begin_with_rank0_half(Embedded& d, std::uint64_t cycle) {
  d.send(session(2));
  d.send(tile(cycle, 0));
  d.send(overlay(cycle));
  return wait_until([&] { return d.log().find("session 5 begins") != std::string::npos; }, 10s);
}

// Stops the daemon, expecting a clean stop; returns how long it took.
double seconds_to_stop(Embedded& d) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(d.stop(), 0);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The embedded mode's stop: the last tiles of a slower rank and the SessionEnd still arrive
// after the stop is asked for, and the frame is written whole, not cut by the shutdown.
TEST(Daemon, StopDrainWaitsForEverySessionToEnd) {
  CompositorOptions o;
  o.stop_drain_s = 20;
  o.frame_timeout_s = 30;
  Embedded d("daemon-test-drain", o);
  ASSERT_TRUE(begin_with_rank0_half(d, 1)) << d.log();
  d.request_stop();
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(d.running()) << d.log();
  EXPECT_FALSE(std::filesystem::exists(d.frame("rho_00000001.png")));
  d.send(tile(1, 1));
  d.send(session_end(1, 1));
  EXPECT_LT(seconds_to_stop(d), 5.0) << d.log();
  ASSERT_TRUE(std::filesystem::exists(d.frame("rho_00000001.png"))) << d.log();
  EXPECT_EQ(text_of(d.frame("rho_00000001.png")).count("incomplete"), 0u) << d.log();
  EXPECT_EQ(d.log().find("frames still owed"), std::string::npos) << d.log();
}

// A session that never ends does not hold the stop beyond stop_drain_s: its frame is written
// as it is, and the log says the wait ran out.
TEST(Daemon, StopDrainIsBounded) {
  CompositorOptions o;
  o.stop_drain_s = 0.3;
  o.frame_timeout_s = 30;
  Embedded d("daemon-test-drain-bounded", o);
  ASSERT_TRUE(begin_with_rank0_half(d, 2)) << d.log();
  EXPECT_LT(seconds_to_stop(d), 5.0) << d.log();
  ASSERT_TRUE(std::filesystem::exists(d.frame("rho_00000002.png"))) << d.log();
  EXPECT_EQ(text_of(d.frame("rho_00000002.png"))["incomplete"], "missing sim ranks: 1");
  EXPECT_NE(d.log().find("waited 0.3 s for every session to end"), std::string::npos) << d.log();
}

TEST(Daemon, RefusesZeroPngThreads) {
  CompositorOptions o;
  EXPECT_EQ(check_options(o), "");
  o.png_threads = 0;
  EXPECT_EQ(check_options(o), "--png-threads must be at least 1");
}

TEST(Daemon, RefusesNonLoopbackWithoutInsecure) {
  CompositorOptions o;
  o.listen = "tcp://0.0.0.0:5999";
  const std::string why = check_options(o);
  EXPECT_NE(why.find("--listen tcp://0.0.0.0:5999 is not a loopback address"), std::string::npos) << why;
  EXPECT_NE(why.find("--insecure"), std::string::npos) << why;
  o.insecure = true;
  EXPECT_EQ(check_options(o), "");
  o.tap = "tcp://10.1.2.3:1";
  EXPECT_EQ(check_options(o), "");
  o.insecure = false;
  o.listen = "tcp://127.0.0.1:5999";
  EXPECT_NE(check_options(o).find("--tap"), std::string::npos);

  std::FILE* log = std::tmpfile();
  zmq::context_t ctx;
  std::atomic<bool> stop{false};
  CompositorOptions bad;
  bad.listen = "tcp://192.0.2.1:5999";
  bad.contact_path.clear();
  bad.log = log;
  EXPECT_EQ(run_compositor(bad, MPI_COMM_SELF, ctx, stop), 1);
  std::fclose(log);
}

}  // namespace
}  // namespace helio
