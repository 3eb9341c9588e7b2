// End-to-end: this program plays N simulation ranks over real ZeroMQ tcp on loopback against
// `mpiexec -n 2 helio-compositor` and `helio-tap`, both started as child processes. It checks
// the written PNGs against an in-process composite built from the library's primitives
// (ordered_reduce, apply_background, draw_display_list), the live tap, the timeout of an
// incomplete frame, rejection of garbage, and shutdown on SIGTERM. Every wait is bounded and
// children are killed (their own process group) when a test ends.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "compositor/contact_file.hpp"
#include "compositor/finalize.hpp"
#include "compositor/font.hpp"
#include "compositor/ordered_reduce.hpp"
#include "compositor/overlay_raster.hpp"
#include "compositor/png_reader.hpp"
#include "proto/routing.hpp"
#include "tests/support/temp_dir.hpp"
#include "compositor/tile_decode.hpp"
#include "proto/curve_keys.hpp"
#include "proto/messages.hpp"
#include "proto/pixel_codec.hpp"
#include "proto/token.hpp"
#include "proto/fuzz/reseal.hpp"
#include "tests/daemon/e2e_harness.hpp"
#include "tests/daemon/proc_status.hpp"
#include "tests/memory_instrumentation.hpp"

namespace helio {
namespace {

using namespace e2e;  // Group, Simulation and the session's messages

// The in-process reference, written out from the primitives rather than through the
// daemon's own frame composition.
Rgb8Image reference(const std::vector<proto::Tile>& tiles, const proto::FrameOverlay& overlay) {
  std::vector<std::pair<std::uint32_t, FloatTile>> ordered;
  for (const proto::Tile& t : tiles) {
    DecodedTile d = to_float_tile(t);
    EXPECT_FALSE(d.error) << d.error.message;
    ordered.emplace_back(t.order_position, std::move(d.tile));
  }
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<FloatTile> run;
  for (auto& p : ordered) run.push_back(std::move(p.second));
  const proto::SessionBegin s = session_begin();
  const std::array<float, 3> bg{s.background.r, s.background.g, s.background.b};
  const RgbImage region = apply_background(ordered_reduce(std::move(run)), kRegionW, kRegionH, bg);
  RgbImage canvas(static_cast<int>(kCanvasW), static_cast<int>(kCanvasH), bg[0], bg[1], bg[2]);
  for (std::uint32_t y = 0; y < kRegionH; ++y)
    for (std::uint32_t x = 0; x < kRegionW; ++x)
      for (int c = 0; c < 3; ++c)
        canvas.pixel(static_cast<int>(x + kRegionX), static_cast<int>(y + kRegionY))[c] =
            region.pixel(static_cast<int>(x), static_cast<int>(y))[c];
  Font font;
  EXPECT_EQ(draw_display_list(canvas, overlay.overlay, font), "");
  return to_rgb8(canvas);
}

// Largest per-channel difference between a written PNG and the reference.
int max_difference(const DecodedPng& png, const Rgb8Image& ref) {
  if (png.width != ref.width || png.height != ref.height || png.channels != 3) return 1000;
  int worst = 0;
  for (std::size_t i = 0; i < ref.pixels.size(); ++i)
    worst = std::max(worst, std::abs(int{png.pixels[i]} - int{ref.pixels[i]}));
  return worst;
}

// Complete frames: named <prefix><cycle %08d>.png under <root>/out/<simulation>/renders,
// within 1 LSB of the in-process composite, described by their text chunks, all published on
// the tap; garbage sent first to both ranks is rejected and logged, and does not disturb them.
// helio-tap pointed at nothing says so: a line when it starts waiting and one every
// --status-every seconds while no frame comes; an endpoint without its transport is refused
// with the fix, not ZeroMQ's "Invalid argument".
TEST(TapCli, SaysWhatItWaitsForAndNamesAMissingTransport) {
  testing::TempDir dir;
  const std::string endpoint = "tcp://127.0.0.1:" + std::to_string(20000 + (::getpid() % 12000));  // nobody there
  testing::Child tap({HELIO_TAP_EXE, endpoint, "--status-every", "1", "--timeout", "3.5"}, dir.file("out"),
                     dir.file("err"));
  const auto rc = tap.wait_for(30s);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 0) << "no --count: giving up on --timeout is not a failure";
  const std::string out = slurp(dir.file("out"));
  EXPECT_NE(out.find("waiting for frames from " + endpoint), std::string::npos) << out;
  std::size_t still = 0;
  for (std::size_t at = out.find("still waiting"); at != std::string::npos; at = out.find("still waiting", at + 1))
    ++still;
  EXPECT_GE(still, 2u) << out;
  EXPECT_NE(out.find("no link yet"), std::string::npos) << out;
  EXPECT_NE(slurp(dir.file("err")).find("no frame for 3.5 s"), std::string::npos);

