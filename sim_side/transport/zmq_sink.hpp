#pragma once
// The external compositor as a MessageSink: one ZeroMQ DEALER socket per compositor rank,
// found through the compositor's contact file. Sends never block (a full or unconnected
// socket drops the message), and a contact file that appears late or changes (a restarted
// compositor, with a new token) is picked up before the next frame. The compositor's answers
// (proto/answer.hpp) come back on the same sockets and are read before each frame: a refusal
// (a stale token, a protocol version it does not speak, a full session table) stops sending
// until the contact file names another compositor, or, for a full table, until a retry.
//
// CURVE: with a client key file ([render.compositor] client_key) every socket is a CURVE
// client holding that key pair; the compositor's public key comes from server_key's file, or
// else from the contact file. A compositor that asks for CURVE (its contact file carries a
// public key) while no client key is configured, an unreadable or unsafe key file, or two
// different server keys are reported (log) and leave the sink unconnected: frames drop and
// are counted, the simulation goes on.
#include <chrono>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "proto/contact.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/transport/message_sink.hpp"
#include "sim_side/transport/refusal.hpp"

namespace zmq {
class context_t;
class socket_t;
}  // namespace zmq

namespace helio {

// Where to find the compositor: `endpoint` is [render.compositor] endpoint or
// HELIO_COMPOSITOR: a contact file path, or a tcp:// / ipc:// endpoint (then the token comes
// from ./compositor.contact). Empty: ./compositor.contact.
std::string contact_path_for(const std::string& endpoint);

// Key files for CURVE (proto/curve_keys.hpp); both empty: plain connections.
struct CurveClientFiles {
  std::string server_key;  // the compositor's public key (server.pub); empty: from the contact file
  std::string client_key;  // this simulation's key pair (client.key, mode 0600)
};

class ZmqSink final : public MessageSink {
 public:
  // `log` receives one line per (re)connection and per problem with the contact file.
  ZmqSink(std::string contact_path, std::string expected_endpoint, std::function<void(Severity, const std::string&)> log = {},
          CurveClientFiles curve = {});
  // A compositor known up front (the embedded one): these endpoints and token, no contact file.
  ZmqSink(std::vector<std::string> endpoints, const proto::SessionToken& token,
          std::function<void(Severity, const std::string&)> log = {});
  ~ZmqSink() override;
  ZmqSink(const ZmqSink&) = delete;
  ZmqSink& operator=(const ZmqSink&) = delete;

  bool ready(bool* reconnected) override;
  int compositor_ranks() const override { return static_cast<int>(sockets_.size()); }
  const proto::SessionToken& token() const override { return token_; }
  bool send(int compositor_rank, std::vector<std::uint8_t> message) override;
  std::optional<proto::AnswerKind> refusal() const override;
  bool accepted() const override;
  std::uint64_t backlog() const override;
  void listen(std::chrono::milliseconds wait) override;
  std::string contact() const override { return contact_path_; }

  const std::string& last_problem() const { return problem_; }

 private:
  // The three Z85 keys of a CURVE client (all empty: plain).
  struct CurveClient {
    std::string server_public, public_key, secret_key;
  };

  std::string contact_path_, expected_endpoint_;
  std::function<void(Severity, const std::string&)> log_;
  CurveClientFiles curve_files_;
  CurveClient curve_;
  std::unique_ptr<zmq::context_t> context_;
  std::vector<std::unique_ptr<zmq::socket_t>> sockets_;
  // Per socket (tcp/ipc only): its connection events. A new connection is a new pipe at the
  // compositor, whose count of what arrived starts again, and a lost one takes what it queued.
  std::vector<std::unique_ptr<zmq::socket_t>> monitors_;
  std::vector<bool> delivered_;  // per socket: a send went through since the connection was made
  std::vector<std::optional<proto::AnswerKind>> refused_;  // per socket: its last refusal, if any
  std::vector<bool> accepted_;  // per socket: answered `accepted` since the connection was made
  std::vector<std::uint64_t> sent_, received_;  // per socket: messages sent, and reported received
  std::chrono::steady_clock::time_point refused_at_{};
  proto::SessionToken token_{};
  std::timespec seen_mtime_{};
  std::string problem_;
  bool fixed_ = false;
  std::uint64_t monitor_serial_ = 0;  // endpoints given, not read from a contact file
  std::chrono::steady_clock::time_point connected_at_{};

  bool connect(const std::vector<std::string>& endpoints);
  void read_answers();
  void read_connection_events();
  // The CURVE keys for a compositor whose contact file says `contact_public`, or a problem.
  std::string curve_for(const std::string& contact_public, CurveClient& out) const;
};

}  // namespace helio
