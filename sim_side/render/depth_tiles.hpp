#pragma once
// Where along each ray a block can be visible, per tile of pixels: the depth range of the
// block's visible bricks over the rays of a tile, from the bricks' projected boxes. The march
// starts a ray's brick walk at its tile's first visible depth and stops it at the last, and a
// ray whose tile sees no visible brick is not walked at all: about half the rays of a sparse
// field, which crossed the block in jumps for nothing (docs/PERFORMANCE.md, "Depth tiles").
// Conservative, so it drops only samples of transparent bricks, and the image keeps its bits.
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/march_params.h"

namespace helio {

struct DepthTiles {
  int nx = 0, ny = 0;          // tiles across and down the footprint, HELIO_DEPTH_TILE pixels a side
  std::vector<float> bounds;   // (first, last) ray parameter per tile, x fastest; first > last: none
};

// The tiles of `p`'s footprint (its camera, block, bricks and footprint fields) for the brick
// kinds in `flags` (HELIO_BRICK_TRANSPARENT or 0, x fastest over p.brick_n).
DepthTiles depth_tiles(const kernel_abi::MarchParams& p, std::span<const std::uint8_t> flags);

}  // namespace helio
