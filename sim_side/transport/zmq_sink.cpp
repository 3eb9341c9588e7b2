#include "sim_side/transport/zmq_sink.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstring>
#include <thread>
#include <zmq.hpp>

#include "proto/curve_keys.hpp"
#include "proto/token.hpp"

namespace helio {

std::string contact_path_for(const std::string& endpoint) {
  if (endpoint.empty() || endpoint.rfind("tcp://", 0) == 0 || endpoint.rfind("ipc://", 0) == 0)
    return "compositor.contact";
  return endpoint;
}

ZmqSink::ZmqSink(std::string contact_path, std::string expected_endpoint, std::function<void(Severity, const std::string&)> log,
                 CurveClientFiles curve)
    : contact_path_(std::move(contact_path)),
      expected_endpoint_(std::move(expected_endpoint)),
      log_(std::move(log)),
      curve_files_(std::move(curve)),
      context_(std::make_unique<zmq::context_t>(1)) {}

std::string ZmqSink::curve_for(const std::string& contact_public, CurveClient& out) const {
  out = {};
  const CurveClientFiles& f = curve_files_;
  if (f.client_key.empty()) {
    if (!f.server_key.empty())
      return "render.compositor.server_key is set but client_key is not: CURVE needs both (the client.key "
             "and server.pub that helio-compositor --keygen writes)";
    if (!contact_public.empty())
      return "the compositor of " + contact_path_ + " requires CURVE: set [render.compositor] client_key "
             "(and server_key) to the key files from helio-compositor --keygen";
    return {};
  }
  const proto::CurveKeyReadResult mine = proto::read_key_file(f.client_key, true);
  if (!mine.ok()) return "render.compositor.client_key: " + mine.error;
  std::string server = contact_public;
  if (!f.server_key.empty()) {
    const proto::CurveKeyReadResult s = proto::read_key_file(f.server_key, false);
    if (!s.ok()) return "render.compositor.server_key: " + s.error;
    if (!contact_public.empty() && contact_public != s.keys.public_key)
      return "the compositor's public key in " + contact_path_ + " is not the one in " + f.server_key +
             " (new keys on one side only?)";
    server = s.keys.public_key;
  }
  if (server.empty())
    return "render.compositor.client_key is set but the compositor's public key is unknown: set server_key, "
           "or start the compositor with --curve-secret so its contact file carries it";
  out.server_public = server;
  out.public_key = mine.keys.public_key;
  out.secret_key = mine.keys.secret_key;
  return {};
}

ZmqSink::ZmqSink(std::vector<std::string> endpoints, const proto::SessionToken& token,
                 std::function<void(Severity, const std::string&)> log)
    : log_(std::move(log)), context_(std::make_unique<zmq::context_t>(1)), token_(token), fixed_(true) {
  connect(endpoints);
}

ZmqSink::~ZmqSink() {
  monitors_.clear();
  sockets_.clear();  // linger (set per socket) bounds how long queued frames may still go out
  context_.reset();
}

bool ZmqSink::connect(const std::vector<std::string>& endpoints) {
  monitors_.clear();
  sockets_.clear();
  delivered_.assign(endpoints.size(), false);
  refused_.assign(endpoints.size(), std::nullopt);
  accepted_.assign(endpoints.size(), false);
  sent_.assign(endpoints.size(), 0);
  received_.assign(endpoints.size(), 0);
  for (const std::string& e : endpoints) {
    auto s = std::make_unique<zmq::socket_t>(*context_, zmq::socket_type::dealer);
    s->set(zmq::sockopt::linger, 2000);   // finish() may still deliver the last frames
    s->set(zmq::sockopt::sndhwm, 256);    // bounded memory when the compositor is slow
    // From a contact file the compositor may be gone: queue only on live connections, so an
    // absent compositor costs no memory. A fixed (embedded) one exists: let early frames wait.
    s->set(zmq::sockopt::immediate, fixed_ ? 0 : 1);
    if (!curve_.server_public.empty()) {
      s->set(zmq::sockopt::curve_serverkey, curve_.server_public);
      s->set(zmq::sockopt::curve_publickey, curve_.public_key);
      s->set(zmq::sockopt::curve_secretkey, curve_.secret_key);
    }
    std::unique_ptr<zmq::socket_t> monitor;
    try {
      if (!fixed_) {  // inproc (the embedded compositor) has no connection events and never drops
        const std::string at = "inproc://helio-sink-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)) + "-" +
                               std::to_string(++monitor_serial_);
        if (zmq_socket_monitor(s->handle(), at.c_str(), ZMQ_EVENT_CONNECTED | ZMQ_EVENT_DISCONNECTED) != 0)
          throw zmq::error_t();
        monitor = std::make_unique<zmq::socket_t>(*context_, zmq::socket_type::pair);
        monitor->connect(at);
      }
      s->connect(e);
    } catch (const zmq::error_t& err) {
      problem_ = "cannot connect to " + e + ": " + err.what();
      if (log_) log_(Severity::warning, problem_);
      monitors_.clear();
      sockets_.clear();
      return false;
    }
    sockets_.push_back(std::move(s));
    monitors_.push_back(std::move(monitor));
  }
  connected_at_ = std::chrono::steady_clock::now();
  return true;
}

std::optional<proto::AnswerKind> ZmqSink::refusal() const {
  for (const auto& r : refused_)
    if (r) return r;
  return std::nullopt;
}

void ZmqSink::read_connection_events() {
  for (std::size_t c = 0; c < monitors_.size(); ++c) {
    if (!monitors_[c]) continue;
    for (;;) {
      zmq::message_t event, address;
      try {
        if (!monitors_[c]->recv(event, zmq::recv_flags::dontwait)) break;
        if (event.more()) (void)monitors_[c]->recv(address, zmq::recv_flags::dontwait);
      } catch (const zmq::error_t&) {
        break;
      }
      if (event.size() < sizeof(std::uint16_t)) continue;
      std::uint16_t kind = 0;
      std::memcpy(&kind, event.data(), sizeof kind);  // host order, as libzmq writes it
      if (kind == ZMQ_EVENT_CONNECTED) sent_[c] = received_[c] = 0;   // the compositor counts this pipe from 0
      if (kind == ZMQ_EVENT_DISCONNECTED) sent_[c] = received_[c];    // what it queued is gone
    }
  }
}

void ZmqSink::read_answers() {
  read_connection_events();
  for (std::size_t c = 0; c < sockets_.size(); ++c) {
    for (int i = 0; i < 256; ++i) {  // bounded: a few answers per frame at most
      zmq::message_t m;
      try {
        if (!sockets_[c]->recv(m, zmq::recv_flags::dontwait)) break;
      } catch (const zmq::error_t&) {
        break;
      }
      const std::optional<proto::Answer> a = proto::decode_answer({static_cast<const std::uint8_t*>(m.data()), m.size()});
      if (!a) continue;  // not an answer of ours: nothing to act on
      if (a->kind == proto::AnswerKind::progress) {
        received_[c] = std::max(received_[c], a->received);
      } else if (a->kind == proto::AnswerKind::accepted) {
        accepted_[c] = true;
        refused_[c].reset();  // a retry that found room
      } else {
        if (!refused_[c]) refused_at_ = std::chrono::steady_clock::now();
        refused_[c] = a->kind;
      }
    }
  }
}

std::uint64_t ZmqSink::backlog() const {
  std::uint64_t most = 0;
  for (std::size_t c = 0; c < sent_.size(); ++c) most = std::max(most, sent_[c] - std::min(sent_[c], received_[c]));
  return most;
}

bool ZmqSink::accepted() const {
  return std::find(accepted_.begin(), accepted_.end(), true) != accepted_.end();
}

void ZmqSink::listen(std::chrono::milliseconds wait) {
  const auto until = std::chrono::steady_clock::now() + wait;
  for (;;) {
    read_answers();
    if (accepted() || refusal() || std::chrono::steady_clock::now() >= until) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

bool ZmqSink::ready(bool* reconnected) {
  if (reconnected) *reconnected = false;
  read_answers();
  const std::optional<proto::AnswerKind> refused = refusal();
  if (refused == proto::AnswerKind::too_many_sessions && std::chrono::steady_clock::now() - refused_at_ >= kSessionRetry) {
    // The table may have room now: ask again, as for a new compositor (the session is announced anew).
    refused_.assign(sockets_.size(), std::nullopt);
    accepted_.assign(sockets_.size(), false);
    if (reconnected) *reconnected = true;
    return !sockets_.empty();
  }
  const bool live = !sockets_.empty() && !refused;  // a refused connection is not worth keeping
  if (fixed_) return live;
  struct stat st {};
  if (::stat(contact_path_.c_str(), &st) != 0) return live;  // keep a live connection
  if (!sockets_.empty() && st.st_mtim.tv_sec == seen_mtime_.tv_sec && st.st_mtim.tv_nsec == seen_mtime_.tv_nsec)
    return live;
  const proto::ContactReadResult c = proto::read_contact_file(contact_path_);
  const auto token = c.ok() ? proto::token_from_hex(c.info.token_hex) : std::nullopt;
  std::string problem;
  if (!c.ok()) problem = c.error;
  else if (!token) problem = contact_path_ + ": token is not 64 hex digits";
  else if (c.info.endpoints.empty()) problem = contact_path_ + ": no endpoints";
  else if (!expected_endpoint_.empty() && c.info.endpoints.front() != expected_endpoint_)
    problem = contact_path_ + ": its first endpoint " + c.info.endpoints.front() +
              " is not the configured render.compositor.endpoint " + expected_endpoint_;
  CurveClient curve;
  if (problem.empty()) problem = curve_for(c.info.curve_public, curve);
  if (!problem.empty()) {
    if (problem != problem_ && log_) log_(Severity::warning, problem);
    problem_ = problem;
    return live;
  }
  problem_.clear();
  seen_mtime_ = st.st_mtim;
  curve_ = curve;
  if (!connect(c.info.endpoints)) return false;
  token_ = *token;
  if (log_)
    log_(Severity::info, "connected to " + std::to_string(sockets_.size()) + " compositor rank(s) from " +
                             contact_path_ + (curve_.server_public.empty() ? "" : " (CURVE)"));
  if (reconnected) *reconnected = true;
  return true;
}

bool ZmqSink::send(int compositor_rank, std::vector<std::uint8_t> message) {
  if (compositor_rank < 0 || compositor_rank >= static_cast<int>(sockets_.size())) return false;
  // Connecting is asynchronous and sockets refuse messages until it completes: just after a
  // (re)connection, retry for a moment instead of dropping the first frames. This runs on the
  // render thread, never on the time step. 2 s was too short for the handshake on a machine
  // whose cores are all busy (a sanitizer build's pipeline test dropped its first frames).
  // Once a socket has delivered, a refusal means the compositor went away: drop at once
  // rather than hold the render thread (and whatever waits on it) through the grace.
  const auto grace = std::chrono::seconds(5);
  const auto c = static_cast<std::size_t>(compositor_rank);
  for (;;) {
    try {
      if (sockets_[c]->send(zmq::buffer(message), zmq::send_flags::dontwait)) {
        delivered_[c] = true;
        ++sent_[c];
        return true;
      }
    } catch (const zmq::error_t&) {
      return false;
    }
    if (delivered_[c] || std::chrono::steady_clock::now() - connected_at_ > grace) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace helio