  testing::Child bare({HELIO_TAP_EXE, "127.0.0.1:29977"}, dir.file("out2"), dir.file("err2"));
  const auto rc2 = bare.wait_for(10s);
  ASSERT_TRUE(rc2.has_value());
  EXPECT_EQ(*rc2, 2);
  EXPECT_NE(slurp(dir.file("err2")).find("write tcp://127.0.0.1:29977"), std::string::npos) << slurp(dir.file("err2"));
}

TEST(CompositorE2E, FramesMatchTheInProcessCompositeAndReachTheTap) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  const std::vector<std::uint64_t> cycles{10, 20};
  ASSERT_TRUE(g.start(30.0, static_cast<int>(2 * cycles.size())));
  Simulation sim(g.contact, g.token);

  // Garbage first: random bytes, a message with a foreign token, a truncated message, multipart.
  std::mt19937 rng(7);
  for (std::uint32_t c = 0; c < kCompositors; ++c) {
    std::vector<std::uint8_t> noise(300);
    for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
    sim.send_raw(1, c, noise);
    sim.send_raw(1, c, {});
    proto::SessionToken foreign = g.token;
    foreign[5] ^= 0x40;
    const proto::EncodeResult wrong = proto::encode(session_begin(), foreign);
    sim.send_raw(1, c, wrong.bytes);
    proto::EncodeResult tile = proto::encode(make_tile(10, 0, 1), g.token);
    tile.bytes.resize(tile.bytes.size() / 2);
    sim.send_raw(1, c, tile.bytes);
    sim.push[1][c].send(zmq::str_buffer("HLIO"), zmq::send_flags::sndmore);
    sim.push[1][c].send(zmq::str_buffer("part two"), zmq::send_flags::none);
  }

  send_session(sim);
  std::map<std::pair<std::uint64_t, std::uint32_t>, std::vector<proto::Tile>> sent;
  for (std::uint64_t cycle : cycles)
    for (std::uint32_t scene = 0; scene < 2; ++scene) send_frame(sim, cycle, scene, sent[{cycle, scene}]);

  for (std::uint64_t cycle : cycles)
    for (std::uint32_t scene = 0; scene < 2; ++scene) {
      const std::string name = (scene == 0 ? "N_" : "Bx_") + std::string(cycle == 10 ? "00000010" : "00000020") + ".png";
      const std::string path = g.renders() + "/" + name;
      ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(path); }, 30s)) << path << "\n" << g.log();
      const PngReadResult png = read_png(path);
      ASSERT_TRUE(png.ok()) << png.error;
      EXPECT_LE(max_difference(png.image, reference(sent[{cycle, scene}], make_overlay(cycle, scene))), 1) << name;
      std::map<std::string, std::string> text = text_of(png.image);
      EXPECT_EQ(text["cycle"], std::to_string(cycle));
      EXPECT_EQ(text["field"], scene == 0 ? "N" : "Bx");
      EXPECT_EQ(text["colormap"], "viridis");
      EXPECT_EQ(text["min"], "0");
      EXPECT_EQ(text["max"], cycle == 10 ? "4.5" : "5") << "the frame's own range, not the session's [0, 4]";
      EXPECT_EQ(text["log"], "false");
      EXPECT_EQ(text["time"], cycle == 10 ? "0.1" : "0.2");
      EXPECT_EQ(text.count("incomplete"), 0u) << text["incomplete"];
    }
  // Nothing but the frames (no temporaries) in the renders folder.
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(g.renders())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"Bx_00000010.png", "Bx_00000020.png", "N_00000010.png", "N_00000020.png"}));

  const std::optional<int> tap_rc = g.tap->wait_for(30s);
  ASSERT_TRUE(tap_rc.has_value()) << "helio-tap did not see every frame:\n" << g.tap_out();
  EXPECT_EQ(*tap_rc, 0);
  const std::string tap = g.tap_out();
  for (const char* line : {"cycle 00000010 scene 0 N_(N) 64x40", "cycle 00000020 scene 0 N_(N) 64x40",
                           "cycle 00000010 scene 1 Bx_(Bx) 64x40", "cycle 00000020 scene 1 Bx_(Bx) 64x40"})
    EXPECT_NE(tap.find(line), std::string::npos) << line << " in\n" << tap;
  for (const char* scene : {"N_", "Bx_"}) {
    const PngReadResult latest = read_png(g.dir.file("tap") + "/" + scene + "latest.png");
    ASSERT_TRUE(latest.ok()) << latest.error;
    const std::string last = slurp(g.renders() + "/" + scene + "00000020.png");
    const std::string first = slurp(g.renders() + "/" + scene + "00000010.png");
    const std::string saved = slurp(g.dir.file("tap") + "/" + scene + "latest.png");
    EXPECT_TRUE(saved == last || saved == first) << "the tap's PNG is one of the written files";
  }

  ASSERT_TRUE(wait_until([&] { return g.log().find("frame cycle 00000020 scene 1") != std::string::npos; }, 10s));
  const std::string log = g.log();
  EXPECT_NE(log.find("wrong_token"), std::string::npos) << log;
  EXPECT_NE(log.find("rejected message of 300 bytes"), std::string::npos) << log;
  EXPECT_NE(log.find("truncated"), std::string::npos) << log;
  EXPECT_NE(log.find("multipart"), std::string::npos) << log;
  EXPECT_NE(log.find("frame cycle 00000020 scene 1 (Bx_): tiles 4/4, complete"), std::string::npos) << log;
  std::printf("%s", log.c_str());  // the per-frame lines, for the record
}

