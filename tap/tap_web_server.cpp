#include "tap/tap_web_server.hpp"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <sys/socket.h>

#include <httplib.h>

#include "tap/sse_event.hpp"

namespace helio {
namespace {

std::int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Holds one of the limited event-stream places for as long as a stream's provider lives.
class StreamSlot {
 public:
  explicit StreamSlot(std::atomic<int>& open) : open_(open) {}
  ~StreamSlot() { --open_; }
  StreamSlot(const StreamSlot&) = delete;
  StreamSlot& operator=(const StreamSlot&) = delete;

 private:
  std::atomic<int>& open_;
};

// What one event stream has sent so far.
struct StreamCursor {
  bool started = false;
  std::uint64_t last_event = 0;
  std::chrono::steady_clock::time_point last_write = std::chrono::steady_clock::now();
};

constexpr auto kStreamWait = std::chrono::milliseconds(500);  // bounds how long stop() waits
constexpr auto kKeepAlive = std::chrono::seconds(10);

}  // namespace

struct TapWebServer::Impl {
  const TapFeed& feed;
  PageAssets page;
  WebServerOptions options;
  httplib::Server server;
  std::atomic<int> open_streams{0};
  std::atomic<bool> stopping{false}, listen_returned{false};
  int port = 0;
  std::thread thread;

  Impl(const TapFeed& f, const PageAssets& p, const WebServerOptions& o) : feed(f), page(p), options(o) {}

  // Writes what the stream has not sent yet; false ends the stream (client gone, or stopping).
  bool pump(StreamCursor& c, httplib::DataSink& sink) {
    if (stopping) return false;
    std::string out;
    if (!c.started) {
      c.started = true;
      out = format_sse_retry(2000);
      const std::string state = feed.state_json(unix_ms(), &c.last_event);
      out += format_sse_event("state", c.last_event, state);
    } else {
      const FeedWait w = feed.wait_events(c.last_event, kStreamWait);
      if (stopping) return false;
      if (w.resync) {
        const std::string state = feed.state_json(unix_ms(), &c.last_event);
        out = format_sse_event("state", c.last_event, state);
      } else {
        for (const FeedEvent& e : w.events) out += format_sse_event(e.name, e.id, e.data);
        c.last_event = w.last_id;
      }
      if (out.empty() && std::chrono::steady_clock::now() - c.last_write > kKeepAlive)
        out = format_sse_event("clock", c.last_event, "{\"now_ms\": " + std::to_string(unix_ms()) + "}");
    }
    if (out.empty()) return sink.is_writable();  // notices a closed connection while idle
    c.last_write = std::chrono::steady_clock::now();
    return sink.write(out.data(), out.size());
  }

  void answer(const httplib::Request& req, httplib::Response& res) {
    RouteOptions ro;
    ro.check_host = options.bind.loopback;
    HttpReply r = route_request({req.method, req.path, req.get_header_value("Host")}, feed, page, ro, unix_ms());
    if (r.event_stream && open_streams.fetch_add(1) >= options.max_streams) {
      --open_streams;
      r = HttpReply{};
      r.status = 503;
      r.content_type = "text/plain; charset=utf-8";
      r.body = "helio-tap: already " + std::to_string(options.max_streams) + " pages open; close one and reload\n";
      r.headers.emplace_back("Cache-Control", "no-store");
      r.event_stream = false;
    }
    res.status = r.status;
    for (auto& [k, v] : r.headers) res.set_header(k, v);
    if (r.status == 405) res.set_header("Connection", "close");  // its body, if any, is never read
    if (r.event_stream) {
      auto slot = std::make_shared<StreamSlot>(open_streams);
      auto cursor = std::make_shared<StreamCursor>();
      res.set_chunked_content_provider(r.content_type, [this, slot, cursor](std::size_t, httplib::DataSink& sink) {
        return pump(*cursor, sink);
      });
    } else if (r.frame) {
      auto frame = r.frame;
      res.set_content_provider(frame->png.size(), r.content_type,
                               [frame](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                                 return sink.write(reinterpret_cast<const char*>(frame->png.data()) + offset, length);
                               });
    } else {
      res.set_content(std::move(r.body), r.content_type.c_str());
    }
  }
};

TapWebServer::TapWebServer(const TapFeed& feed, const PageAssets& page, const WebServerOptions& options)
    : impl_(std::make_unique<Impl>(feed, page, options)) {
  Impl& s = *impl_;
  const std::size_t threads = static_cast<std::size_t>(options.max_streams) + 8;  // streams hold a thread each
  s.server.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  s.server.set_payload_max_length(4096);  // no route takes a body
  // cpp-httplib's default is SO_REUSEPORT, which would let a second helio-tap share the port
  // silently; SO_REUSEADDR alone still allows a restart while old connections linger.
  s.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.server.set_keep_alive_timeout(2);
  // Every request, whatever its method, goes through the one router.
  s.server.set_pre_routing_handler([&s](const httplib::Request& req, httplib::Response& res) {
    s.answer(req, res);
    return httplib::Server::HandlerResponse::Handled;
  });
  s.server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    res.status = 500;
    res.set_content("helio-tap: internal error\n", "text/plain; charset=utf-8");
  });
  const std::string where = options.bind.host + ":" + std::to_string(options.bind.port);
  s.port = options.bind.port == 0 ? s.server.bind_to_any_port(options.bind.host)
                                  : (s.server.bind_to_port(options.bind.host, options.bind.port) ? options.bind.port : -1);
  if (s.port <= 0) throw std::runtime_error("cannot listen on " + where + " (in use, or not an address of this machine)");
  s.thread = std::thread([&s] {
    s.server.listen_after_bind();
    s.listen_returned = true;
  });
  // stop() only reaches a server already listening; wait for that so the destructor cannot hang.
  while (!s.server.is_running() && !s.listen_returned) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

TapWebServer::~TapWebServer() {
  impl_->stopping = true;
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int TapWebServer::port() const { return impl_->port; }

std::string TapWebServer::url() const {
  const std::string& h = impl_->options.bind.host;
  return "http://" + (h.find(':') != std::string::npos ? "[" + h + "]" : h) + ":" + std::to_string(impl_->port) + "/";
}

}  // namespace helio
