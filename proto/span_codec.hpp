#pragma once
// Row spans: a tile payload that carries only the runs of pixels that are not fully
// transparent, for tiles whose box holds much empty space (corners of a projected block,
// holes in the volume). Layout (proto/README.md, "Span payloads"):
//   for each row of the box, top first: u16 run count R, then R x (u16 skip, u16 length - 1)
//   then the pixels of every run, row by row and run by run, bytes_per_pixel each
// `skip` is the number of pixels between the end of the row's previous run (the row's start
// for its first run) and this run. Pixels outside the runs are transparent.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "proto/tile.hpp"

namespace helio::proto {

struct Span {
  std::uint32_t row = 0, x = 0;  // box-relative
  std::uint32_t length = 0;      // pixels, >= 1
};

// "" when `payload` is a whole span payload for `box` with `bpp`-byte pixels, else what is
// wrong: larger than the dense box (box.area() * bpp), a table cut short, a run past its
// row's end, or pixel bytes that do not match the runs. Reads only the table (O(rows +
// runs)), never past the payload.
std::string check_spans(std::span<const std::uint8_t> payload, const PixelBox& box, std::size_t bpp);

// Calls f(const Span&, const std::uint8_t* pixels) for every run in payload order; `payload`
// must have passed check_spans.
template <class F>
void for_each_span(std::span<const std::uint8_t> payload, const PixelBox& box, std::size_t bpp, F&& f);

// The span payload of dense pixels (box.area() * bpp bytes, row-major): runs of the pixels
// with any byte not zero. span_payload_size gives its size without building it.
std::size_t span_payload_size(std::span<const std::uint8_t> dense, const PixelBox& box, std::size_t bpp);
std::vector<std::uint8_t> to_spans(std::span<const std::uint8_t> dense, const PixelBox& box, std::size_t bpp);
// Back to dense pixels, zero outside the runs (the payload must have passed check_spans).
std::vector<std::uint8_t> from_spans(std::span<const std::uint8_t> payload, const PixelBox& box, std::size_t bpp);

// The smaller layout for the wire: a dense rgba8 / rgba16f tile becomes rgba8_spans /
// rgba16f_spans when that takes fewer bytes (so a span payload is never larger than the box,
// as check_spans requires). Any other tile is left as it is.
void compact(Tile& tile);
// A span tile back in its dense encoding (others are returned as they are).
Tile expanded(const Tile& tile);

// --- implementation of the template ---

inline std::uint32_t span_u16(const std::uint8_t* p) { return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8; }

template <class F>
void for_each_span(std::span<const std::uint8_t> payload, const PixelBox& box, std::size_t bpp, F&& f) {
  std::size_t table = 0;
  for (std::uint32_t y = 0; y < box.height; ++y) table += 2 + 4 * std::size_t{span_u16(payload.data() + table)};
  const std::uint8_t* pixels = payload.data() + table;
  std::size_t at = 0;
  for (std::uint32_t y = 0; y < box.height; ++y) {
    const std::uint32_t runs = span_u16(payload.data() + at);
    at += 2;
    std::uint32_t x = 0;
    for (std::uint32_t i = 0; i < runs; ++i, at += 4) {
      Span s{y, x + span_u16(payload.data() + at), span_u16(payload.data() + at + 2) + 1};
      f(static_cast<const Span&>(s), static_cast<const std::uint8_t*>(pixels));
      pixels += std::size_t{s.length} * bpp;
      x = s.x + s.length;
    }
  }
}

}  // namespace helio::proto
