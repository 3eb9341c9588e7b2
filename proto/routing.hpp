#pragma once
// Which compositor rank receives which tile. Tiles are numbered by their place in the
// visibility order (0 = front); with N positions and K compositor ranks, position p goes to
// rank floor(p * K / N). Every rank then owns one contiguous run of the order, runs follow
// each other front to back with rank, and their sizes differ by at most one, so a rank can
// reduce its run locally and the ranks' results reduce again in rank order. The sending side
// and the daemon must agree exactly, hence one definition here.
#include <cstdint>

namespace helio::proto {

// Compositor rank in [0, K) for order position `pos` in [0, N). Values outside the ranges are
// clamped rather than trusted (pos >= N maps to K - 1); N or K of 0 gives 0.
inline std::uint32_t compositor_rank_for(std::uint32_t pos, std::uint32_t n_positions, std::uint32_t n_compositors) {
  if (n_positions == 0 || n_compositors == 0) return 0;
  if (pos >= n_positions) pos = n_positions - 1;
  // 64-bit product: pos * K overflows 32 bits for large runs.
  return static_cast<std::uint32_t>(std::uint64_t{pos} * n_compositors / n_positions);
}

// The half-open run [begin, end) of order positions compositor rank `rank` owns; empty when
// there are more compositor ranks than positions.
struct PositionRun {
  std::uint32_t begin = 0, end = 0;
  std::uint32_t size() const { return end - begin; }
  bool contains(std::uint32_t pos) const { return pos >= begin && pos < end; }
};

inline PositionRun run_of(std::uint32_t rank, std::uint32_t n_positions, std::uint32_t n_compositors) {
  if (n_positions == 0 || n_compositors == 0 || rank >= n_compositors) return {};
  // floor(p K / N) >= c  <=>  p >= ceil(c N / K): the run starts at the first such p.
  auto first = [&](std::uint64_t c) {
    return static_cast<std::uint32_t>((c * n_positions + n_compositors - 1) / n_compositors);
  };
  return {first(rank), first(std::uint64_t{rank} + 1)};
}

}  // namespace helio::proto
