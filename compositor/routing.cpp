#include "compositor/routing.hpp"

#include <algorithm>

namespace helio {

std::uint32_t compositor_rank_for(std::uint32_t pos, std::uint32_t n_positions,
                                  std::uint32_t n_compositors) {
  if (n_positions == 0 || n_compositors == 0) return 0;
  pos = std::min(pos, n_positions - 1);
  // 64-bit product: pos * K overflows 32 bits for large runs.
  return static_cast<std::uint32_t>(std::uint64_t{pos} * n_compositors / n_positions);
}

PositionRun run_of(std::uint32_t rank, std::uint32_t n_positions, std::uint32_t n_compositors) {
  if (n_positions == 0 || n_compositors == 0 || rank >= n_compositors) return {};
  // floor(p K / N) >= c  <=>  p >= ceil(c N / K): the run starts at the first such p.
  auto first = [&](std::uint64_t c) {
    return static_cast<std::uint32_t>((c * n_positions + n_compositors - 1) / n_compositors);
  };
  return {first(rank), first(std::uint64_t{rank} + 1)};
}

}  // namespace helio
