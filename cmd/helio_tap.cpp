// helio-tap: watches a compositor's live tap. Prints one line per finished frame and, with
// --save, keeps the latest PNG of each scene as DIR/<prefix>latest.png (replaced atomically,
// so an image viewer polling the file never sees half an image). With --http it also serves
// a page of the latest frames of every scene, updated live (tap_web_server.hpp).
//   helio-tap tcp://127.0.0.1:5701 [--scene PREFIX] [--save DIR] [--count N] [--timeout S] [--status-every S]
//                                   [--http 127.0.0.1:8080 [--keep N] ...]   (tap_options.cpp)
// Exit status: 0 when --count frames arrived (or, without --count, on timeout or a signal),
// 1 when --timeout seconds passed without a frame before --count was reached, 2 on usage errors.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <zmq.hpp>

#include "io/atomic_file.hpp"
#include "tap/tap_feed.hpp"
#include "proto/tap_header.hpp"
#include "tap/tap_options.hpp"
#include "tap/tap_page.hpp"
#include "tap/tap_web_server.hpp"

namespace {

volatile std::sig_atomic_t g_interrupted = 0;  // set by the signal handler only
void on_signal(int) { g_interrupted = 1; }

std::int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Reports the connection coming and going, so scripts and tests can start sending once it is
// up, and the page can say when the compositor has stopped.
class LinkMonitor : public zmq::monitor_t {
 public:
  helio::TapFeed* feed = nullptr;
  bool connected = false;
  void on_event_connected(const zmq_event_t&, const char* addr) override {
    connected = true;
    std::printf("helio-tap: connected to %s\n", addr);
    std::fflush(stdout);
    if (feed) feed->set_link(helio::TapLink::connected, unix_ms());
  }
  void on_event_disconnected(const zmq_event_t&, const char* addr) override {
    connected = false;
    std::printf("helio-tap: disconnected from %s; waiting for the compositor to come back\n", addr);
    std::fflush(stdout);
    if (feed) feed->set_link(helio::TapLink::disconnected, unix_ms());
  }
};

bool safe_prefix(const std::string& p) {
  return p.find_first_of("/\\") == std::string::npos && p != "." && p != "..";
}

}  // namespace

int main(int argc, char** argv) {
  const helio::TapOptions opt = helio::parse_tap_options(std::vector<std::string>(argv + 1, argv + argc));
  if (opt.help) {
    std::fputs(helio::tap_usage(), stdout);
    return 0;
  }
  if (!opt.ok()) {
    std::fprintf(stderr, "helio-tap: %s\n%s", opt.error.c_str(), helio::tap_usage());
    return 2;
  }
  const std::string& endpoint = opt.endpoint;
  const std::string& scene = opt.scene;
  const std::string& save = opt.save;
  const long count = opt.count;
  const double timeout = opt.timeout;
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

  // The page: the feed outlives the server that reads it (declared first, destroyed last).
  std::unique_ptr<helio::TapFeed> feed;
  std::unique_ptr<helio::TapWebServer> web;
  if (!opt.bind.host.empty()) {
    helio::FeedSettings fs;
    fs.limits = opt.keep;
    fs.endpoint = endpoint;
    fs.instance = std::to_string(unix_ms());
    fs.quiet_after_s = opt.quiet_after_s;
    fs.count_lost = scene.empty();  // with --scene, gaps in the numbering are the other scenes
    feed = std::make_unique<helio::TapFeed>(fs);
    try {
      web = std::make_unique<helio::TapWebServer>(*feed, helio::tap_page_assets(), helio::WebServerOptions{opt.bind});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "helio-tap: --http: %s\n", e.what());
      return 2;
    }
    if (!opt.warning.empty()) std::fprintf(stderr, "helio-tap: %s\n", opt.warning.c_str());
    std::printf("helio-tap: page on %s (keeps the last %zu frames of each scene, at most %zu scenes and %zu MiB of "
                "PNG in all)\n",
                web->url().c_str(), opt.keep.frames_per_scene, opt.keep.max_scenes, opt.keep.max_bytes >> 20);
    std::fflush(stdout);
  }

  zmq::context_t ctx;
  zmq::socket_t sub(ctx, zmq::socket_type::sub);
  LinkMonitor monitor;
  monitor.feed = feed.get();
  try {
    monitor.init(sub, "inproc://helio-tap-monitor", ZMQ_EVENT_CONNECTED | ZMQ_EVENT_DISCONNECTED);
    sub.set(zmq::sockopt::subscribe, scene);  // prefix match; the exact topic is checked below
    sub.set(zmq::sockopt::linger, 0);
    sub.connect(endpoint);
  } catch (const zmq::error_t& e) {
    std::fprintf(stderr, "helio-tap: cannot connect to %s: %s\n", endpoint.c_str(), e.what());
    return 2;
  }

  // Said once, and again every --status-every seconds without a frame, so a tap pointed at
  // the wrong place or at a compositor that is not up yet does not just sit there silent.
  std::printf("helio-tap: waiting for frames from %s%s%s\n", endpoint.c_str(), scene.empty() ? "" : " of scene ",
              scene.c_str());
  std::fflush(stdout);
  long frames = 0;
  auto last = std::chrono::steady_clock::now(), said = last;
  while (!g_interrupted && (count == 0 || frames < count)) {
    while (monitor.check_event(0)) {
    }
    if (feed) feed->tick(unix_ms());
    zmq::pollitem_t item{sub.handle(), 0, ZMQ_POLLIN, 0};
    try {
      zmq::poll(&item, 1, std::chrono::milliseconds(50));
    } catch (const zmq::error_t& e) {
      if (e.num() == EINTR) continue;
      throw;
    }
    if (!(item.revents & ZMQ_POLLIN)) {
      const auto now = std::chrono::steady_clock::now();
      const double quiet = std::chrono::duration<double>(now - last).count();
      if (opt.status_every_s > 0 && std::chrono::duration<double>(now - said).count() >= opt.status_every_s) {
        said = now;
        std::printf("helio-tap: still waiting: no frame for %.0f s from %s (%s; %ld frame(s) so far)\n", quiet,
                    endpoint.c_str(),
                    monitor.connected ? "linked: the compositor has sent nothing since"
                                      : "no link yet: is the compositor running, with its tap on this address?",
                    frames);
        std::fflush(stdout);
      }
      if (timeout > 0 && quiet > timeout) {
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
    const helio::proto::TapHeaderParse h = helio::proto::parse_tap_header(parts[1].to_string());
    if (!h.ok()) {
      std::fprintf(stderr, "helio-tap: ignored a frame: %s\n", h.error.c_str());
      continue;
    }
    last = said = std::chrono::steady_clock::now();
    ++frames;
    const helio::proto::TapHeader& t = h.header;
    if (feed)
      feed->add_frame(topic, t, std::vector<std::uint8_t>(parts[2].data<std::uint8_t>(),
                                                          parts[2].data<std::uint8_t>() + parts[2].size()), unix_ms());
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
