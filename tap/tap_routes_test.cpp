#include "tap/tap_routes.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

const PageAssets kPage{"<html>page</html>", "// script", "/* style */"};

struct Routes : ::testing::Test {
  TapFeed feed{FeedSettings{}};
  HttpReply get(std::string_view path, std::string_view method = "GET", std::string_view host = "127.0.0.1:8080",
                bool check_host = true) {
    RouteOptions o;
    o.check_host = check_host;
    return route_request({method, path, host}, feed, kPage, o, 1000);
  }
};

std::string header(const HttpReply& r, const std::string& name) {
  for (const auto& [k, v] : r.headers)
    if (k == name) return v;
  return "";
}

TEST_F(Routes, ThePageAndItsFiles) {
  HttpReply r = get("/");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.body, kPage.html);
  EXPECT_EQ(r.content_type, "text/html; charset=utf-8");
  r = get("/page.js");
  EXPECT_EQ(r.body, kPage.script);
  EXPECT_EQ(r.content_type.rfind("text/javascript", 0), 0u);
  r = get("/page.css");
  EXPECT_EQ(r.body, kPage.style);
  EXPECT_EQ(r.content_type.rfind("text/css", 0), 0u);
  r = get("/state.json");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "application/json");
  EXPECT_EQ(r.body, feed.state_json(1000));
}

TEST_F(Routes, EveryReplyForbidsOtherOriginsAndCaching) {
  for (const char* path : {"/", "/page.js", "/state.json", "/state.js", "/events", "/nope", "/frame/5.png",
                           "/latest/N_.png"}) {
    const HttpReply r = get(path);
    const std::string csp = header(r, "Content-Security-Policy");
    EXPECT_NE(csp.find("default-src 'none'"), std::string::npos) << path;
    EXPECT_NE(csp.find("script-src 'self'"), std::string::npos) << path;
    EXPECT_EQ(csp.find("http"), std::string::npos) << "no other origin allowed: " << path;
    EXPECT_EQ(header(r, "X-Content-Type-Options"), "nosniff") << path;
    EXPECT_EQ(header(r, "Cache-Control"), "no-store") << path;
  }
}

TEST_F(Routes, OnlyGetAndHeadAreAnswered) {
  for (const char* method : {"POST", "PUT", "DELETE", "PATCH", "OPTIONS", "CONNECT", "TRACE"})
    for (const char* path : {"/", "/events", "/frame/1.png", "/anything"}) {
      const HttpReply r = get(path, method);
      EXPECT_EQ(r.status, 405) << method << " " << path;
      EXPECT_EQ(header(r, "Allow"), "GET, HEAD");
      EXPECT_NE(r.body.find(method), std::string::npos) << "the refusal names the method";
      EXPECT_FALSE(r.event_stream);
      EXPECT_EQ(r.frame, nullptr);
    }
  EXPECT_EQ(get("/", "HEAD").status, 200);
}

TEST_F(Routes, EventsStreamOnGetOnly) {
  const HttpReply r = get("/events");
  EXPECT_TRUE(r.event_stream);
  EXPECT_EQ(r.content_type, "text/event-stream");
  EXPECT_FALSE(get("/events", "HEAD").event_stream) << "HEAD gets the headers, not a stream";
}

TEST_F(Routes, KeptFramesByIdAndNothingElse) {
  feed.add_frame("N_", proto::TapHeader{}, {0x89, 'P', 'N', 'G'}, 1);
  HttpReply r = get("/frame/1.png");
  EXPECT_EQ(r.status, 200);
  ASSERT_NE(r.frame, nullptr);
  EXPECT_EQ(r.frame->png, (std::vector<std::uint8_t>{0x89, 'P', 'N', 'G'}));
  EXPECT_EQ(r.content_type, "image/png");
  EXPECT_NE(header(r, "Cache-Control").find("immutable"), std::string::npos);
  r = get("/frame/2.png");
  EXPECT_EQ(r.status, 404);
  EXPECT_NE(r.body.find("frame 2"), std::string::npos);
  for (const char* bad : {"/frame/.png", "/frame/x.png", "/frame/1", "/frame/1.png/", "/frame/-1.png", "/frame/1.pngx",
                          "/frame/+1.png", "/frame/99999999999999999999999.png", "/frame/0.png"}) {
    r = get(bad);
    EXPECT_EQ(r.status, 404) << bad;
    EXPECT_EQ(r.frame, nullptr) << bad;
  }
}

