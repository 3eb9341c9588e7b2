#pragma once
// What one frame's tiles cost on the wire, against a sparse-image bound. IceT's run-length
// sparse images (Moreland et al.) store, per image, alternating runs of inactive and active
// pixels: 8 bytes per run pair (two u32 counts) plus the active pixels themselves, 4 bytes
// each in 8-bit RGBA (16 in float RGBA). Runs there follow the raster order of the whole
// image, so a run of active pixels continues across a row end only when the neighbouring
// pixel is active too. Our tiles are bounding-box crops: every pixel of the box travels,
// active or not, plus a fixed header per tile, unless row spans take fewer bytes (then only
// the runs of active pixels travel, after a table of 2 bytes per row and 4 per run).
#include <cstdint>
#include <span>

#include "proto/messages.hpp"

namespace helio::loadgen {

struct WireStats {
  std::uint64_t tiles = 0, empty_tiles = 0, span_tiles = 0;  // span_tiles: sent in row spans
  std::uint64_t message_bytes = 0;     // tile messages as sent (header + payload)
  std::uint64_t box_pixels = 0;        // pixels inside the tiles' boxes
  std::uint64_t active = 0, runs = 0;  // in the tiles' own encoding: pixels not all zero, runs of them
  std::uint64_t active8 = 0, runs8 = 0;  // the same pixels quantized to rgba8
  std::uint64_t rows = 0;              // rows of the non-empty boxes
  std::uint64_t row_runs = 0;          // runs of active pixels cut at every row end

  // The same tiles in rgba8 (4 bytes per box pixel) and IceT's sparse bounds.
  std::uint64_t rgba8_bytes() const { return tiles * proto::kTileFixedSize + 4 * box_pixels; }
  std::uint64_t icet8_bytes() const { return 4 * active8 + 8 * runs8; }
  std::uint64_t icet_float_bytes() const { return 16 * active + 8 * runs; }
  // Every tile in row spans (proto/span_codec.hpp): per box row a u16 run count and a u16
  // skip / u16 length per run, then only the active pixels, `bpp` bytes each.
  std::uint64_t spans_bytes(std::uint64_t bpp) const {
    return tiles * proto::kTileFixedSize + 2 * rows + 4 * row_runs + bpp * active;
  }
};

WireStats wire_stats(std::span<const proto::Tile> tiles);

}  // namespace helio::loadgen
