#pragma once
// Which compositor rank receives which tile. Simulation rank tiles are numbered by their place
// in the visibility order (0 = front); with N such positions and K compositor ranks, position
// p goes to rank floor(p * K / N). Every rank then owns one contiguous run of the order, runs
// follow each other front to back with rank, and their sizes differ by at most one, so a rank
// can reduce its run locally and the ranks' partial results reduce again in rank order.
//
// The simulation side must route with the same function; it belongs in proto/ and lives here
// only until the wire-format owner moves it there.
#include <cstdint>

namespace helio {

// Compositor rank in [0, K) for order position `pos` in [0, N). N, K >= 1; values outside the
// ranges are clamped rather than trusted (pos >= N maps to K - 1).
std::uint32_t compositor_rank_for(std::uint32_t pos, std::uint32_t n_positions,
                                  std::uint32_t n_compositors);

// The half-open run [begin, end) of order positions that compositor rank `rank` owns; empty
// (begin == end) when there are more compositor ranks than positions.
struct PositionRun {
  std::uint32_t begin = 0, end = 0;
  std::uint32_t size() const { return end - begin; }
  bool contains(std::uint32_t pos) const { return pos >= begin && pos < end; }
};
PositionRun run_of(std::uint32_t rank, std::uint32_t n_positions, std::uint32_t n_compositors);

}  // namespace helio