// A frame one simulation rank never sends is written after the frame timeout with what
// arrived, marked in its text chunks, and logged; the frames after it are unaffected.
TEST(CompositorE2E, IncompleteFrameIsWrittenAfterTheTimeout) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  ASSERT_TRUE(g.start(1.0, 0));
  Simulation sim(g.contact, g.token);
  send_session(sim);
  std::vector<proto::Tile> partial, full;
  const auto sent_at = Clock::now();
  send_frame(sim, 30, 0, partial, 2u);
  send_frame(sim, 40, 0, full);

  const std::string path = g.renders() + "/N_00000030.png";
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(path); }, 20s)) << g.log();
  const double waited = std::chrono::duration<double>(Clock::now() - sent_at).count();
  EXPECT_GE(waited, 0.9) << "written before the timeout";
  const PngReadResult png = read_png(path);
  ASSERT_TRUE(png.ok()) << png.error;
  EXPECT_EQ(text_of(png.image)["incomplete"], "missing sim ranks: 2");
  EXPECT_LE(max_difference(png.image, reference(partial, make_overlay(30, 0))), 1);

  const std::string next = g.renders() + "/N_00000040.png";
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(next); }, 20s)) << g.log();
  const PngReadResult png2 = read_png(next);
  ASSERT_TRUE(png2.ok());
  EXPECT_EQ(text_of(png2.image).count("incomplete"), 0u);
  EXPECT_LE(max_difference(png2.image, reference(full, make_overlay(40, 0))), 1);
  // The log line follows the file (the loop logs once the writer reports back).
  EXPECT_TRUE(wait_until([&] { return g.log().find("missing sim ranks 2") != std::string::npos; }, 10s)) << g.log();
}

// Without --verbose the log says where a session's frames go (its first frame), every frame
// that is not complete, and sums the rest into one line, here when the session finishes.
TEST(CompositorE2E, QuietLogSummarisesCompleteFrames) {
  Group g;
  g.verbose = false;
  ASSERT_TRUE(g.dir.ok());
  ASSERT_TRUE(g.start(1.0, 0));
  Simulation sim(g.contact, g.token);
  send_session(sim);
  std::vector<proto::Tile> tiles;
  for (std::uint64_t cycle : {10, 20, 30, 40}) send_frame(sim, cycle, 0, tiles);
  send_frame(sim, 50, 0, tiles, 2u);  // rank 2's tile never comes: incomplete after 1 s
  send_frame(sim, 60, 0, tiles);
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(g.renders() + "/N_00000050.png"); }, 20s)) << g.log();
  proto::SessionEnd end;
  end.session_id = kSession;
  end.last_cycle = 60;
  end.frames_sent = 6;
  for (std::uint32_t c = 0; c < kCompositors; ++c) sim.send(0, c, end);
  ASSERT_TRUE(wait_until([&] { return g.log().find(" finished: ") != std::string::npos; }, 20s)) << g.log();
  const std::string log = g.log();
  // The first one written (two writers: not always cycle 10) alone, the other four complete
  // ones in the summary.
  std::size_t alone = 0;
  for (std::size_t at = log.find("frame cycle "); at != std::string::npos; at = log.find("frame cycle ", at + 1))
    if (log.compare(log.find(": tiles", at), 22, ": tiles 4/4, complete,") == 0) ++alone;
  EXPECT_EQ(alone, 1u) << log;
  EXPECT_NE(log.find("frame cycle 00000050 scene 0 (N_): tiles 3/4, INCOMPLETE"), std::string::npos) << log;
  EXPECT_NE(log.find(": 4 more frame(s) written, complete, cycles "), std::string::npos) << log;
  EXPECT_LT(log.find("more frame(s) written"), log.find(" finished: ")) << log;
  EXPECT_NE(log.find("finished: 6 frame(s) written, 1 incomplete"), std::string::npos) << log;
}

