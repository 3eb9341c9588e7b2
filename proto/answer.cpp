#include "proto/answer.hpp"

#include "proto/crc32c.hpp"
#include "proto/le_bytes.hpp"
#include "proto/messages.hpp"

namespace helio::proto {
namespace {
constexpr std::uint8_t kMagic[4] = {'H', 'L', 'I', 'A'};
constexpr std::size_t kCrcAt = kAnswerSize - 4;
}  // namespace

const char* to_string(AnswerKind kind) {
  switch (kind) {
    case AnswerKind::accepted: return "accepted";
    case AnswerKind::wrong_token: return "wrong_token";
    case AnswerKind::too_many_sessions: return "too_many_sessions";
    case AnswerKind::foreign_version: return "foreign_version";
    case AnswerKind::progress: return "progress";
  }
  return "unknown";
}

std::vector<std::uint8_t> encode_answer(AnswerKind kind, std::uint64_t session_id, std::uint64_t received) {
  std::vector<std::uint8_t> out;
  out.reserve(kAnswerSize);
  LeWriter w(out);
  w.bytes(kMagic);
  w.u16(kProtocolVersion);
  w.u8(static_cast<std::uint8_t>(kind));
  w.u8(0);
  w.u64(session_id);
  w.u64(received);
  w.u32(crc32c(std::span(out.data(), kCrcAt)));
  return out;
}

std::optional<Answer> decode_answer(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kAnswerSize) return std::nullopt;
  for (std::size_t i = 0; i < 4; ++i)
    if (bytes[i] != kMagic[i]) return std::nullopt;
  LeReader r(bytes.subspan(4));
  Answer a;
  a.version = r.u16();
  const std::uint8_t kind = r.u8();
  const std::uint8_t reserved = r.u8();
  a.session_id = r.u64();
  a.received = r.u64();
  const std::uint32_t crc = r.u32();
  if (r.failed() || reserved != 0 || crc != crc32c(bytes.first(kCrcAt))) return std::nullopt;
  if (kind < static_cast<std::uint8_t>(AnswerKind::accepted) || kind > static_cast<std::uint8_t>(AnswerKind::progress))
    return std::nullopt;
  a.kind = static_cast<AnswerKind>(kind);
  return a;
}

}  // namespace helio::proto
