#pragma once
// Where along each ray a block can be visible, per tile of pixels: the stretches of depth that
// the block's visible bricks cover over the rays of a tile, from the bricks' projected boxes,
// up to HELIO_DEPTH_SPANS of them, and the box of all visible bricks. The point march takes
// each ray's samples in its tile's stretches, clipped to where the ray crosses that box, and
// nothing else: no brick walk. A ray whose tile sees no visible brick takes none at all.
// Conservative, so it leaves out only samples of transparent bricks, and the samples of
// transparent bricks it keeps composite to exactly nothing: the image keeps its bits
// (docs/PERFORMANCE.md, "Depth tiles" and "Stretches instead of the walk").
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/march_params.h"

namespace helio {

struct DepthTiles {
  int nx = 0, ny = 0;  // tiles across and down the footprint, HELIO_DEPTH_TILE pixels a side
  // Per tile, x fastest, HELIO_DEPTH_SPANS (first, last) ray parameters: disjoint stretches in
  // increasing order, the unused ones (inf, -inf) at the end.
  std::vector<float> bounds;
  // The visible bricks' box in code coordinates, grown by a cell (lo > hi on every axis: no
  // visible brick).
  float box_lo[3] = {0.0f, 0.0f, 0.0f}, box_hi[3] = {-1.0f, -1.0f, -1.0f};
};

// The tiles of `p`'s footprint (its camera, block, bricks and footprint fields) for the brick
// kinds in `flags` (HELIO_BRICK_TRANSPARENT or 0, x fastest over p.brick_n).
DepthTiles depth_tiles(const kernel_abi::MarchParams& p, std::span<const std::uint8_t> flags);

}  // namespace helio
