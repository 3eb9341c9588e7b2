#pragma once
// Where helio-tap's web page listens (--http HOST:PORT) and whom it answers. The page has no
// login, so it binds to loopback unless told otherwise (--allow-remote), and on loopback it
// answers only requests addressed to a loopback name: a web page elsewhere that points a
// name of its own at 127.0.0.1 (DNS rebinding) gets nothing.
#include <string>
#include <string_view>

namespace helio {

struct HttpBind {
  std::string host;     // as the socket API wants it: "127.0.0.1", "::1", "0.0.0.0"
  int port = 0;         // 0: any free port (the server reports the one it got)
  bool loopback = true;
  std::string warning;  // set for a permitted non-loopback address
  std::string error;    // names the value and what is wrong
  bool ok() const { return error.empty(); }
};

// "HOST:PORT" or "[IPv6]:PORT". A non-loopback HOST is an error unless allow_remote.
HttpBind parse_http_bind(const std::string& spec, bool allow_remote);

// True when a request's Host header (with or without ":port") names this machine's loopback:
// localhost, 127.x.y.z or [::1].
bool is_loopback_host_header(std::string_view host);

}  // namespace helio
