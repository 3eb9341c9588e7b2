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

namespace helio::proto {

// Image strips for the dome's A-buffer merge: with `ranks` compositor ranks, rank c owns rows
// [floor(c * height / ranks), floor((c + 1) * height / ranks)) of the render region. The
// strips are disjoint and cover every row; with more ranks than rows some strips are empty.
struct RowRange {
  std::uint32_t y0 = 0, y1 = 0;  // [y0, y1)
  bool empty() const { return y1 <= y0; }
};

inline RowRange strip_rows(std::uint32_t height, std::uint32_t ranks, std::uint32_t rank) {
  if (ranks == 0 || rank >= ranks) return {};
  return {static_cast<std::uint32_t>(std::uint64_t{rank} * height / ranks),
          static_cast<std::uint32_t>(std::uint64_t{rank + 1} * height / ranks)};
}

// The compositor rank owning row y (y < height): the c with y in strip_rows(height, ranks, c).
inline std::uint32_t strip_of_row(std::uint32_t y, std::uint32_t height, std::uint32_t ranks) {
  if (ranks == 0 || height == 0) return 0;
  if (y >= height) y = height - 1;
  // Largest c with floor(c * height / ranks) <= y, i.e. c = floor(((y + 1) * ranks - 1) / height).
  return static_cast<std::uint32_t>(((std::uint64_t{y} + 1) * ranks - 1) / height);
}

}  // namespace helio::proto