// SIGTERM to the root (pid from the contact file) makes the whole group write the frames in
// flight, here one still waiting for a tile with a 30 s timeout, and exit 0 promptly.
TEST(CompositorE2E, SigtermWritesFramesInFlightAndExitsZero) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  ASSERT_TRUE(g.start(30.0, 0));
  Simulation sim(g.contact, g.token);
  send_session(sim);
  std::vector<proto::Tile> partial;
  send_frame(sim, 50, 1, partial, 0u);
  // The tiles must have reached the compositor before the signal: wait for the session line
  // and give the few messages behind it a moment.
  ASSERT_TRUE(wait_until([&] { return g.log().find("session 4242 begins") != std::string::npos; }, 20s)) << g.log();
  std::this_thread::sleep_for(500ms);
  const auto t0 = Clock::now();
  ASSERT_EQ(::kill(static_cast<pid_t>(g.contact.pid), SIGTERM), 0);
  const std::optional<int> rc = g.mpi->wait_for(20s);
  ASSERT_TRUE(rc.has_value()) << "the group did not exit after SIGTERM\n" << g.log();
  EXPECT_EQ(*rc, 0) << g.log();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 10.0);
  const PngReadResult png = read_png(g.renders() + "/Bx_00000050.png");
  ASSERT_TRUE(png.ok()) << png.error << "\n" << g.log();
  EXPECT_EQ(text_of(png.image)["incomplete"], "missing sim ranks: 0");
  EXPECT_LE(max_difference(png.image, reference(partial, make_overlay(50, 1))), 1);
  EXPECT_NE(g.log().find("stopping"), std::string::npos);
}


// --- Flood: a sender that has the token but plays by no rules ---------------------------

constexpr double kFloodSeconds = 8.0;  // how long tests/daemon/flood_sender.cpp sends

struct RssWatch {
  std::vector<pid_t> pids;
  std::vector<long> peak;
  void sample() {
    for (std::size_t i = 0; i < pids.size(); ++i)
      if (const auto kib = testing::status_kib(pids[i], "VmRSS")) peak[i] = std::max(peak[i], *kib);
  }
};

