// The simulation side's ZmqSink hears the compositor's refusals (a daemon thread on tcp
// 127.0.0.1): a stale token, a protocol version the daemon does not speak, a full session
// table. Each stops the sink sending until what caused it changes: a contact file naming the
// right compositor, or (a full table) the retry after kSessionRetry.
#include <gtest/gtest.h>

#include <filesystem>

#include "compositor/contact_file.hpp"
#include "proto/token.hpp"
#include "sim_side/transport/refusal.hpp"
#include "sim_side/transport/zmq_sink.hpp"
#include "tests/support/daemon_for_tests.hpp"
#include "tests/support/temp_dir.hpp"

namespace helio {
namespace {

using namespace std::chrono_literals;
using proto::AnswerKind;
using testing::wait_until;

proto::SessionBegin begin(std::uint64_t id) {
  proto::SessionBegin s;
  s.session_id = id;
  s.simulation_name = "sim" + std::to_string(id);
  s.output_folder = "out";
  s.region_width = s.canvas_width = s.region_height = s.canvas_height = 8;
  s.scenes = {proto::SceneInfo{}};
  s.scenes[0].prefix = "rho_";
  return s;
}

// The contact file of `d` with `token`, at `path`.
void write_contact(const testing::DaemonThread& d, const std::string& path, const proto::SessionToken& token) {
  ContactInfo c;
  c.endpoints = {d.endpoint()};
  c.token_hex = proto::to_hex(token);
  c.pid = 1;
  ASSERT_EQ(write_contact_file(path, c), "");
}

// The contact file `d` would write: its endpoint and its token.
std::string group_contact(const testing::DaemonThread& d) {
  const std::string path = d.dir().file("group.contact");
  write_contact(d, path, d.token());
  return path;
}

// Reads answers (as each frame's ready() does) until the sink is refused or `limit` passes.
bool refused_within(ZmqSink& sink, std::chrono::milliseconds limit) {
  return wait_until([&] {
    sink.ready(nullptr);
    return sink.refusal().has_value();
  }, limit);
}

TEST(SinkAnswers, AStaleTokenStopsSendingUntilTheContactFileNamesTheRightCompositor) {
  testing::DaemonThread d(testing::DaemonThread::Tcp{});
  ASSERT_TRUE(d.running()) << d.log();
  const std::string contact = d.dir().file("stale.contact");
  write_contact(d, contact, proto::make_token());
  ZmqSink sink(contact, "");
  bool reconnected = false;
  ASSERT_TRUE(sink.ready(&reconnected));
  ASSERT_TRUE(sink.send(0, proto::encode(begin(1), sink.token()).bytes));
  ASSERT_TRUE(refused_within(sink, 5000ms)) << d.log();
  EXPECT_EQ(sink.refusal(), AnswerKind::wrong_token);
  EXPECT_FALSE(sink.accepted());
  EXPECT_FALSE(sink.ready(nullptr)) << "a refused sink sends nothing more";

  std::this_thread::sleep_for(20ms);  // a new modification time
  write_contact(d, contact, d.token());
  ASSERT_TRUE(sink.ready(&reconnected));
  EXPECT_TRUE(reconnected) << "the session is announced again to the compositor found";
  EXPECT_FALSE(sink.refusal());
  ASSERT_TRUE(sink.send(0, proto::encode(begin(1), sink.token()).bytes));
  sink.listen(5000ms);
  EXPECT_TRUE(sink.accepted()) << d.log();
  EXPECT_FALSE(sink.refusal());
}

TEST(SinkAnswers, AForeignProtocolVersionIsHeardAsSuch) {
  testing::DaemonThread d(testing::DaemonThread::Tcp{});
  ASSERT_TRUE(d.running()) << d.log();
  ZmqSink sink(group_contact(d), "");
  ASSERT_TRUE(sink.ready(nullptr));
  std::vector<std::uint8_t> b = proto::encode(begin(2), sink.token()).bytes;
  b[4] = static_cast<std::uint8_t>(proto::kProtocolVersion + 1);  // a build of another release
  ASSERT_TRUE(sink.send(0, b));
  ASSERT_TRUE(refused_within(sink, 5000ms)) << d.log();
  EXPECT_EQ(sink.refusal(), AnswerKind::foreign_version);
  EXPECT_FALSE(sink.ready(nullptr));
}

TEST(SinkAnswers, AFullSessionTableIsAskedAgainAfterTheRetryInterval) {
  CompositorOptions o;
  o.max_sessions = 1;
  testing::DaemonThread d(testing::DaemonThread::Tcp{}, o);
  ASSERT_TRUE(d.running()) << d.log();
  zmq::socket_t first = d.sender();
  first.send(zmq::buffer(proto::encode(begin(1), d.token()).bytes), zmq::send_flags::none);
  ASSERT_EQ(testing::DaemonThread::next_answer(first, 3000ms)->kind, AnswerKind::accepted);

  ZmqSink sink(group_contact(d), "");
  ASSERT_TRUE(sink.ready(nullptr));
  ASSERT_TRUE(sink.send(0, proto::encode(begin(2), sink.token()).bytes));
  const auto sent_at = std::chrono::steady_clock::now();
  ASSERT_TRUE(refused_within(sink, 5000ms)) << d.log();
  EXPECT_EQ(sink.refusal(), AnswerKind::too_many_sessions);

  proto::SessionEnd end;  // the other session ends: its place is free
  end.session_id = 1;
  first.send(zmq::buffer(proto::encode(end, d.token()).bytes), zmq::send_flags::none);
  bool reconnected = false;
  ASSERT_TRUE(wait_until([&] { return sink.ready(&reconnected); }, kSessionRetry + 3s));
  EXPECT_GE(std::chrono::steady_clock::now() - sent_at, kSessionRetry - 100ms) << "asked again too soon";
  EXPECT_TRUE(reconnected) << "the retry announces the session again";
  ASSERT_TRUE(sink.send(0, proto::encode(begin(2), sink.token()).bytes));
  sink.listen(5000ms);
  EXPECT_TRUE(sink.accepted()) << d.log();
  EXPECT_FALSE(sink.refusal());
}

// What the sink has sent and the compositor has not yet said it received: up while sending,
// down to less than kProgressEvery once the progress answers are read.
TEST(SinkAnswers, TheBacklogIsWhatTheCompositorHasNotYetSaidItReceived) {
  testing::DaemonThread d(testing::DaemonThread::Tcp{});
  ASSERT_TRUE(d.running()) << d.log();
  ZmqSink sink(group_contact(d), "");
  ASSERT_TRUE(sink.ready(nullptr));
  ASSERT_TRUE(sink.send(0, proto::encode(begin(3), sink.token()).bytes));
  proto::SessionEnd end;  // a small message the daemon takes whatever it holds
  end.session_id = 99;
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(sink.send(0, proto::encode(end, sink.token()).bytes));
  EXPECT_EQ(sink.backlog(), 41u) << "nothing heard yet";
  EXPECT_TRUE(wait_until([&] {
    sink.ready(nullptr);
    return sink.backlog() < proto::kProgressEvery;
  }, 5000ms)) << sink.backlog();
}

// A connection lost, and a new one made: the compositor counts a new pipe from 0 and what the
// old one queued is gone, so the backlog starts again from nothing (it once stayed high for
// ever, every rank skipping every frame, after a reconnect the contact file never showed).
TEST(SinkAnswers, ALostConnectionTakesItsBacklogWithIt) {
  testing::TempDir dir;
  zmq::context_t ctx;
  auto router = std::make_unique<zmq::socket_t>(ctx, zmq::socket_type::router);
  router->set(zmq::sockopt::linger, 0);
  router->bind("tcp://127.0.0.1:0");
  const std::string endpoint = router->get(zmq::sockopt::last_endpoint);
  ContactInfo c;
  c.endpoints = {endpoint};
  c.token_hex = proto::to_hex(proto::make_token());
  c.pid = 1;
  ASSERT_EQ(write_contact_file(dir.file("c.contact"), c), "");
  ZmqSink sink(dir.file("c.contact"), "");
  ASSERT_TRUE(sink.ready(nullptr));
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(sink.send(0, {1, 2, 3}));  // the grace waits for the connection
  EXPECT_EQ(sink.backlog(), 100u) << "a compositor that answers nothing";

  router.reset();  // the compositor's end goes away
  ASSERT_TRUE(wait_until([&] {
    sink.ready(nullptr);
    return sink.backlog() == 0;
  }, 5000ms)) << sink.backlog();

  // Back on the same port: the sink's socket reconnects by itself, a new pipe from 0.
  router = std::make_unique<zmq::socket_t>(ctx, zmq::socket_type::router);
  router->set(zmq::sockopt::linger, 0);
  // ZeroMQ closes the old listener on its I/O thread: the port may take a moment to be free.
  ASSERT_TRUE(wait_until([&] {
    try {
      router->bind(endpoint);
      return true;
    } catch (const zmq::error_t&) {
      return false;
    }
  }, 5000ms)) << endpoint;
  std::uint64_t sent = 0;
  ASSERT_TRUE(wait_until([&] {
    sink.ready(nullptr);
    if (sink.send(0, {4})) ++sent;
    return sent >= 8;
  }, 10000ms));
  zmq::message_t id, m;
  ASSERT_TRUE(router->recv(id));
  ASSERT_TRUE(router->recv(m));
  // Played by the test: the new pipe's progress after 8 messages, as the daemon would say it.
  router->send(zmq::buffer(id.data(), id.size()), zmq::send_flags::sndmore);
  router->send(zmq::buffer(proto::encode_answer(AnswerKind::progress, 0, 8)), zmq::send_flags::none);
  EXPECT_TRUE(wait_until([&] {
    sink.ready(nullptr);
    return sink.backlog() == 0;
  }, 5000ms)) << sink.backlog() << " after " << sent << " sent on the new pipe";
}

TEST(Refusal, TheLineNamesEachCauseTheContactFileAndWhatToDo) {
  const std::string token = explain_refusals(refusal_bit(AnswerKind::wrong_token), "run/compositor.contact");
  EXPECT_NE(token.find("the compositor of run/compositor.contact refuses"), std::string::npos) << token;
  EXPECT_NE(token.find("session token"), std::string::npos) << token;
  EXPECT_NE(token.find("restart helio-compositor so it rewrites run/compositor.contact"), std::string::npos) << token;
  const std::string both =
      explain_refusals(refusal_bit(AnswerKind::foreign_version) | refusal_bit(AnswerKind::too_many_sessions), "c");
  EXPECT_NE(both.find("protocol version"), std::string::npos) << both;
  EXPECT_NE(both.find("--max-sessions"), std::string::npos) << both;
  EXPECT_EQ(both.find("session token"), std::string::npos) << both;
  EXPECT_EQ(refusal_bit(AnswerKind::accepted), 0u);
  EXPECT_EQ(refusal_bit(std::nullopt), 0u);
  for (AnswerKind k : {AnswerKind::wrong_token, AnswerKind::too_many_sessions, AnswerKind::foreign_version})
    EXPECT_EQ(refusal_bit(k) & ~kRefusalBits, 0u);
}

}  // namespace
}  // namespace helio
