#include "io/endpoints.hpp"

#include <charconv>

namespace helio {
namespace {

struct TcpParts {
  std::string host;
  std::uint32_t port = 0;
  bool ok = false;
};

TcpParts split_tcp(const std::string& e) {
  TcpParts p;
  const std::string scheme = "tcp://";
  if (e.compare(0, scheme.size(), scheme) != 0) return p;
  const auto colon = e.rfind(':');
  if (colon == std::string::npos || colon < scheme.size()) return p;
  p.host = e.substr(scheme.size(), colon - scheme.size());
  const char* b = e.data() + colon + 1;
  const char* end = e.data() + e.size();
  auto r = std::from_chars(b, end, p.port);
  p.ok = !p.host.empty() && r.ec == std::errc() && r.ptr == end && b != end && p.port <= 65535;
  return p;
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

RankEndpoint endpoint_for_rank(const std::string& base, std::uint32_t rank) {
  RankEndpoint r;
  if (starts_with(base, "ipc://") || starts_with(base, "inproc://")) {
    r.endpoint = rank == 0 ? base : base + "-" + std::to_string(rank);
    return r;
  }
  const TcpParts p = split_tcp(base);
  if (!p.ok) {
    r.error = "endpoint \"" + base + "\" is not tcp://HOST:PORT, ipc://PATH or inproc://NAME";
    return r;
  }
  if (p.port == 0) {
    r.error = "endpoint \"" + base + "\": give an explicit port (rank c listens on port + c)";
    return r;
  }
  if (p.port + rank > 65535) {
    r.error = "endpoint \"" + base + "\": port " + std::to_string(p.port) + " + rank " +
              std::to_string(rank) + " exceeds 65535";
    return r;
  }
  r.endpoint = "tcp://" + p.host + ":" + std::to_string(p.port + rank);
  return r;
}

bool is_loopback(const std::string& endpoint) {
  if (starts_with(endpoint, "ipc://") || starts_with(endpoint, "inproc://")) return true;
  const TcpParts p = split_tcp(endpoint);
  if (!p.ok) return false;
  const std::string& h = p.host;
  if (h == "localhost" || h == "[::1]" || h == "::1") return true;
  // 127.0.0.0/8 in dotted form: four numbers, the first 127.
  if (!starts_with(h, "127.")) return false;
  int parts = 0;
  std::size_t i = 0;
  while (i <= h.size()) {
    const std::size_t dot = h.find('.', i);
    const std::string piece = h.substr(i, dot == std::string::npos ? std::string::npos : dot - i);
    unsigned v = 0;
    auto r = std::from_chars(piece.data(), piece.data() + piece.size(), v);
    if (piece.empty() || r.ec != std::errc() || r.ptr != piece.data() + piece.size() || v > 255) return false;
    ++parts;
    if (dot == std::string::npos) break;
    i = dot + 1;
  }
  return parts == 4;
}

}  // namespace helio
