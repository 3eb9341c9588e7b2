#include "proto/tile_crop.hpp"

#include <algorithm>

#include "proto/span_codec.hpp"

namespace helio::proto {

Tile crop_rows(const Tile& tile, std::uint32_t y0, std::uint32_t y1) {
  if (is_span_encoding(tile.encoding)) return crop_rows(expanded(tile), y0, y1);
  Tile out = tile;
  out.pixels.clear();
  const std::uint64_t lo = std::max<std::uint64_t>(tile.box.y0, y0);
  const std::uint64_t hi = std::min<std::uint64_t>(tile.box.y1(), y1);
  if (tile.box.empty() || hi <= lo) {
    out.box = {};
    return out;
  }
  out.box.y0 = static_cast<std::uint32_t>(lo);
  out.box.height = static_cast<std::uint32_t>(hi - lo);
  const std::size_t row = std::size_t{tile.box.width} * bytes_per_pixel(tile.encoding);
  const auto first = tile.pixels.begin() + static_cast<std::ptrdiff_t>((lo - tile.box.y0) * row);
  out.pixels.assign(first, first + static_cast<std::ptrdiff_t>((hi - lo) * row));
  return out;
}

}  // namespace helio::proto
