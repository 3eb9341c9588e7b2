#pragma once
// The premultiplied "over" operator on sparse float tiles.
#include "compositor/float_tile.hpp"

namespace helio {

// Smallest box holding both; an empty box is ignored (the union of two empties is empty).
proto::PixelBox union_box(const proto::PixelBox& a, const proto::PixelBox& b);

// `front` over `back` on the union of their boxes: out = f + (1 - f.a) * b per channel, with
// pixels outside a tile's box taken as transparent. An empty tile is the identity.
FloatTile over(const FloatTile& front, const FloatTile& back);
// Same result, reusing one operand's buffer when its box already is the union.
FloatTile over(FloatTile&& front, FloatTile&& back);

// front := front over back, in place, on back's box, which must lie inside front's box (an
// empty back changes nothing). The same arithmetic as over(), bit for bit.
void over_into(FloatTile& front, const FloatTile& back);

}  // namespace helio
