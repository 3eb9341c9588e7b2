#pragma once
// Which compositor rank receives a tile: rank floor(pos * K / N) for order position pos of N,
// so every compositor rank holds one contiguous run of the visibility order. Shared by the
// sending side and the daemon, which must agree exactly.
#include <cstdint>

namespace helio::proto {

inline std::uint32_t compositor_rank_for(std::uint32_t position, std::uint32_t positions, std::uint32_t ranks) {
  if (positions == 0 || ranks == 0) return 0;
  if (position >= positions) position = positions - 1;
  return static_cast<std::uint32_t>((std::uint64_t{position} * ranks) / positions);
}

}  // namespace helio::proto
