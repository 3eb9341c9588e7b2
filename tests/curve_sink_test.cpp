// The simulation side's ZmqSink against a CURVE compositor (a daemon thread on tcp
// 127.0.0.1 holding the keys --keygen writes): with [render.compositor] client_key and
// server_key, or client_key alone (the server key then comes from the contact file), frames
// arrive; without a client key, or with a client key file others may read, the sink says why
// and stays unconnected, so frames are dropped rather than sent in the clear.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "compositor/curve_keygen.hpp"
#include "tests/support/daemon_for_tests.hpp"
#include "proto/pixel_codec.hpp"
#include "sim_side/transport/zmq_sink.hpp"

namespace helio {
namespace {

using namespace std::chrono_literals;

struct CurveGroup {
  testing::TempDir keys;
  std::unique_ptr<testing::DaemonThread> daemon;
  CurveGroup() {
    EXPECT_TRUE(write_curve_keys(keys.path(), false).ok());
    const CurveServerLoad s = load_curve_server_keys(keys.file("server.key"));
    EXPECT_TRUE(s.ok()) << s.error;
    CompositorOptions o;
    o.curve = s.keys;
    o.contact_path = "group.contact";
    daemon = std::make_unique<testing::DaemonThread>(testing::DaemonThread::Tcp{}, o);
  }
};

struct Logged {
  std::vector<std::string> lines;
  std::function<void(Severity, const std::string&)> fn() {
    return [this](Severity, const std::string& m) { lines.push_back(m); };
  }
  bool has(const std::string& s) const {
    for (const std::string& l : lines)
      if (l.find(s) != std::string::npos) return true;
    return false;
  }
};

// Sends a one-rank session and a complete frame `cycle` through the sink.
void send_frame(ZmqSink& sink, std::uint64_t id, const std::string& name, std::uint64_t cycle) {
  proto::SessionBegin s;
  s.session_id = id;
  s.simulation_name = name;
  s.output_folder = "out";
  s.region_width = s.canvas_width = s.region_height = s.canvas_height = 8;
  proto::SceneInfo sc;
  sc.prefix = "rho_";
  s.scenes = {sc};
  proto::Tile t;
  t.session_id = id;
  t.cycle = cycle;
  t.canvas_width = t.canvas_height = 8;
  t.box = {0, 0, 8, 8};
  std::vector<float> px(4 * 64, 1.0f);
  proto::encode_pixels(px.data(), 64, t.encoding, t.pixels);
  proto::FrameOverlay o;
  o.session_id = id;
  o.cycle = cycle;
  for (const proto::Message& m : std::vector<proto::Message>{s, t, o}) sink.send(0, proto::encode(m, sink.token()).bytes);
}

TEST(CurveSink, KeysFromFilesOrTheContactFileDeliverFrames) {
  CurveGroup g;
  ASSERT_TRUE(g.daemon->running()) << g.daemon->log();
  Logged log;
  ZmqSink both(g.daemon->contact_path(), "", log.fn(), {g.keys.file("server.pub"), g.keys.file("client.key")});
  bool reconnected = false;
  ASSERT_TRUE(both.ready(&reconnected)) << both.last_problem();
  EXPECT_TRUE(reconnected);
  EXPECT_TRUE(log.has("(CURVE)"));
  send_frame(both, 1, "both", 1);

  ZmqSink client_only(g.daemon->contact_path(), "", log.fn(), {"", g.keys.file("client.key")});
  ASSERT_TRUE(client_only.ready(nullptr)) << client_only.last_problem();
  send_frame(client_only, 2, "contact", 1);
  EXPECT_TRUE(testing::wait_until([&] { return std::filesystem::exists(g.daemon->frame("rho_00000001.png", "both")); }, 20s))
      << g.daemon->log();
  EXPECT_TRUE(testing::wait_until([&] { return std::filesystem::exists(g.daemon->frame("rho_00000001.png", "contact")); }, 20s))
      << g.daemon->log();
}

TEST(CurveSink, RefusesToConnectWithoutUsableKeys) {
  CurveGroup g;
  ASSERT_TRUE(g.daemon->running()) << g.daemon->log();
  Logged log;
  ZmqSink plain(g.daemon->contact_path(), "", log.fn());
  EXPECT_FALSE(plain.ready(nullptr));
  EXPECT_NE(plain.last_problem().find("requires CURVE: set [render.compositor] client_key"), std::string::npos)
      << plain.last_problem();
  EXPECT_FALSE(plain.send(0, {1, 2, 3})) << "nothing goes out in the clear";

  const std::string key = g.keys.file("client.key");
  ASSERT_EQ(::chmod(key.c_str(), 0644), 0);
  ZmqSink exposed(g.daemon->contact_path(), "", log.fn(), {"", key});
  EXPECT_FALSE(exposed.ready(nullptr));
  EXPECT_NE(exposed.last_problem().find("chmod 600 " + key), std::string::npos) << exposed.last_problem();
  ASSERT_EQ(::chmod(key.c_str(), 0600), 0);
  EXPECT_TRUE(exposed.ready(nullptr)) << "the fixed file is picked up before the next frame: " << exposed.last_problem();

  testing::TempDir other;
  ASSERT_TRUE(write_curve_keys(other.path(), false).ok());
  ZmqSink mixed(g.daemon->contact_path(), "", log.fn(), {other.file("server.pub"), key});
  EXPECT_FALSE(mixed.ready(nullptr));
  EXPECT_NE(mixed.last_problem().find("is not the one in " + other.file("server.pub")), std::string::npos)
      << mixed.last_problem();
  EXPECT_TRUE(log.has("requires CURVE"));
}

}  // namespace
}  // namespace helio
