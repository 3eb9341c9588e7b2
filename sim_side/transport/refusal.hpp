#pragma once
// The compositor's refusals (proto/answer.hpp) as the simulation side reasons about them: one
// bit per cause, so the ranks can pool what each has heard in one reduction, and the one line
// a user reads, naming the cause, the contact file and what to do.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "proto/answer.hpp"

namespace helio {

// The bits of the refusal causes; 0 for `accepted` and for none.
std::uint32_t refusal_bit(std::optional<proto::AnswerKind> refusal);
inline constexpr std::uint32_t kRefusalBits = 0b11100;  // every cause's bit

// How long a session refused for a full session table waits before it is offered again.
inline constexpr std::chrono::seconds kSessionRetry{5};

// "the compositor of compositor.contact refuses this simulation's frames: ..." for every cause
// set in `bits`; `contact` is the contact file ("" when the compositor was given directly).
std::string explain_refusals(std::uint32_t bits, const std::string& contact);

}  // namespace helio