// While one process floods both compositor ranks for 8 s, a real session of 4 simulation
// ranks keeps sending frames: every one of them is written complete and equal (1 LSB) to
// the in-process composite, and each rank's resident memory stays within a bound set by the
// limits given here (fragments 32 MiB a rank, ZeroMQ queues of 200 messages a connection).
// (docs/RELIABILITY.md also records the same flood against a group that admits its sessions.)
TEST(CompositorE2E, FloodLeavesRealFramesIntactAndMemoryBounded) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  // One session: the real one (a compositor group serves one simulation); the flood's begins
  // are refused and its tiles wait for sessions that never come, in a bounded hold.
  ASSERT_TRUE(g.start(30.0, 0, {"--max-sessions", "1", "--max-fragment-mib", "32", "--queue", "200",
                                "--max-message-mib", "1", "--max-frames", "8"}));
  RssWatch rss;
  ASSERT_TRUE(wait_until([&] { return (rss.pids = testing::children_of(g.mpi->pid(), "helio-compositor")).size() == 2; }, 10s));
  rss.peak.assign(2, 0);
  Simulation sim(g.contact, g.token);
  send_session(sim);
  std::map<std::uint64_t, std::vector<proto::Tile>> sent;
  send_frame(sim, 1, 0, sent[1]);
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(g.renders() + "/N_00000001.png"); }, 20s)) << g.log();
  std::vector<long> baseline;
  for (pid_t p : rss.pids) baseline.push_back(testing::status_kib(p, "VmRSS").value_or(0));

  // Its own process (not a fork of this threaded one: ThreadSanitizer, rightly, refuses
  // threads started after such a fork, and the flood needs a ZeroMQ context).
  const std::string report = g.dir.file("flood.report");
  testing::Child flooder({FLOOD_SENDER_EXE, g.dir.file("compositor.contact"), report, std::to_string(kFloodSeconds)},
                         g.dir.file("flood.out"), g.dir.file("flood.err"));
  const auto t0 = Clock::now();
  std::uint64_t cycle = 2;
  while (Clock::now() - t0 < std::chrono::duration<double>(kFloodSeconds + 1.0)) {
    send_frame(sim, cycle, 0, sent[cycle]);
    ++cycle;
    for (int i = 0; i < 5; ++i) {
      rss.sample();
      std::this_thread::sleep_for(20ms);
    }
  }
  const std::optional<int> flood_rc = flooder.wait_for(30s);
  ASSERT_TRUE(flood_rc.has_value()) << "the flooder did not end";
  EXPECT_EQ(*flood_rc, 0) << slurp(g.dir.file("flood.err"));
  std::uint64_t flood_sent = 0, flood_refused = 0;
  std::ifstream(report) >> flood_sent >> flood_refused;

  int written = 0, worst = 0;
  for (const auto& [c, tiles] : sent) {
    char name[32];
    std::snprintf(name, sizeof name, "/N_%08llu.png", static_cast<unsigned long long>(c));
    const std::string path = g.renders() + name;
    if (!wait_until([&] { rss.sample(); return std::filesystem::exists(path); }, 30s)) {
      ADD_FAILURE() << path << " never written\n" << g.log().substr(0, 20000);
      continue;
    }
    const PngReadResult png = read_png(path);
    ASSERT_TRUE(png.ok()) << png.error;
    ++written;
    worst = std::max(worst, max_difference(png.image, reference(tiles, make_overlay(c, 0))));
    EXPECT_EQ(text_of(png.image).count("incomplete"), 0u) << path << ": " << text_of(png.image)["incomplete"];
  }
  EXPECT_EQ(written, static_cast<int>(sent.size()));
  EXPECT_LE(worst, 1);
  std::vector<long> hwm;
  for (pid_t p : rss.pids) hwm.push_back(testing::status_kib(p, "VmHWM").value_or(0));

  ASSERT_EQ(::kill(static_cast<pid_t>(g.contact.pid), SIGTERM), 0);
  ASSERT_TRUE(g.mpi->wait_for(30s).has_value()) << g.log().substr(0, 20000);
  const std::string log = g.log();
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);)
    if (line.find("stopped:") != std::string::npos) std::printf("%s\n", line.c_str());
  // The bound: what the limits let a rank hold on top of its memory before the flood: 32 MiB
  // of decoded pieces, ZeroMQ's queue of 200 messages of at most 64 KiB for the flooding
  // connection (12.5 MiB), and as much again for the payload being decoded, the writer's
  // frames, PNG buffers and allocator slack. (Measured here: about 45 MiB above the start.)
  constexpr long kBoundKiB = 96 * 1024;
  for (std::size_t i = 0; i < rss.pids.size(); ++i) {
    std::printf("flood: compositor rank %zu RSS before %ld KiB, peak sampled %ld KiB, VmHWM %ld KiB (bound %ld KiB)\n", i,
                baseline[i], rss.peak[i], hwm[i], baseline[i] + kBoundKiB);
    if (!testing::memory_instrumentation()) {
      EXPECT_LE(hwm[i], baseline[i] + kBoundKiB) << "rank " << i;
    }
  }
  if (const char* tool = testing::memory_instrumentation())
    std::printf("flood: RSS bound NOT asserted in this %s build (it keeps memory resident that the release "
                "allocator returns); every other check stands\n", tool);
  std::printf("flood: %llu messages sent in %.0f s (%llu refused by a full queue); real frames written %d of %zu, worst %d LSB\n",
              static_cast<unsigned long long>(flood_sent), kFloodSeconds, static_cast<unsigned long long>(flood_refused), written,
              sent.size(), worst);
  EXPECT_GT(flood_sent, 2000u) << "the flood reached the compositor";
  EXPECT_NE(log.find("sessions are already open (--max-sessions 1)"), std::string::npos);
  EXPECT_NE(log.find("the hold for pieces of sessions not yet begun is full"), std::string::npos);
  EXPECT_NE(log.find("over their session's size"), std::string::npos);
  EXPECT_NE(log.find("wrong_token"), std::string::npos);
}

