#include "proto/token.hpp"

#include <random>

namespace helio::proto {

SessionToken make_token() {
  std::random_device rd;  // libstdc++ reads the OS entropy source (getrandom / /dev/urandom)
  SessionToken t{};
  for (std::size_t i = 0; i < t.size(); i += 4) {
    const unsigned v = rd();
    for (std::size_t k = 0; k < 4; ++k) t[i + k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
  return t;
}

std::string to_hex(const SessionToken& token) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s;
  s.reserve(2 * token.size());
  for (std::uint8_t b : token) {
    s.push_back(kDigits[b >> 4]);
    s.push_back(kDigits[b & 0xf]);
  }
  return s;
}

std::optional<SessionToken> token_from_hex(std::string_view hex) {
  if (hex.size() != 2 * kTokenSize) return std::nullopt;
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  SessionToken t{};
  for (std::size_t i = 0; i < kTokenSize; ++i) {
    const int hi = nibble(hex[2 * i]), lo = nibble(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    t[i] = static_cast<std::uint8_t>(hi << 4 | lo);
  }
  return t;
}

bool tokens_equal(const SessionToken& a, const SessionToken& b) {
  std::uint8_t diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<std::uint8_t>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace helio::proto
