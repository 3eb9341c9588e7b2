// CURVE between simulation and daemon over tcp on 127.0.0.1: the daemon holds the keys that
// --keygen writes; a sender with the simulation's keys delivers frames, senders with a key
// not allowed, with a wrong server key or without CURVE deliver nothing (each refusal logged
// and counted), and the daemon goes on serving the good one.
#include <gtest/gtest.h>

#include <filesystem>

#include "compositor/curve_gate.hpp"
#include "compositor/curve_keygen.hpp"
#include "proto/contact.hpp"
#include "tests/support/daemon_for_tests.hpp"
#include "proto/curve_keys.hpp"
#include "proto/pixel_codec.hpp"

namespace helio {
namespace {

using namespace std::chrono_literals;
using testing::wait_until;

struct Keys {
  testing::TempDir dir;
  CurveServerKeys server;
  proto::CurveKeyFile client;
  Keys() {
    EXPECT_TRUE(write_curve_keys(dir.path(), false).ok());
    const CurveServerLoad s = load_curve_server_keys(dir.file("server.key"));
    EXPECT_TRUE(s.ok()) << s.error;
    server = s.keys;
    client = proto::read_key_file(dir.file("client.key"), true).keys;
  }
};

proto::SessionBegin begin(std::uint64_t id, const std::string& name) {
  proto::SessionBegin s;
  s.session_id = id;
  s.simulation_name = name;
  s.output_folder = "out";
  s.sim_ranks = 1;
  s.region_width = s.canvas_width = 8;
  s.region_height = s.canvas_height = 8;
  proto::SceneInfo sc;
  sc.prefix = "rho_";
  sc.field = "Rho";
  s.scenes = {sc};
  return s;
}

// One opaque full tile and the overlay: a complete frame of a one-rank session.
std::vector<std::vector<std::uint8_t>> frame(std::uint64_t id, std::uint64_t cycle, const proto::SessionToken& token) {
  proto::Tile t;
  t.session_id = id;
  t.cycle = cycle;
  t.canvas_width = t.canvas_height = 8;
  t.box = {0, 0, 8, 8};
  std::vector<float> px(4 * 64, 0.5f);
  for (std::size_t i = 3; i < px.size(); i += 4) px[i] = 1;
  proto::encode_pixels(px.data(), 64, t.encoding, t.pixels);
  proto::FrameOverlay o;
  o.session_id = id;
  o.cycle = cycle;
  return {proto::encode(begin(id, id == 1 ? "good" : "intruder"), token).bytes, proto::encode(t, token).bytes,
          proto::encode(o, token).bytes};
}

// A DEALER socket to the daemon, as CURVE client with the given keys (empty: plain).
struct Sender {
  zmq::socket_t s;
  Sender(zmq::context_t& ctx, const std::string& endpoint, const std::string& server_public,
         const proto::CurveKeyFile& mine)
      : s(ctx, zmq::socket_type::dealer) {
    s.set(zmq::sockopt::linger, 0);
    if (!server_public.empty()) {
      s.set(zmq::sockopt::curve_serverkey, server_public);
      s.set(zmq::sockopt::curve_publickey, mine.public_key);
      s.set(zmq::sockopt::curve_secretkey, mine.secret_key);
    }
    s.connect(endpoint);
  }
  void send_all(const std::vector<std::vector<std::uint8_t>>& messages) {
    for (const auto& m : messages) (void)s.send(zmq::buffer(m), zmq::send_flags::dontwait);
  }
};

TEST(DaemonCurve, OnlyTheAllowedKeyDeliversAndTheDaemonKeepsServing) {
  Keys keys;
  CompositorOptions o;
  o.curve = keys.server;
  o.contact_path = "group.contact";
  o.frame_timeout_s = 30;
  testing::DaemonThread d(testing::DaemonThread::Tcp{}, o);
  ASSERT_TRUE(d.running()) << d.log();
  EXPECT_NE(d.log().find("(CURVE, keys from " + keys.dir.file("server.key") + ")"), std::string::npos) << d.log();
  const proto::ContactReadResult contact = proto::read_contact_file(d.contact_path());
  ASSERT_TRUE(contact.ok()) << contact.error;
  EXPECT_EQ(contact.info.curve_public, keys.server.public_key);

  zmq::context_t ctx;
  const auto stranger = make_curve_pair();
  ASSERT_TRUE(stranger);
  proto::CurveKeyFile wrong_server = *make_curve_pair();
  // Not allowed: a key pair of its own, the right server key.
  Sender unlisted(ctx, d.endpoint(), keys.server.public_key, *stranger);
  // The simulation's keys, but another server's public key.
  Sender misdirected(ctx, d.endpoint(), wrong_server.public_key, keys.client);
  // No CURVE at all.
  Sender plain(ctx, d.endpoint(), "", {});
  for (Sender* s : {&unlisted, &misdirected, &plain}) s->send_all(frame(2, 1, d.token()));

  Sender good(ctx, d.endpoint(), keys.server.public_key, keys.client);
  good.send_all(frame(1, 1, d.token()));
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(d.frame("rho_00000001.png", "good")); }, 20s)) << d.log();
  ASSERT_TRUE(wait_until([&] {
    const std::string log = d.log();
    return log.find("is not in the allow list") != std::string::npos &&
           log.find("does not decrypt") != std::string::npos && (log.find("does not speak CURVE") != std::string::npos ||
            log.find("closed it during the handshake") != std::string::npos);
  }, 20s)) << d.log();
  // Still serving: a second frame of the good session after all the refusals.
  good.send_all({frame(1, 2, d.token())[1], frame(1, 2, d.token())[2]});
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(d.frame("rho_00000002.png", "good")); }, 20s)) << d.log();
  EXPECT_EQ(d.stop(), 0);

  const std::string log = d.log();
  EXPECT_FALSE(std::filesystem::exists(d.dir().path() + "/out/intruder")) << log;
  EXPECT_EQ(log.find("session 2 begins"), std::string::npos) << log;
  EXPECT_NE(log.find("refused a connection from 127.0.0.1: its key " + stranger->public_key), std::string::npos) << log;
  EXPECT_EQ(log.find("wrong_token"), std::string::npos) << "refused in the handshake, not by the token: " << log;
  // Refused peers retry, so each may be counted more than once.
  const std::size_t at = log.find(" connection(s) refused by CURVE");
  ASSERT_NE(at, std::string::npos) << log;
  const std::size_t from = log.rfind(", ", at);
  EXPECT_GE(std::stoul(log.substr(from + 2, at - from - 2)), 3u) << log;
  std::printf("%s", log.c_str());  // the refusals, for the record
}

TEST(DaemonCurve, NonLoopbackNeedsCurveOrInsecure) {
  Keys keys;
  CompositorOptions o;
  o.listen = "tcp://0.0.0.0:5999";
  const std::string why = check_options(o);
  EXPECT_NE(why.find("no --curve-secret is given"), std::string::npos) << why;
  EXPECT_NE(why.find("--insecure"), std::string::npos) << why;
  o.curve = keys.server;
  EXPECT_EQ(check_options(o), "");
  o.tap = "tcp://10.0.0.1:5710";
  EXPECT_NE(check_options(o).find("the live tap is not encrypted"), std::string::npos);
}

}  // namespace
}  // namespace helio
