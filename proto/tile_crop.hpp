#pragma once
// Cutting a tile to a band of rows, for routing a dome tile to the compositor ranks that own
// its image strips (proto::strip_rows). Works on the encoded payload of any dense encoding, so
// the bytes of the kept pixels are unchanged; a span tile is cut in its dense form.
#include <cstdint>

#include "proto/tile.hpp"

namespace helio::proto {

// `tile` restricted to canvas rows [y0, y1): the same header fields, the box clipped to the
// rows (header-only when nothing is left) and the matching rows of the payload. The tile must
// be valid (proto::validate).
Tile crop_rows(const Tile& tile, std::uint32_t y0, std::uint32_t y1);

}  // namespace helio::proto