// CURVE through the command line: `helio-compositor --keygen` writes the keys (and will not
// overwrite them without --force), `--curve-secret` refuses a key file others may read, and a
// group started with it on 127.0.0.1 takes frames from senders holding the simulation's keys
// while a sender without them delivers nothing.
TEST(CompositorE2E, CurveGroupFromTheCommandLine) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  const std::string keys = g.dir.file("keys");
  auto run = [&](std::vector<std::string> argv, const std::string& name) {
    argv.insert(argv.begin(), HELIO_COMPOSITOR_EXE);
    testing::Child c(argv, g.dir.file(name + ".out"), g.dir.file(name + ".err"));
    return c.wait_for(30s);
  };
  EXPECT_EQ(run({"--keygen", keys}, "keygen"), 0) << slurp(g.dir.file("keygen.err"));
  EXPECT_NE(slurp(g.dir.file("keygen.out")).find("wrote " + keys + "/server.key (mode 0600)"), std::string::npos);
  const std::string client_before = slurp(keys + "/client.key");
  EXPECT_EQ(run({"--keygen", keys}, "again"), 1);
  EXPECT_NE(slurp(g.dir.file("again.err")).find("already exists; pass --force"), std::string::npos) << slurp(g.dir.file("again.err"));
  EXPECT_EQ(slurp(keys + "/client.key"), client_before);
  ASSERT_EQ(run({"--keygen", keys, "--force"}, "forced"), 0);
  EXPECT_NE(slurp(keys + "/client.key"), client_before);

  const std::string secret = keys + "/server.key";
  ASSERT_EQ(::chmod(secret.c_str(), 0640), 0);
  EXPECT_EQ(run({"--curve-secret", secret, "--contact", ""}, "exposed"), 2);
  EXPECT_NE(slurp(g.dir.file("exposed.err")).find("chmod 600 " + secret), std::string::npos) << slurp(g.dir.file("exposed.err"));
  ASSERT_EQ(::chmod(secret.c_str(), 0600), 0);

  ASSERT_TRUE(g.start(30.0, 0, {"--curve-secret", secret}));
  const proto::CurveKeyReadResult client = proto::read_key_file(keys + "/client.key", true);
  ASSERT_TRUE(client.ok()) << client.error;
  ASSERT_EQ(g.contact.curve_public, proto::read_key_file(keys + "/server.pub", false).keys.public_key);
  Simulation plain(g.contact, g.token);
  proto::SessionBegin intruder = session_begin();
  intruder.session_id = 77;
  intruder.simulation_name = "intruder";
  for (std::uint32_t c = 0; c < kCompositors; ++c)
    (void)plain.push[0][c].send(zmq::buffer(proto::encode(intruder, g.token).bytes), zmq::send_flags::dontwait);

  Simulation sim(g.contact, g.token, std::make_pair(client.keys, g.contact.curve_public));
  send_session(sim);
  std::vector<proto::Tile> sent;
  send_frame(sim, 10, 0, sent);
  const std::string path = g.renders() + "/N_00000010.png";
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(path); }, 30s)) << g.log();
  const PngReadResult png = read_png(path);
  ASSERT_TRUE(png.ok()) << png.error;
  EXPECT_LE(max_difference(png.image, reference(sent, make_overlay(10, 0))), 1);
  EXPECT_EQ(text_of(png.image).count("incomplete"), 0u);
  ASSERT_TRUE(wait_until([&] { return g.log().find("refused a connection") != std::string::npos; }, 10s)) << g.log();
  ASSERT_EQ(::kill(static_cast<pid_t>(g.contact.pid), SIGTERM), 0);
  ASSERT_TRUE(g.mpi->wait_for(20s).has_value());
  const std::string log = g.log();
  EXPECT_NE(log.find("(CURVE, keys from " + secret + ")"), std::string::npos) << log;
  EXPECT_EQ(log.find("session 77 begins"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(g.dir.path() + "/out/intruder"));
}

}  // namespace
}  // namespace helio