// The page's first state, as a script: the same JSON as /state.json.
TEST_F(Routes, TheStateAsAScript) {
  feed.add_frame("N_", proto::TapHeader{}, {0x89, 'P', 'N', 'G'}, 1);
  const HttpReply js = get("/state.js"), json = get("/state.json");
  EXPECT_EQ(js.status, 200);
  EXPECT_EQ(js.content_type, "text/javascript; charset=utf-8");
  ASSERT_EQ(js.body.rfind("window.HELIO_STATE = ", 0), 0u) << js.body;
  EXPECT_NE(js.body.find("\"N_\""), std::string::npos);
  EXPECT_NE(json.body.find("\"N_\""), std::string::npos);
}

// For scripts and dashboards: the newest frame of a scene by its file prefix, never cached.
TEST_F(Routes, TheLatestFrameOfAScene) {
  feed.add_frame("N_", proto::TapHeader{}, {0x89, 'P', 'N', 'G', 1}, 1);
  feed.add_frame("B_", proto::TapHeader{}, {0x89, 'P', 'N', 'G', 2}, 2);
  feed.add_frame("N_", proto::TapHeader{}, {0x89, 'P', 'N', 'G', 3}, 3);
  HttpReply r = get("/latest/N_.png");
  EXPECT_EQ(r.status, 200);
  ASSERT_NE(r.frame, nullptr);
  EXPECT_EQ(r.frame->png.back(), 3);
  EXPECT_EQ(r.content_type, "image/png");
  EXPECT_EQ(header(r, "Cache-Control"), "no-store");
  r = get("/latest/B_.png");
  ASSERT_NE(r.frame, nullptr);
  EXPECT_EQ(r.frame->png.back(), 2);
  r = get("/latest/Bmag_.png");
  EXPECT_EQ(r.status, 404);
  EXPECT_NE(r.body.find("\"Bmag_\""), std::string::npos) << r.body;
  for (const char* bad : {"/latest/.png", "/latest/N_", "/latest/N_.pngx", "/latest/"}) {
    r = get(bad);
    EXPECT_EQ(r.status, 404) << bad;
    EXPECT_EQ(r.frame, nullptr) << bad;
  }
}

TEST_F(Routes, NoFileSystemBehindThePaths) {
  for (const char* path : {"/../../etc/passwd", "/etc/passwd", "/page.js/../../etc/passwd", "//etc/passwd",
                           "/index.html%00", "/compositor/tap_page.js", "/favicon.ico", "/latest/../../etc/passwd.png"}) {
    const HttpReply r = get(path);
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_EQ(r.body.find("root:"), std::string::npos) << path;
  }
}

TEST_F(Routes, OnLoopbackOnlyLoopbackNamesAreAnswered) {
  for (const char* host : {"127.0.0.1:8080", "localhost:9000", "localhost", "[::1]:8080", "127.0.0.2"})
    EXPECT_EQ(get("/", "GET", host).status, 200) << host;
  for (const char* host : {"", "evil.example", "evil.example:8080", "127.0.0.1.evil.example", "10.0.0.1:8080",
                           "localhost.evil.example", "[::1]x"}) {
    const HttpReply r = get("/", "GET", host);
    EXPECT_EQ(r.status, 403) << host;
    EXPECT_NE(r.body.find("localhost"), std::string::npos) << "says how to open it";
  }
  EXPECT_EQ(get("/", "GET", "monitor.example.org", false).status, 200) << "--allow-remote answers any name";
}

}  // namespace
}  // namespace helio
