// helio-tap: watches a compositor's live tap. Prints one line per finished frame and, with
// --save, keeps the latest PNG of each scene as DIR/<prefix>latest.png (replaced atomically,
// so an image viewer polling the file never sees half an image).
//   helio-tap tcp://127.0.0.1:5701 [--scene PREFIX] [--save DIR] [--count N] [--timeout S]
// Exit status: 0 when --count frames arrived (or, without --count, on timeout or a signal),
// 1 when --timeout seconds passed without a frame before --count was reached, 2 on usage errors.
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <zmq.hpp>

#include "compositor/atomic_file.hpp"
#include "compositor/tap_header.hpp"

namespace {

constexpr const char* kUsage =
    "usage: helio-tap ENDPOINT [--scene PREFIX] [--save DIR] [--count N] [--timeout S]\n"
    "  ENDPOINT       the compositor's tap, e.g. tcp://127.0.0.1:5701 (see its contact file)\n"
    "  --scene PREFIX only frames of the scene with this file prefix\n"
    "  --save DIR     keep the latest PNG of each scene as DIR/<prefix>latest.png\n"
    "  --count N      exit after N frames\n"
    "  --timeout S    give up after S seconds without a frame\n";

volatile std::sig_atomic_t g_interrupted = 0;  // set by the signal handler only
void on_signal(int) { g_interrupted = 1; }

// Reports the moment the connection is up, so scripts and tests can start sending then.
class ConnectMonitor : public zmq::monitor_t {
 public:
  bool connected = false;
  void on_event_connected(const zmq_event_t&, const char* addr) override {
    connected = true;
    std::printf("helio-tap: connected to %s\n", addr);
    std::fflush(stdout);
  }
};

bool safe_prefix(const std::string& p) {
  return p.find_first_of("/\\") == std::string::npos && p != "." && p != "..";
}

}  // namespace

int main(int argc, char** argv) {
  std::string endpoint, scene, save;
  long count = 0;
  double timeout = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "helio-tap: %s needs a value\n%s", flag, kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--scene") {
      scene = value("--scene");
    } else if (a == "--save") {
      save = value("--save");
    } else if (a == "--count" || a == "--timeout") {
      const char* v = value(a.c_str());
      const char* end = v + std::strlen(v);
      const bool ok = a == "--count" ? std::from_chars(v, end, count).ptr == end && count > 0
                                     : std::from_chars(v, end, timeout).ptr == end && timeout > 0;
      if (!ok || v == end) {
        std::fprintf(stderr, "helio-tap: %s: expected a positive number, got \"%s\"\n%s", a.c_str(), v, kUsage);
        return 2;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "helio-tap: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    } else if (endpoint.empty()) {
      endpoint = a;
    } else {
      std::fprintf(stderr, "helio-tap: more than one endpoint (\"%s\", \"%s\")\n%s", endpoint.c_str(), a.c_str(), kUsage);
      return 2;
    }
  }
  if (endpoint.empty()) {
    std::fprintf(stderr, "helio-tap: no endpoint given\n%s", kUsage);
    return 2;
  }
  if (!save.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(save, ec);
    if (ec) {
      std::fprintf(stderr, "helio-tap: --save %s: %s\n", save.c_str(), ec.message().c_str());
      return 2;
    }
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  zmq::context_t ctx;
  zmq::socket_t sub(ctx, zmq::socket_type::sub);
  ConnectMonitor monitor;
  try {
    monitor.init(sub, "inproc://helio-tap-monitor", ZMQ_EVENT_CONNECTED);
    sub.set(zmq::sockopt::subscribe, scene);  // prefix match; the exact topic is checked below
    sub.set(zmq::sockopt::linger, 0);
    sub.connect(endpoint);
  } catch (const zmq::error_t& e) {
    std::fprintf(stderr, "helio-tap: cannot connect to %s: %s\n", endpoint.c_str(), e.what());
    return 2;
  }

  long frames = 0;
  auto last = std::chrono::steady_clock::now();
  while (!g_interrupted && (count == 0 || frames < count)) {
    if (!monitor.connected) monitor.check_event(0);
    zmq::pollitem_t item{sub.handle(), 0, ZMQ_POLLIN, 0};
    try {
      zmq::poll(&item, 1, std::chrono::milliseconds(50));
    } catch (const zmq::error_t& e) {
      if (e.num() == EINTR) continue;
      throw;
    }
    if (!(item.revents & ZMQ_POLLIN)) {
      if (timeout > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() > timeout) {
        std::fprintf(stderr, "helio-tap: no frame for %g s, giving up after %ld frame(s)\n", timeout, frames);
        return count > 0 ? 1 : 0;
      }
      continue;
    }
    std::vector<zmq::message_t> parts;
    for (bool more = true; more;) {
      zmq::message_t m;
      if (!sub.recv(m, zmq::recv_flags::dontwait)) break;
      more = m.more();
      parts.push_back(std::move(m));
    }
    if (parts.size() != 3) {
      std::fprintf(stderr, "helio-tap: ignored a message of %zu part(s), expected 3\n", parts.size());
      continue;
    }
    const std::string topic = parts[0].to_string();
    if (!scene.empty() && topic != scene) continue;  // "N_" subscribed, "N_x_" arrived
    const helio::TapHeaderParse h = helio::parse_tap_header(parts[1].to_string());
    if (!h.ok()) {
      std::fprintf(stderr, "helio-tap: ignored a frame: %s\n", h.error.c_str());
      continue;
    }
    last = std::chrono::steady_clock::now();
    ++frames;
    const helio::TapHeader& t = h.header;
    std::string status = "complete";
    if (!t.missing_ranks.empty()) {
      status = "missing sim ranks";
      for (std::size_t i = 0; i < t.missing_ranks.size(); ++i)
        status += (i ? ", " : " ") + std::to_string(t.missing_ranks[i]);
    }
    std::string saved;
    if (!save.empty()) {
      if (!safe_prefix(topic)) {
        saved = " (not saved: topic is not a file name)";
      } else {
        const std::string path = save + "/" + topic + "latest.png";
        const std::string err = helio::write_file_atomically(path, [&](std::FILE* f) -> std::string {
          return std::fwrite(parts[2].data(), 1, parts[2].size(), f) == parts[2].size() ? "" : "short write";
        });
        saved = err.empty() ? " -> " + path : " (not saved: " + err + ")";
      }
    }
    std::printf("cycle %08llu scene %u %s(%s) %ux%u t=%g: %zu B png, %llu B received, composite %.2f ms, "
                "encode %.2f ms, %s%s\n",
                static_cast<unsigned long long>(t.cycle), t.scene, topic.c_str(), t.field.c_str(), t.width, t.height,
                t.time, parts[2].size(), static_cast<unsigned long long>(t.bytes), t.composite_ms, t.encode_ms,
                status.c_str(), saved.c_str());
    std::fflush(stdout);
  }
  return 0;
}
