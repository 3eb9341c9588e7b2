// The daemon's answers (proto/answer.hpp): what a sender hears back on its own connection,
// for each cause a simulation can act on, and how often.
#include <gtest/gtest.h>

#include "proto/messages.hpp"
#include "proto/token.hpp"
#include "tests/support/daemon_for_tests.hpp"

namespace helio {
namespace {

using namespace std::chrono_literals;
using proto::AnswerKind;
using testing::DaemonThread;

proto::SessionBegin begin(std::uint64_t id) {
  proto::SessionBegin s;
  s.session_id = id;
  s.simulation_name = "sim" + std::to_string(id);
  s.output_folder = "out";
  s.sim_ranks = 2;
  s.region_width = s.canvas_width = 8;
  s.region_height = s.canvas_height = 8;
  s.scenes = {proto::SceneInfo{}};
  s.scenes[0].prefix = "f_";
  return s;
}

proto::Tile tile(std::uint64_t id, std::uint32_t rank) {
  proto::Tile t;
  t.session_id = id;
  t.cycle = 1;
  t.sim_rank = t.order_position = rank;
  t.canvas_width = t.canvas_height = 8;
  t.box = {0, 0, 0, 0};
  return t;
}

void send(zmq::socket_t& s, const std::vector<std::uint8_t>& bytes) { s.send(zmq::buffer(bytes), zmq::send_flags::none); }

TEST(DaemonAnswers, ASessionBeginIsAcceptedAndEachConnectionHearsItOnce) {
  DaemonThread d("answers-accepted");
  d.send(begin(7));
  const std::optional<proto::Answer> a = d.answer();
  ASSERT_TRUE(a) << d.log();
  EXPECT_EQ(a->kind, AnswerKind::accepted);
  EXPECT_EQ(a->session_id, 7u);
  EXPECT_EQ(a->version, proto::kProtocolVersion);
  // Another rank's connection is told once, at its first message; later ones go unanswered.
  zmq::socket_t other = d.sender();
  for (int i = 0; i < 3; ++i) send(other, proto::encode(tile(7, 1), d.token()).bytes);
  const std::optional<proto::Answer> b = DaemonThread::next_answer(other, 3000ms);
  ASSERT_TRUE(b) << d.log();
  EXPECT_EQ(b->kind, AnswerKind::accepted);
  EXPECT_FALSE(DaemonThread::next_answer(other, 300ms));
}

// A stale token is answered with the cause and nothing else: the answer is exactly what
// encode_answer makes of the cause and the sender's own session id.
TEST(DaemonAnswers, AWrongTokenIsAnsweredWithTheCauseOnlyAndAtMostOncePerSecond) {
  DaemonThread d("answers-token");
  const proto::SessionToken stale = proto::make_token();
  zmq::socket_t s = d.sender();
  for (int i = 0; i < 50; ++i) send(s, proto::encode(begin(9), stale).bytes);
  s.set(zmq::sockopt::rcvtimeo, 3000);
  zmq::message_t m;
  ASSERT_TRUE(s.recv(m)) << d.log();
  const std::vector<std::uint8_t> bytes(static_cast<const std::uint8_t*>(m.data()),
                                        static_cast<const std::uint8_t*>(m.data()) + m.size());
  EXPECT_EQ(bytes, proto::encode_answer(AnswerKind::wrong_token, 9));
  EXPECT_FALSE(DaemonThread::next_answer(s, 300ms)) << "50 bad messages within a second, one answer";
  std::this_thread::sleep_for(1000ms);
  send(s, proto::encode(begin(9), stale).bytes);
  const std::optional<proto::Answer> again = DaemonThread::next_answer(s, 3000ms);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->kind, AnswerKind::wrong_token);
  EXPECT_NE(d.log().find("wrong_token"), std::string::npos);
}

TEST(DaemonAnswers, AForeignProtocolVersionIsAnsweredWithTheCompositorsVersion) {
  DaemonThread d("answers-version");
  std::vector<std::uint8_t> b = proto::encode(begin(3), d.token()).bytes;
  b[4] = static_cast<std::uint8_t>(proto::kProtocolVersion + 1);
  d.send_raw(b);
  const std::optional<proto::Answer> a = d.answer();
  ASSERT_TRUE(a) << d.log();
  EXPECT_EQ(a->kind, AnswerKind::foreign_version);
  EXPECT_EQ(a->version, proto::kProtocolVersion);
  EXPECT_EQ(a->session_id, 0u) << "a header of another version is not read past its first bytes";
}

// The refused begin is answered; the session's tiles from other ranks are not (rank 0 tells
// them), and they wait in the hold; a retry once a session has ended is accepted.
TEST(DaemonAnswers, AFullSessionTableAnswersTheBeginAndARetryFindsRoom) {
  CompositorOptions o;
  o.max_sessions = 1;
  o.end_grace_s = 0.1;
  DaemonThread d("answers-sessions", o);
  d.send(begin(1));
  ASSERT_EQ(d.answer()->kind, AnswerKind::accepted);
  zmq::socket_t second = d.sender(), its_other_rank = d.sender();
  send(second, proto::encode(begin(2), d.token()).bytes);
  const std::optional<proto::Answer> refused = DaemonThread::next_answer(second, 3000ms);
  ASSERT_TRUE(refused) << d.log();
  EXPECT_EQ(refused->kind, AnswerKind::too_many_sessions);
  EXPECT_EQ(refused->session_id, 2u);
  send(its_other_rank, proto::encode(tile(2, 1), d.token()).bytes);
  EXPECT_FALSE(DaemonThread::next_answer(its_other_rank, 300ms)) << "neither refused nor accepted: not open";

  proto::SessionEnd end;
  end.session_id = 1;
  d.send(end);
  std::this_thread::sleep_for(200ms);
  send(second, proto::encode(begin(2), d.token()).bytes);
  const std::optional<proto::Answer> retry = DaemonThread::next_answer(second, 3000ms);
  ASSERT_TRUE(retry) << d.log();
  EXPECT_EQ(retry->kind, AnswerKind::accepted) << d.log();
}

// Every kProgressEvery-th message a connection delivers is answered with the count, the
// sender's measure of what is still on the way; a wrong token's messages do not count.
TEST(DaemonAnswers, EveryEighthMessageOfAConnectionIsAnsweredWithTheCountSoFar) {
  DaemonThread d("answers-progress");
  d.send(begin(5));
  ASSERT_EQ(d.answer()->kind, AnswerKind::accepted);
  zmq::socket_t s = d.sender();
  const proto::SessionToken stale = proto::make_token();
  for (int i = 0; i < 20; ++i) {
    send(s, proto::encode(tile(5, 0), d.token()).bytes);
    send(s, proto::encode(tile(5, 0), stale).bytes);
  }
  std::vector<std::uint64_t> counts;
  for (std::optional<proto::Answer> a; (a = DaemonThread::next_answer(s, 1000ms));)
    if (a->kind == AnswerKind::progress) counts.push_back(a->received);
  EXPECT_EQ(counts, (std::vector<std::uint64_t>{8, 16})) << d.log();
}

}  // namespace
}  // namespace helio
