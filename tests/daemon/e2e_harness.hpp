#pragma once
// Shared by the daemon end-to-end tests (compositor_e2e.cpp, faults_e2e.cpp): a compositor
// group started as `mpiexec -n 2 helio-compositor` in a fresh folder, the simulation side
// played over ZeroMQ DEALER sockets, and the messages of a small two-scene session. Header only;
// every wait is bounded and the group is killed (its process group) when the Group goes away.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "compositor/contact_file.hpp"
#include "tests/support/daemon_for_tests.hpp"
#include "compositor/png_reader.hpp"
#include "tests/support/temp_dir.hpp"
#include "proto/curve_keys.hpp"
#include "proto/messages.hpp"
#include "proto/pixel_codec.hpp"
#include "proto/routing.hpp"
#include "proto/token.hpp"
#include "tests/daemon/child_process.hpp"

namespace helio::e2e {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr std::uint32_t kSimRanks = 4, kCompositors = 2;
constexpr std::uint32_t kRegionW = 48, kRegionH = 32, kCanvasW = 64, kCanvasH = 40, kRegionX = 8, kRegionY = 4;

using testing::slurp;
using testing::wait_until;

// One compositor group plus (optionally) a tap client, in a fresh folder.
struct Group {
  testing::TempDir dir;
  std::unique_ptr<testing::Child> mpi, tap;
  ContactInfo contact;
  proto::SessionToken token{};

  std::string log() const { return slurp(dir.file("compositor.err")); }
  std::string tap_out() const { return slurp(dir.file("tap.out")); }

  int port = 0;  // base port of the last start
  bool verbose = true;  // start() passes --verbose

  // Starts `mpiexec -n 2 helio-compositor` with `extra` flags and --frame-timeout (none when
  // `frame_timeout` <= 0: each session keeps its own); a random base port, retried when taken,
  // or `fixed_port` (a restart on the same address).
  bool start(double frame_timeout, int tap_count, const std::vector<std::string>& extra = {}, int fixed_port = 0) {
    std::mt19937 rng(static_cast<unsigned>(::getpid()) ^ static_cast<unsigned>(Clock::now().time_since_epoch().count()));
    for (int attempt = 0; attempt < 8; ++attempt) {
      port = fixed_port ? fixed_port : 20000 + static_cast<int>(rng() % 12000);
      std::vector<std::string> argv = {MPIEXEC_EXE, "-n", "2", "--oversubscribe", HELIO_COMPOSITOR_EXE,
                                       "--listen", "tcp://127.0.0.1:" + std::to_string(port),
                                       "--tap", "tcp://127.0.0.1:" + std::to_string(port + 2),
                                       "--contact", dir.file("compositor.contact"),
                                       "--output-root", dir.path()};
      if (verbose) argv.push_back("--verbose");  // the tests read the per-frame lines
      if (frame_timeout > 0) argv.insert(argv.end(), {"--frame-timeout", std::to_string(frame_timeout)});
      argv.insert(argv.end(), extra.begin(), extra.end());
      // A restart overwrites the contact file a killed group left behind: wait for new content.
      const std::string stale = slurp(dir.file("compositor.contact"));
      const auto fresh = [&] {
        return std::filesystem::exists(dir.file("compositor.contact")) && slurp(dir.file("compositor.contact")) != stale;
      };
      mpi = std::make_unique<testing::Child>(argv, dir.file("compositor.out"), dir.file("compositor.err"));
      const bool up = wait_until([&] { return fresh() || !mpi->running(); }, 60s);
      if (up && fresh()) break;
      const std::string err = log();
      mpi.reset();
      if (err.find("in use") == std::string::npos) {
        ADD_FAILURE() << "compositor did not start:\n" << err;
        return false;
      }
    }
    if (!mpi) return false;
    const ContactReadResult c = read_contact_file(dir.file("compositor.contact"));
    if (!c.ok()) {
      ADD_FAILURE() << c.error;
      return false;
    }
    contact = c.info;
    const auto t = proto::token_from_hex(contact.token_hex);
    if (!t || contact.endpoints.size() != kCompositors) {
      ADD_FAILURE() << "contact file content: " << slurp(dir.file("compositor.contact"));
      return false;
    }
    token = *t;
    if (tap_count > 0) {
      tap = std::make_unique<testing::Child>(std::vector<std::string>{HELIO_TAP_EXE, contact.tap, "--save", dir.file("tap"),
                                                             "--count", std::to_string(tap_count), "--timeout", "30"},
                                    dir.file("tap.out"), dir.file("tap.err"));
      if (!wait_until([&] { return tap_out().find("connected") != std::string::npos; }, 20s)) {
        ADD_FAILURE() << "helio-tap did not connect: " << slurp(dir.file("tap.err"));
        return false;
      }
      std::this_thread::sleep_for(300ms);  // the subscription travels after the connection
    }
    return true;
  }

