#include "tap/tap_routes.hpp"

#include <charconv>

#include "tap/http_bind.hpp"

namespace helio {
namespace {

HttpReply text(int status, std::string body) {
  HttpReply r;
  r.status = status;
  r.content_type = "text/plain; charset=utf-8";
  r.body = std::move(body) + "\n";
  return r;
}

HttpReply asset(std::string_view body, const char* type) {
  HttpReply r;
  r.content_type = type;
  r.body = std::string(body);
  return r;
}

// "/frame/<digits>.png" -> the id; 0 when the path is anything else.
std::uint64_t frame_id(std::string_view path) {
  constexpr std::string_view head = "/frame/", tail = ".png";
  if (path.size() <= head.size() + tail.size() || path.substr(0, head.size()) != head ||
      path.substr(path.size() - tail.size()) != tail)
    return 0;
  const std::string_view digits = path.substr(head.size(), path.size() - head.size() - tail.size());
  std::uint64_t id = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), id);
  return r.ec == std::errc() && r.ptr == digits.data() + digits.size() ? id : 0;
}

// Sent with every reply: nothing from elsewhere may load into the page, and the page may not
// be framed by another site.
void add_common_headers(HttpReply& r) {
  r.headers.emplace_back("Content-Security-Policy",
                         "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self'; "
                         "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'");
  r.headers.emplace_back("X-Content-Type-Options", "nosniff");
  r.headers.emplace_back("Referrer-Policy", "no-referrer");
  if (r.frame == nullptr) r.headers.emplace_back("Cache-Control", "no-store");
}

HttpReply route(const HttpRequestView& req, const TapFeed& feed, const PageAssets& page, const RouteOptions& options,
                std::int64_t now_ms) {
  if (req.method != "GET" && req.method != "HEAD") {
    HttpReply r = text(405, "helio-tap serves pages only: " + std::string(req.method) + " is not allowed (GET, HEAD)");
    r.headers.emplace_back("Allow", "GET, HEAD");
    return r;
  }
  if (options.check_host && !is_loopback_host_header(req.host))
    return text(403, "helio-tap answers requests for localhost only (Host: " + std::string(req.host) +
                         "); open it as http://127.0.0.1:PORT/ or http://localhost:PORT/");
  const std::string_view p = req.path;
  if (p == "/" || p == "/index.html") return asset(page.html, "text/html; charset=utf-8");
  if (p == "/page.js") return asset(page.script, "text/javascript; charset=utf-8");
  if (p == "/page.css") return asset(page.style, "text/css; charset=utf-8");
  if (p == "/state.json") {
    HttpReply r;
    r.content_type = "application/json";
    r.body = feed.state_json(now_ms);
    return r;
  }
  if (p == "/state.js") {  // the same, as a script the page loads before its own: see tap_page.js
    HttpReply r;
    r.content_type = "text/javascript; charset=utf-8";
    r.body = "window.HELIO_STATE = " + feed.state_json(now_ms) + ";\n";
    return r;
  }
  if (p == "/events") {
    HttpReply r;
    r.content_type = "text/event-stream";
    r.event_stream = req.method == "GET";
    return r;
  }
  if (const std::uint64_t id = frame_id(p)) {
    HttpReply r;
    r.frame = feed.frame(id);
    if (r.frame == nullptr) return text(404, "frame " + std::to_string(id) + " is not kept (dropped from memory, or never received)");
    r.content_type = "image/png";
    // A frame's URL names this tap (?i=) and the frame, so its bytes never change.
    r.headers.emplace_back("Cache-Control", "private, max-age=86400, immutable");
    return r;
  }
  constexpr std::string_view latest = "/latest/", png = ".png";
  if (p.size() > latest.size() + png.size() && p.substr(0, latest.size()) == latest &&
      p.substr(p.size() - png.size()) == png) {
    // The prefix as the tap's topic: scene prefixes end in "_" ("N_"), so /latest/N_.png.
    const std::string prefix(p.substr(latest.size(), p.size() - latest.size() - png.size()));
    HttpReply r;
    r.frame = feed.latest_frame(prefix);
    if (r.frame == nullptr)
      return text(404, "no frame of scene \"" + prefix + "\" is kept (is that its file prefix, e.g. N_?)");
    r.content_type = "image/png";
    r.headers.emplace_back("Cache-Control", "no-store");  // the next frame replaces it
    return r;
  }
  return text(404, "no such page: " + std::string(p));
}

}  // namespace

HttpReply route_request(const HttpRequestView& request, const TapFeed& feed, const PageAssets& page,
                        const RouteOptions& options, std::int64_t now_ms) {
  HttpReply r = route(request, feed, page, options, now_ms);
  add_common_headers(r);
  return r;
}

}  // namespace helio
