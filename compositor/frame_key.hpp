#pragma once
// Names one frame: a scene of one simulation cycle within one session.
#include <compare>
#include <cstdint>
#include <string>

namespace helio {

struct FrameKey {
  std::uint64_t session = 0;
  std::uint64_t cycle = 0;
  std::uint32_t scene = 0;
  auto operator<=>(const FrameKey&) const = default;
};

inline std::string to_string(const FrameKey& k) {
  return "session " + std::to_string(k.session) + " cycle " + std::to_string(k.cycle) + " scene " +
         std::to_string(k.scene);
}

}  // namespace helio
