#include "tap/http_bind.hpp"

#include <charconv>

#include "io/endpoints.hpp"

namespace helio {

HttpBind parse_http_bind(const std::string& spec, bool allow_remote) {
  HttpBind b;
  const std::string where = "--http " + spec + ": ";
  std::string port;
  if (!spec.empty() && spec[0] == '[') {
    const auto close = spec.find(']');
    if (close == std::string::npos || close + 1 >= spec.size() || spec[close + 1] != ':') {
      b.error = where + "expected [IPv6 address]:PORT";
      return b;
    }
    b.host = spec.substr(1, close - 1);
    port = spec.substr(close + 2);
  } else {
    const auto colon = spec.rfind(':');
    if (colon == std::string::npos || spec.find(':') != colon) {
      b.error = where + "expected HOST:PORT (an IPv6 address goes in brackets: [::1]:8080)";
      return b;
    }
    b.host = spec.substr(0, colon);
    port = spec.substr(colon + 1);
  }
  unsigned value = 0;
  const auto r = std::from_chars(port.data(), port.data() + port.size(), value);
  if (b.host.empty() || port.empty() || r.ec != std::errc() || r.ptr != port.data() + port.size() || value > 65535) {
    b.error = where + "expected HOST:PORT with a port from 0 to 65535";
    return b;
  }
  b.port = static_cast<int>(value);
  const bool v6 = b.host.find(':') != std::string::npos;
  b.loopback = is_loopback("tcp://" + (v6 ? "[" + b.host + "]" : b.host) + ":1");
  if (!b.loopback) {
    if (!allow_remote) {
      b.error = where + b.host + " is not a loopback address; the page has no login, so reach it over an SSH " +
                "tunnel (see README.md), or pass --allow-remote to serve it to the network anyway";
      return b;
    }
    b.warning = "warning: the page on " + spec + " is open to anyone who can reach that address: it has no " +
                "login and no encryption";
  }
  return b;
}

bool is_loopback_host_header(std::string_view host) {
  std::string name(host);
  if (!name.empty() && name[0] == '[') {
    const auto close = name.find(']');
    if (close == std::string::npos) return false;
    const std::string rest = name.substr(close + 1);
    if (!rest.empty() && rest[0] != ':') return false;
    name = name.substr(0, close + 1);
  } else if (const auto colon = name.find(':'); colon != std::string::npos) {
    name = name.substr(0, colon);
  }
  if (name == "localhost" || name == "localhost.") return true;
  return !name.empty() && is_loopback("tcp://" + name + ":1");
}

}  // namespace helio
