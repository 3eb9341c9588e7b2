#pragma once
// Wire tile (proto::Tile, rgba8 or rgba16f payload) -> FloatTile, with every check a
// received tile needs before it may enter the reduction.
#include "compositor/float_tile.hpp"
#include "proto/tile.hpp"

namespace helio {

struct DecodedTile {
  FloatTile tile;           // empty when error is set
  proto::TileError error;   // kind none on success
};

// Rejects what proto::validate rejects, abuffer tiles (they are merged by depth, not by
// "over"), and pixels that are not premultiplied RGBA in [0, 1] (non-finite, out of range,
// or a colour channel above alpha), naming the first bad pixel.
DecodedTile to_float_tile(const proto::Tile& wire);

}  // namespace helio
