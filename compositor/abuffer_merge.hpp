#pragma once
// The dome's A-buffer composite: every simulation rank sends, per pixel, one fragment (its
// premultiplied RGBA and entry depth, proto/abuffer_codec.hpp); the compositor sorts each
// pixel's fragments by depth and composites them front to back with "over". No order between
// ranks is needed, so any decomposition works with the eye anywhere.
//
// Merge rules, per pixel:
//  - empty fragments (all four colour bytes 0) add nothing and are skipped;
//  - the others are sorted by depth, nearest first; equal depths (only possible when one of
//    the intervals is empty, i.e. never for valid input) fall back to order_position, then
//    sim_rank, so the result does not depend on the order tiles arrived in;
//  - front to back: C += (1 - A) c, A += (1 - A) a; once A reaches 1 the fragments behind are
//    dropped unread;
//  - there is no cap on fragments per pixel.
//
// Strips: with K compositor ranks, rank c owns image rows [floor(c H / K), floor((c + 1) H / K))
// (proto::strip_rows). Each simulation rank sends every compositor rank its tile cropped to
// that rank's strip (proto::crop_rows; header-only where it misses the strip), so every
// compositor rank receives exactly one tile per simulation rank and merges its own strip; the
// strips are disjoint, so the root joins them with no further compositing.
#include <cstdint>
#include <span>
#include <vector>

#include "compositor/float_tile.hpp"
#include "proto/tile.hpp"

namespace helio {

// A decoded abuffer / abuffer16f tile: colour as floats, depth per pixel.
struct FragmentTile {
  proto::PixelBox box;
  std::uint32_t order_position = 0, sim_rank = 0;  // tie-break keys
  std::vector<float> rgba;                         // 4 per pixel, row-major over box
  std::vector<float> depth;                        // 1 per pixel
};

struct DecodedFragments {
  FragmentTile tile;       // empty box on error or for a header-only tile
  proto::TileError error;  // kind none on success
};

// Rejects what proto::validate rejects, tiles in a colour encoding (unsupported_encoding),
// colour that is not premultiplied RGBA in [0, 1], and a non-empty fragment whose depth is
// negative or not finite (bad_pixel, naming the pixel).
DecodedFragments decode_fragments(const proto::Tile& wire);

// Merges the fragments of `tiles` (any order). The result covers the union of the tiles'
// boxes (empty when there is nothing); merge_abuffer_rows clips that to rows [y0, y1).
FloatTile merge_abuffer(std::span<const FragmentTile> tiles);
FloatTile merge_abuffer_rows(std::span<const FragmentTile> tiles, std::uint32_t y0, std::uint32_t y1);

// Decodes and merges one compositor rank's strip: `rank` of `ranks` over a canvas of `height`
// rows. A tile that fails to decode or reaches outside the strip is reported in `error` (the
// first one) and left out; the others are still merged.
struct StripMerge {
  FloatTile tile;
  proto::TileError error;
};
StripMerge merge_strip(std::span<const proto::Tile> tiles, std::uint32_t height, std::uint32_t ranks,
                       std::uint32_t rank);

}  // namespace helio
