#pragma once
// Session tokens: drawn by the compositor, written (hex) to its contact file, checked on
// every message header.
#include <optional>
#include <string>
#include <string_view>

#include "proto/messages.hpp"

namespace helio::proto {

// 32 bytes from std::random_device (the OS entropy source on Linux).
SessionToken make_token();

// 64 lower-case hex digits.
std::string to_hex(const SessionToken& token);
// Accepts exactly 64 hex digits (either case); nullopt otherwise.
std::optional<SessionToken> token_from_hex(std::string_view hex);

// Comparison whose time does not depend on where the tokens differ.
bool tokens_equal(const SessionToken& a, const SessionToken& b);

}  // namespace helio::proto
