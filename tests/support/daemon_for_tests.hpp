#pragma once
// Test-only helper (header, so no library picks it up): a compositor daemon running on a
// thread of the test as the embedded mode runs it (one rank, MPI_COMM_SELF, so no MPI), its
// log in a file, its output under a fresh folder, stopped and joined when the object goes.
// By default it listens on an inproc endpoint and a DEALER socket is connected to it; with
// `listen_tcp` it binds a random free port on 127.0.0.1 and senders connect themselves.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include <zmq.hpp>

#include "compositor/daemon.hpp"
#include "tests/support/temp_dir.hpp"
#include "proto/answer.hpp"
#include "proto/messages.hpp"
#include "proto/token.hpp"

namespace helio::testing {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class Pred>
bool wait_until(Pred pred, std::chrono::steady_clock::duration limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

class DaemonThread {
 public:
  struct Tcp {};
  explicit DaemonThread(const std::string& name, CompositorOptions o = {}) : push_(ctx_, zmq::socket_type::dealer) {
    setup(o);
    options_.listen = "inproc://" + name;
    push_.set(zmq::sockopt::linger, 0);
    push_.connect(options_.listen);  // inproc may connect before the bind
    launch();
  }
  // Binds tcp://127.0.0.1:<random port>, retrying a taken one; see endpoint().
  DaemonThread(Tcp, CompositorOptions o = {}) : push_(ctx_, zmq::socket_type::dealer) {
    setup(o);
    std::mt19937 rng(std::random_device{}());
    for (int attempt = 0; attempt < 8; ++attempt) {
      options_.listen = "tcp://127.0.0.1:" + std::to_string(20000 + rng() % 12000);
      launch();
      if (wait_until([&] { return finished_ || log().find("listening on") != std::string::npos; },
                     std::chrono::seconds(10)) && !finished_)
        return;
      if (thread_.joinable()) thread_.join();
      finished_ = false;
    }
  }
  ~DaemonThread() { stop(); }
  DaemonThread(const DaemonThread&) = delete;
  DaemonThread& operator=(const DaemonThread&) = delete;

  void request_stop() { stop_ = true; }  // as the embedded mode's close() does; stop() joins
  int stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (log_) std::fclose(log_);
    log_ = nullptr;
    return rc_;
  }
  bool running() const { return thread_.joinable() && !finished_; }
  template <class M>
  void send(const M& msg) {
    const proto::EncodeResult e = proto::encode(msg, token_);
    if (!e.ok()) throw std::runtime_error(e.error);
    push_.send(zmq::buffer(e.bytes), zmq::send_flags::none);
  }
  void send_raw(const std::vector<std::uint8_t>& bytes) { push_.send(zmq::buffer(bytes), zmq::send_flags::none); }
  // The next answer (proto/answer.hpp) the daemon sent back on the test's own connection, or
  // nullopt when none comes within `wait`.
  std::optional<proto::Answer> answer(std::chrono::milliseconds wait = std::chrono::milliseconds(3000)) {
    return next_answer(push_, wait);
  }
  // Another sender: a connection of its own, so the daemon's answers to it are its own.
  zmq::socket_t sender() {
    zmq::socket_t s(ctx_, zmq::socket_type::dealer);
    s.set(zmq::sockopt::linger, 0);
    s.connect(options_.listen);
    return s;
  }
  static std::optional<proto::Answer> next_answer(zmq::socket_t& s, std::chrono::milliseconds wait) {
    s.set(zmq::sockopt::rcvtimeo, static_cast<int>(wait.count()));
    zmq::message_t m;
    if (!s.recv(m)) return std::nullopt;
    return proto::decode_answer({static_cast<const std::uint8_t*>(m.data()), m.size()});
  }
  std::string log() const { return slurp(log_path_); }
  const std::string& endpoint() const { return options_.listen; }
  const std::string& contact_path() const { return options_.contact_path; }
  const proto::SessionToken& token() const { return token_; }
  const TempDir& dir() const { return dir_; }
  std::string frame(const std::string& name, const std::string& simulation = "sim") const {
    return dir_.path() + "/out/" + simulation + "/renders/" + name;
  }
  zmq::context_t& context() { return ctx_; }

 private:
  void setup(CompositorOptions& o) {
    token_ = proto::make_token();
    log_path_ = dir_.file("daemon.log");
    log_ = std::fopen(log_path_.c_str(), "w");
    // No contact file unless asked for; a relative one goes into the test's folder.
    if (o.contact_path == CompositorOptions{}.contact_path) o.contact_path.clear();
    else if (!o.contact_path.empty() && o.contact_path[0] != '/') o.contact_path = dir_.file(o.contact_path);
    o.output_root = dir_.path();
    o.token = token_;
    o.log = log_;
    options_ = o;
  }
  void launch() {
    thread_ = std::thread([this] {
      rc_ = run_compositor(options_, MPI_COMM_SELF, ctx_, stop_);
      finished_ = true;
    });
  }

  TempDir dir_;
  zmq::context_t ctx_;
  zmq::socket_t push_;
  proto::SessionToken token_{};
  std::string log_path_;
  std::FILE* log_ = nullptr;
  CompositorOptions options_;
  std::atomic<bool> stop_{false}, finished_{false};
  int rc_ = -1;
  std::thread thread_;
};

}  // namespace helio::testing
