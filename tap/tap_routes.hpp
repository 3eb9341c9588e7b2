#pragma once
// What helio-tap's web server answers, decided without any HTTP library so it can be tested
// directly. Only GET and HEAD exist; no route writes anything or touches the file system:
//   /               the page           /page.js, /page.css   its script and style
//   /state.json     TapFeed's state    /events               the event stream (SSE)
//   /state.js       the state as a script (window.HELIO_STATE), which the page loads first
//   /frame/ID.png   a kept frame (404 once it is no longer kept)
//   /latest/PREFIX.png  the newest kept frame of the scene with that file prefix (for scripts)
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tap/frame_history.hpp"
#include "tap/tap_feed.hpp"

namespace helio {

// The page's three files, embedded in helio-tap (tap_page.hpp).
struct PageAssets {
  std::string_view html, script, style;
};

struct HttpRequestView {
  std::string_view method, path, host;  // path without the query; host: the Host header
};

struct HttpReply {
  int status = 200;
  std::string content_type;
  std::string body;
  FrameHistory::FramePtr frame;  // when set, the body is this frame's PNG (not copied)
  bool event_stream = false;     // the server streams TapFeed events (tap_web_server.hpp)
  std::vector<std::pair<std::string, std::string>> headers;
};

struct RouteOptions {
  bool check_host = true;  // on loopback: refuse requests not addressed to a loopback name
};

HttpReply route_request(const HttpRequestView& request, const TapFeed& feed, const PageAssets& page,
                        const RouteOptions& options, std::int64_t now_ms);

}  // namespace helio
