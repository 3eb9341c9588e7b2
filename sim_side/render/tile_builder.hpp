#pragma once
// From a renderer's float output to the wire tile: a block's kernel writes premultiplied
// float RGBA over its footprint box; the tile keeps only the bounding box of the pixels that
// are not fully transparent, quantized to the wire encoding. Shared by the 2D and 3D
// renderers; the dome's A-buffer tiles (colour and depth per pixel) are built here too.
#include <cstdint>
#include <span>

#include "proto/tile.hpp"
#include "sim_side/config/config.hpp"

namespace helio {

proto::PixelEncoding wire_encoding(WireFormat format);

// The fragment encoding of a wire format: abuffer (rgba8) or abuffer16f (rgba16f).
proto::PixelEncoding fragment_encoding(WireFormat wire);

// Bounding box (canvas coordinates) of the pixels of `rgba` (4 floats per pixel, row-major
// over `footprint`) with any channel other than 0; empty when there are none.
proto::PixelBox tight_box(std::span<const float> rgba, const proto::PixelBox& footprint);

// The tile of one block: canvas size, the tightened box, and its pixels in `encoding`
// (rgba8 or rgba16f). An all-transparent footprint gives a header-only tile. The frame and
// sender fields (session, cycle, scene, time, rank, order) are left for the caller.
// Throws std::invalid_argument when rgba does not hold footprint.area() pixels or the
// encoding is not a colour encoding (abuffer carries depth, written by the dome).
proto::Tile build_tile(std::span<const float> rgba, const proto::PixelBox& footprint,
                       std::uint32_t canvas_width, std::uint32_t canvas_height,
                       proto::PixelEncoding encoding);

// The fragment tile of one block from the kernel's float output over `footprint`: rgba (4 per
// pixel) and depth (1 per pixel), cropped to the pixels that are not transparent. Throws
// std::invalid_argument on mismatched sizes or a colour encoding.
proto::Tile build_abuffer_tile(std::span<const float> rgba, std::span<const float> depth,
                               const proto::PixelBox& footprint, std::uint32_t canvas_width,
                               std::uint32_t canvas_height, proto::PixelEncoding encoding);

}  // namespace helio
