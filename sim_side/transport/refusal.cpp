#include "sim_side/transport/refusal.hpp"

#include "proto/messages.hpp"

namespace helio {

std::uint32_t refusal_bit(std::optional<proto::AnswerKind> refusal) {
  if (!refusal || *refusal == proto::AnswerKind::accepted) return 0;
  return 1u << static_cast<unsigned>(*refusal);
}

std::string explain_refusals(std::uint32_t bits, const std::string& contact) {
  const std::string where = contact.empty() ? "the compositor" : "the compositor of " + contact;
  std::string causes;
  auto add = [&](proto::AnswerKind k, const std::string& text) {
    if (bits & refusal_bit(k)) causes += (causes.empty() ? "" : "; ") + text;
  };
  add(proto::AnswerKind::wrong_token,
      "the session token is not its own (the contact file is stale, or another compositor now listens at its "
      "endpoint): restart helio-compositor so it rewrites " + (contact.empty() ? std::string("its contact file") : contact));
  add(proto::AnswerKind::foreign_version,
      "it speaks another protocol version than this build (" + std::to_string(proto::kProtocolVersion) +
          "): run a helio-compositor of the same heliograph release");
  add(proto::AnswerKind::too_many_sessions,
      "its session table is full (helio-compositor --max-sessions): the session is offered again every " +
          std::to_string(kSessionRetry.count()) + " s");
  return where + " refuses this simulation's frames: " + causes +
         ". Frames are dropped and counted as rejected until it accepts them; the contact file is read again "
         "before every frame.";
}

}  // namespace helio
