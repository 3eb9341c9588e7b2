#pragma once
// The compositor's side of CURVE. Its listening sockets become CURVE servers holding the
// group's secret key, so every connection is encrypted and a peer must know the group's public
// key; a ZAP handler (ZeroMQ RFC 27) on its own thread then lets in only the simulation public
// keys of the key file's allow list. Refused handshakes (a key not allowed, a wrong server key,
// a peer without CURVE) never reach the daemon's loop: they are logged (rate-limited) and
// counted here.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "compositor/daemon_log.hpp"

namespace helio {

struct CurveServerKeys {
  std::string public_key, secret_key;  // Z85
  std::vector<std::string> allow;      // Z85 simulation public keys
  std::string source;                  // the key file, for messages
};

struct CurveServerLoad {
  CurveServerKeys keys;
  std::string error;  // names the file and what is wrong
  bool ok() const { return error.empty(); }
};

// Reads --curve-secret's file: a secret key private to its owner, the public key it yields,
// and at least one allowed simulation key.
CurveServerLoad load_curve_server_keys(const std::string& path);

// Makes `socket` a CURVE server with `keys`; call before bind.
void make_curve_server(zmq::socket_t& socket, const CurveServerKeys& keys);

class CurveGate {
 public:
  // Binds the context's ZAP endpoint (one gate per context); throws zmq::error_t when taken.
  CurveGate(zmq::context_t& context, CurveServerKeys keys, std::FILE* log, int rank);
  ~CurveGate();
  CurveGate(const CurveGate&) = delete;
  CurveGate& operator=(const CurveGate&) = delete;

  // Reports failed handshakes on `socket` (a CURVE server); call before start().
  void watch(zmq::socket_t& socket);
  void start();

  std::uint64_t refused() const { return refused_.load(); }

 private:
  void serve();
  void answer_zap();
  void read_monitor(zmq::socket_t& monitor);
  void refuse(const char* category, const std::string& text);

  zmq::context_t& context_;
  CurveServerKeys keys_;
  DaemonLog log_;  // used on the gate's thread only
  zmq::socket_t zap_;
  std::vector<std::unique_ptr<zmq::socket_t>> monitors_;
  std::vector<zmq::socket_t*> watched_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> refused_{0};
  std::thread thread_;
};

}  // namespace helio
