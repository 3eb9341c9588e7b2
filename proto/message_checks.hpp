#pragma once
// The content rules of the wire messages (internal to proto), shared by the encoders (which
// refuse to send what a decoder would reject) and the decoders (which run them after parsing).
// Limits on counts are checked here too; the decoder also checks them before allocating.
#include <optional>
#include <string_view>

#include "proto/messages.hpp"
#include "proto/utf8.hpp"

namespace helio::proto {

std::optional<DecodeError> check_message(const SessionBegin& msg);
std::optional<DecodeError> check_message(const Tile& msg);
std::optional<DecodeError> check_message(const FrameOverlay& msg);
std::optional<DecodeError> check_message(const SessionEnd& msg);

}  // namespace helio::proto
