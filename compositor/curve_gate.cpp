#include "compositor/curve_gate.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iterator>

#include <zmq_addon.hpp>

#include "compositor/curve_keygen.hpp"
#include "compositor/daemon_log.hpp"
#include "proto/curve_keys.hpp"

namespace helio {
namespace {

constexpr const char* kZapEndpoint = "inproc://zeromq.zap.01";  // fixed by RFC 27
constexpr auto kPoll = std::chrono::milliseconds(100);        // how soon a stop is noticed

std::string z85(const void* data, std::size_t size) {
  char out[proto::kZ85KeySize + 1] = {};
  if (size != 32 || !zmq_z85_encode(out, static_cast<const std::uint8_t*>(data), size)) return "?";
  return out;
}

// Why a handshake failed, and the log category (each kind has its own rate limit, so a peer
// retrying one mistake cannot hide another).
std::pair<const char*, const char*> handshake_reason(std::uint16_t event, std::uint32_t value) {
  if (event == ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL)
    return {"curve-closed", "the peer closed it during the handshake (no CURVE keys, or not a ZeroMQ peer?)"};
  switch (value) {
    case ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH: return {"curve-plain", "the peer does not speak CURVE (no client key?)"};
    case ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC: return {"curve-decrypt", "its handshake does not decrypt (wrong server key?)"};
    default: return {"curve-protocol", "a malformed CURVE handshake"};
  }
}

}  // namespace

CurveServerLoad load_curve_server_keys(const std::string& path) {
  CurveServerLoad r;
  const proto::CurveKeyReadResult f = proto::read_key_file(path, true);
  if (!f.ok()) {
    r.error = f.error;
    return r;
  }
  if (!curve_pair_matches(f.keys.public_key, f.keys.secret_key)) {
    r.error = path + ": the public key is not the one its secret key yields (a damaged or mixed-up file)";
    return r;
  }
  if (f.keys.allow.empty()) {
    r.error = path + ": no `allow` list, so no simulation could connect (use the server.key that "
                     "helio-compositor --keygen writes, or add the simulations' public keys)";
    return r;
  }
  r.keys.public_key = f.keys.public_key;
  r.keys.secret_key = f.keys.secret_key;
  r.keys.allow = f.keys.allow;
  r.keys.source = path;
  return r;
}

void make_curve_server(zmq::socket_t& socket, const CurveServerKeys& keys) {
  socket.set(zmq::sockopt::curve_server, 1);
  socket.set(zmq::sockopt::curve_secretkey, keys.secret_key);
  socket.set(zmq::sockopt::zap_domain, "heliograph");
}

CurveGate::CurveGate(zmq::context_t& context, CurveServerKeys keys, std::FILE* log, int rank)
    : context_(context), keys_(std::move(keys)), log_(log, rank), zap_(context, zmq::socket_type::rep) {
  zap_.set(zmq::sockopt::linger, 0);
  zap_.bind(kZapEndpoint);
}

CurveGate::~CurveGate() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  for (zmq::socket_t* s : watched_) zmq_socket_monitor(s->handle(), nullptr, 0);
}

void CurveGate::watch(zmq::socket_t& socket) {
  const std::string address = "inproc://helio-curve-monitor-" + std::to_string(watched_.size()) + "-" +
                              std::to_string(reinterpret_cast<std::uintptr_t>(this));
  if (zmq_socket_monitor(socket.handle(), address.c_str(),
                         ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL | ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL) != 0)
    throw zmq::error_t();
  auto m = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::pair);
  m->set(zmq::sockopt::linger, 0);
  m->connect(address);
  monitors_.push_back(std::move(m));
  watched_.push_back(&socket);
}

void CurveGate::start() {
  thread_ = std::thread([this] { serve(); });
}

void CurveGate::refuse(const char* category, const std::string& text) {
  ++refused_;
  log_.limited(category, "refused a connection " + text, DaemonLog::Clock::now());
}

void CurveGate::serve() {
  std::vector<zmq::pollitem_t> items;
  items.push_back({zap_.handle(), 0, ZMQ_POLLIN, 0});
  for (auto& m : monitors_) items.push_back({m->handle(), 0, ZMQ_POLLIN, 0});
  while (!stop_.load()) {
    try {
      zmq::poll(items.data(), items.size(), kPoll);
      if (items[0].revents & ZMQ_POLLIN) answer_zap();
      for (std::size_t i = 1; i < items.size(); ++i)
        if (items[i].revents & ZMQ_POLLIN) read_monitor(*monitors_[i - 1]);
    } catch (const zmq::error_t& e) {
      if (e.num() == ETERM) return;
      if (e.num() != EINTR)
        log_.limited("curve-error", std::string("warning: CURVE gate: ") + e.what(), DaemonLog::Clock::now());
    }
  }
}

void CurveGate::answer_zap() {
  std::vector<zmq::message_t> req;
  if (!zmq::recv_multipart(zap_, std::back_inserter(req), zmq::recv_flags::dontwait)) return;
  // version, request id, domain, address, routing id, mechanism, credentials...
  const bool curve = req.size() >= 7 && req[5].to_string_view() == "CURVE";
  const std::string key = curve ? z85(req[6].data(), req[6].size()) : "";
  const bool allowed = curve && std::find(keys_.allow.begin(), keys_.allow.end(), key) != keys_.allow.end();
  if (!allowed)
    refuse("curve-key", "from " + (req.size() >= 4 ? req[3].to_string() : std::string("?")) + ": its key " + key +
           " is not in the allow list of " + keys_.source);
  const zmq::const_buffer id = req.size() > 1 ? zmq::buffer(req[1].data(), req[1].size()) : zmq::const_buffer();
  const std::vector<zmq::const_buffer> reply = {zmq::str_buffer("1.0"), id,
                                                allowed ? zmq::str_buffer("200") : zmq::str_buffer("400"),
                                                allowed ? zmq::str_buffer("OK") : zmq::str_buffer("key not allowed"),
                                                zmq::str_buffer(""), zmq::str_buffer("")};
  zmq::send_multipart(zap_, reply);
}

void CurveGate::read_monitor(zmq::socket_t& monitor) {
  zmq::message_t event, address;
  if (!monitor.recv(event, zmq::recv_flags::dontwait)) return;
  if (event.more() && !monitor.recv(address, zmq::recv_flags::dontwait)) return;
  if (event.size() < 6) return;
  std::uint16_t id = 0;
  std::uint32_t value = 0;
  std::memcpy(&id, event.data(), 2);
  std::memcpy(&value, static_cast<const char*>(event.data()) + 2, 4);
  const auto [category, why] = handshake_reason(id, value);
  refuse(category, "on " + address.to_string() + ": " + why);
}

}  // namespace helio
