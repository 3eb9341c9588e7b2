#pragma once
// The compositor's answers: the one message that travels back, from a compositor rank to the
// simulation rank whose message it answers, on the connection that message came in on. A
// session begin is answered `accepted`; a message refused for a reason the simulation can act
// on is answered with that reason; every kProgressEvery-th message a connection delivers is
// answered `progress` with how many it has delivered, so the sender knows how much of what it
// sent is still on the way. A refusal carries only the cause, the compositor's protocol
// version and the session id the sender itself put in its header, so a sender without the
// token learns nothing it did not send. Layout: proto/README.md, "Answers".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace helio::proto {

enum class AnswerKind : std::uint8_t {
  accepted = 1,           // the session begin was taken, or (a connection's first) a message of an open session
  wrong_token = 2,        // the header's token is not this compositor's (a stale contact file?)
  too_many_sessions = 3,  // the compositor's session table is full (--max-sessions)
  foreign_version = 4,    // the header's protocol version is not the one the compositor speaks
  progress = 5,           // `received` messages of this connection have arrived (token-bearing ones)
};
const char* to_string(AnswerKind kind);

struct Answer {
  AnswerKind kind = AnswerKind::accepted;
  std::uint16_t version = 0;    // the compositor's protocol version
  std::uint64_t session_id = 0;  // from the answered message's header (0 when it had none)
  std::uint64_t received = 0;    // progress: messages this connection has delivered; else 0
  bool operator==(const Answer&) const = default;
};

inline constexpr std::size_t kAnswerSize = 28;
inline constexpr std::uint64_t kProgressEvery = 8;

// `version` is filled in by the encoder: the answer always names the version this build speaks.
std::vector<std::uint8_t> encode_answer(AnswerKind kind, std::uint64_t session_id, std::uint64_t received = 0);
// Anything but a well-formed answer (size, magic, CRC, kind) gives nullopt.
std::optional<Answer> decode_answer(std::span<const std::uint8_t> bytes);

}  // namespace helio::proto
