#include "tap/tap_web_server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>

namespace helio {
namespace {

using namespace std::chrono_literals;

const PageAssets kPage{"<html>the page</html>", "// the script", "/* the style */"};

WebServerOptions loopback(int max_streams = 8) {
  WebServerOptions o;
  o.bind = parse_http_bind("127.0.0.1:0", false);
  o.max_streams = max_streams;
  return o;
}

bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds limit = 10s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

// GET /events on its own thread, collecting what arrives until `stop_when` holds for it.
class EventReader {
 public:
  EventReader(int port, std::function<bool(const std::string&)> stop_when) : client_("127.0.0.1", port) {
    client_.set_read_timeout(10);
    thread_ = std::thread([this, stop_when] {
      client_.Get(
          "/events",
          [&](const httplib::Response& r) {
            status_ = r.status;
            return true;
          },
          [&](const char* data, std::size_t n) {
            std::lock_guard<std::mutex> lock(mutex_);
            text_.append(data, n);
            return !stop_when(text_);
          });
      done_ = true;
    });
  }
  ~EventReader() {
    client_.stop();
    thread_.join();
  }
  std::string text() {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }
  bool has(const std::string& part) { return text().find(part) != std::string::npos; }
  bool done() const { return done_; }
  int status() const { return status_; }

 private:
  httplib::Client client_;
  std::mutex mutex_;
  std::string text_;
  std::atomic<bool> done_{false};
  std::atomic<int> status_{0};  // of the response, even when the reader ends it early
  std::thread thread_;
};

TEST(TapWebServer, ServesThePageAndRefusesEverythingElse) {
  TapFeed feed(FeedSettings{});
  TapWebServer server(feed, kPage, loopback());
  ASSERT_GT(server.port(), 0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(5);
  auto r = c.Get("/");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, kPage.html);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(r->get_header_value("Content-Security-Policy").find("default-src 'none'"), std::string::npos);
  r = c.Get("/page.js");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->body, kPage.script);

  for (auto* send : {+[](httplib::Client& k) { return k.Post("/", "x", "text/plain"); },
                     +[](httplib::Client& k) { return k.Put("/frame/1.png", "x", "image/png"); },
                     +[](httplib::Client& k) { return k.Delete("/state.json"); },
                     +[](httplib::Client& k) { return k.Patch("/events", "x", "text/plain"); }}) {
    httplib::Client k("127.0.0.1", server.port());
    k.set_read_timeout(5);
    auto w = send(k);
    ASSERT_TRUE(w) << httplib::to_string(w.error());
    EXPECT_EQ(w->status, 405);
    EXPECT_EQ(w->get_header_value("Allow"), "GET, HEAD");
  }
  r = c.Get("/", {{"Host", "attacker.example:80"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403) << "loopback answers loopback names only";
  r = c.Get("/../etc/passwd");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
}

TEST(TapWebServer, StreamsTheStateThenEachFrame) {
  FeedSettings fs;
  fs.instance = "run1";
  TapFeed feed(fs);
  TapWebServer server(feed, kPage, loopback());
  EventReader events(server.port(), [](const std::string& t) { return t.find("event: frame") != std::string::npos; });
  ASSERT_TRUE(wait_until([&] { return events.has("event: state"); })) << events.text();
  EXPECT_TRUE(events.has("retry: ")) << "tells the browser how soon to reconnect";
  EXPECT_TRUE(events.has("\"instance\": \"run1\""));
  proto::TapHeader h;
  h.cycle = 314;
  const std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', 13, 10, 26, 10, 0, 255};
  feed.add_frame("N_", h, png, 1234);
  ASSERT_TRUE(wait_until([&] { return events.done(); })) << events.text();
  EXPECT_EQ(events.status(), 200);
  const std::string t = events.text();
  EXPECT_NE(t.find("\"cycle\": 314"), std::string::npos) << t;
  EXPECT_LT(t.find("event: state"), t.find("event: frame"));

  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(5);
  auto r = c.Get("/frame/1.png?i=run1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(r->body, std::string(png.begin(), png.end()));
}

TEST(TapWebServer, OpenStreamsAreBounded) {
  TapFeed feed(FeedSettings{});
  TapWebServer server(feed, kPage, loopback(1));
  std::atomic<bool> release{false};
  {
    EventReader first(server.port(), [&](const std::string&) { return release.load(); });
    ASSERT_TRUE(wait_until([&] { return first.has("event: state"); }));
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(5);
    auto r = c.Get("/events");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 503);
    EXPECT_NE(r->body.find("already 1"), std::string::npos) << r->body;
    EXPECT_EQ(c.Get("/")->status, 200) << "pages are still served";
    release = true;
    feed.add_frame("N_", proto::TapHeader{}, {}, 1);  // something to read, so the first stream ends
    ASSERT_TRUE(wait_until([&] { return first.done(); }));
  }
  // The server notices the closed stream within its half-second wait; then the place is free.
  EXPECT_TRUE(wait_until([&] {
    EventReader again(server.port(), [](const std::string& t) { return t.find("event: state") != std::string::npos; });
    wait_until([&] { return again.done(); }, 5s);
    return again.status() == 200;
  }, 5s));
}

TEST(TapWebServer, StopsPromptlyWithAStreamOpen) {
  TapFeed feed(FeedSettings{});
  auto server = std::make_unique<TapWebServer>(feed, kPage, loopback());
  EventReader events(server->port(), [](const std::string&) { return false; });
  ASSERT_TRUE(wait_until([&] { return events.has("event: state"); }));
  const auto t0 = std::chrono::steady_clock::now();
  server.reset();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 3s);
  EXPECT_TRUE(wait_until([&] { return events.done(); }, 5s)) << "the stream ends with the server";
}

TEST(TapWebServer, ABusyPortIsAnErrorNamingIt) {
  TapFeed feed(FeedSettings{});
  TapWebServer first(feed, kPage, loopback());
  WebServerOptions o = loopback();
  o.bind.port = first.port();
  try {
    TapWebServer second(feed, kPage, o);
    FAIL() << "bound a port already in use";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace helio