  std::string renders(const std::string& simulation = "e2e-sim") const {
    return dir.path() + "/out/" + simulation + "/renders";
  }
};

// The simulation side of the test: N DEALER sockets per compositor rank.
struct Simulation {
  zmq::context_t ctx;
  std::vector<std::vector<zmq::socket_t>> push;  // [sim rank][compositor rank]
  proto::SessionToken token;

  // With `curve` (the simulation's key file and the group's public key) every socket is a
  // CURVE client.
  Simulation(const ContactInfo& contact, const proto::SessionToken& t,
             const std::optional<std::pair<proto::CurveKeyFile, std::string>>& curve = std::nullopt)
      : token(t) {
    for (std::uint32_t r = 0; r < kSimRanks; ++r) {
      push.emplace_back();
      for (const std::string& e : contact.endpoints) {
        push[r].emplace_back(ctx, zmq::socket_type::dealer);
        push[r].back().set(zmq::sockopt::linger, 2000);
        if (curve) {
          push[r].back().set(zmq::sockopt::curve_serverkey, curve->second);
          push[r].back().set(zmq::sockopt::curve_publickey, curve->first.public_key);
          push[r].back().set(zmq::sockopt::curve_secretkey, curve->first.secret_key);
        }
        push[r].back().connect(e);
      }
    }
  }
  void send_raw(std::uint32_t sim, std::uint32_t comp, const std::vector<std::uint8_t>& bytes) {
    push[sim][comp].send(zmq::buffer(bytes), zmq::send_flags::none);
  }
  template <class M>
  void send(std::uint32_t sim, std::uint32_t comp, const M& msg) {
    const proto::EncodeResult e = proto::encode(msg, token);
    ASSERT_TRUE(e.ok()) << e.error;
    send_raw(sim, comp, e.bytes);
  }
};

constexpr std::uint64_t kSession = 4242;

inline proto::SessionBegin session_begin(std::uint64_t id = kSession, const std::string& simulation = "e2e-sim") {
  proto::SessionBegin s;
  s.session_id = id;
  s.simulation_name = simulation;
  s.output_folder = "out";
  s.sim_ranks = kSimRanks;
  s.wire_encoding = proto::PixelEncoding::rgba8;
  s.region_width = kRegionW;
  s.region_height = kRegionH;
  s.canvas_width = kCanvasW;
  s.canvas_height = kCanvasH;
  s.region_x = kRegionX;
  s.region_y = kRegionY;
  s.background = {0.1f, 0.15f, 0.3f};
  s.frame_timeout_s = 30;
  for (const char* name : {"N", "Bx"}) {
    proto::SceneInfo sc;
    sc.prefix = std::string(name) + "_";
    sc.field = name;
    sc.label = name;
    sc.min = 0.0;
    sc.max = 4.0;
    sc.colormap = "viridis";
    s.scenes.push_back(sc);
  }
  return s;
}

// Sim rank r's tile for a frame: a random premultiplied box (rank 3 has nothing to show in
// scene 1), placed in the visibility order at a position that is not its rank.
inline proto::Tile make_tile(std::uint64_t cycle, std::uint32_t scene, std::uint32_t r, std::uint64_t session = kSession) {
  proto::Tile t;
  t.session_id = session;
  t.cycle = cycle;
  t.scene_index = scene;
  t.sim_time = 0.01 * static_cast<double>(cycle);
  t.sim_rank = r;
  t.order_position = (r + static_cast<std::uint32_t>(cycle / 10) + scene) % kSimRanks;
  t.canvas_width = kRegionW;
  t.canvas_height = kRegionH;
  t.encoding = proto::PixelEncoding::rgba8;
  if (r == 3 && scene == 1) return t;  // header only
  std::mt19937 rng(static_cast<unsigned>(cycle * 131 + scene * 17 + r));
  std::uniform_int_distribution<std::uint32_t> px(0, kRegionW - 1), py(0, kRegionH - 1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  t.box.x0 = px(rng);
  t.box.y0 = py(rng);
  t.box.width = 1 + px(rng) % (kRegionW - t.box.x0);
  t.box.height = 1 + py(rng) % (kRegionH - t.box.y0);
  std::vector<float> rgba(4 * static_cast<std::size_t>(t.box.area()));
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    const float a = 0.2f + 0.7f * u(rng);
    rgba[i + 3] = a;
    for (int c = 0; c < 3; ++c) rgba[i + c] = a * u(rng);
  }
  EXPECT_TRUE(proto::encode_pixels(rgba.data(), rgba.size() / 4, t.encoding, t.pixels));
  return t;
}

inline proto::FrameOverlay make_overlay(std::uint64_t cycle, std::uint32_t scene, std::uint64_t session = kSession) {
  proto::FrameOverlay o;
  o.session_id = session;
  o.cycle = cycle;
  o.scene_index = scene;
  o.sim_time = 0.01 * static_cast<double>(cycle);
  o.expected_tiles = kSimRanks;
  // What the frame's colours map: an automatic range that grows by 0.05 a cycle from the
  // session's [0, 4] at cycle 0, so a PNG shows whose range it records.
  o.range_min = 0.0;
  o.range_max = 4.0 + 0.05 * static_cast<double>(cycle);
  proto::Gradient bar;  // a colorbar in the canvas margin, outside the region
  bar.x0 = 58;
  bar.y0 = 6;
  bar.x1 = 62;
  bar.y1 = 34;
  bar.colors = {{0, 0, 1, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}};
  o.overlay.items.push_back(bar);
  proto::Polyline frame_line;  // crosses the region's edge
  frame_line.points = {{2, 2}, {30, 20}};
  frame_line.width = 1.5f;
  frame_line.color = {1, 1, 1, 0.8f};
  o.overlay.items.push_back(frame_line);
  proto::Text label;
  label.utf8 = "t = " + std::to_string(cycle);
  label.x = 10;
  label.y = 38;
  label.size_px = 9;
  label.anchor = proto::Anchor::bottom_left;
  label.color = {1, 1, 0.5f, 1};
  o.overlay.items.push_back(label);
  return o;
}

inline std::map<std::string, std::string> text_of(const DecodedPng& png) {
  std::map<std::string, std::string> m;
  for (const PngText& t : png.text) m[t.key] = t.value;
  return m;
}

// Sends one frame's tiles (all but `skip`) to their compositor ranks, and its overlay.
inline void send_frame(Simulation& sim, std::uint64_t cycle, std::uint32_t scene, std::vector<proto::Tile>& sent,
                std::optional<std::uint32_t> skip = std::nullopt, std::uint64_t session = kSession) {
  for (std::uint32_t r = 0; r < kSimRanks; ++r) {
    if (skip && *skip == r) continue;
    proto::Tile t = make_tile(cycle, scene, r, session);
    sim.send(r, proto::compositor_rank_for(t.order_position, kSimRanks, kCompositors), t);
    sent.push_back(std::move(t));
  }
  sim.send(0, 0, make_overlay(cycle, scene, session));
}

inline void send_session(Simulation& sim, const proto::SessionBegin& s = session_begin()) {
  for (std::uint32_t c = 0; c < kCompositors; ++c) sim.send(0, c, s);
}

}  // namespace helio::e2e
