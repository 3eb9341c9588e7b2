#include "proto/span_codec.hpp"

#include <cstring>

#include "proto/le_bytes.hpp"

namespace helio::proto {
namespace {

bool blank(const std::uint8_t* p, std::size_t bpp) {
  for (std::size_t i = 0; i < bpp; ++i)
    if (p[i]) return false;
  return true;
}

// Calls f(row, x, length) for the maximal runs of non-blank pixels of each row, and g(row,
// runs) once a row is done.
template <class Run, class Row>
void runs_of(std::span<const std::uint8_t> dense, const PixelBox& box, std::size_t bpp, Run&& f, Row&& g) {
  for (std::uint32_t y = 0; y < box.height; ++y) {
    const std::uint8_t* row = dense.data() + std::size_t{y} * box.width * bpp;
    std::uint32_t runs = 0;
    for (std::uint32_t x = 0; x < box.width;) {
      if (blank(row + std::size_t{x} * bpp, bpp)) {
        ++x;
        continue;
      }
      std::uint32_t end = x + 1;
      while (end < box.width && !blank(row + std::size_t{end} * bpp, bpp)) ++end;
      f(y, x, end - x);
      ++runs;
      x = end;
    }
    g(y, runs);
  }
}

}  // namespace

std::string check_spans(std::span<const std::uint8_t> payload, const PixelBox& box, std::size_t bpp) {
  if (box.empty()) return payload.empty() ? "" : "an empty box has no span payload";
  // Never larger than the dense box: a receiver can bound a tile by its session's region, and
  // decoding can never take more memory than the dense form would.
  if (payload.size() > box.area() * bpp)
    return std::to_string(payload.size()) + " bytes, more than the dense box's " + std::to_string(box.area() * bpp);
  std::size_t at = 0;
  std::uint64_t pixels = 0;
  for (std::uint32_t y = 0; y < box.height; ++y) {
    if (payload.size() - at < 2) return "the run table ends in row " + std::to_string(y);
    const std::uint32_t runs = span_u16(payload.data() + at);
    at += 2;
    if ((payload.size() - at) / 4 < runs)
      return "row " + std::to_string(y) + " announces " + std::to_string(runs) + " runs; the table ends first";
    std::uint64_t x = 0;
    for (std::uint32_t i = 0; i < runs; ++i, at += 4) {
      const std::uint64_t skip = span_u16(payload.data() + at), length = span_u16(payload.data() + at + 2) + 1u;
      x += skip + length;
      if (x > box.width)
        return "run " + std::to_string(i) + " of row " + std::to_string(y) + " ends at column " + std::to_string(x) +
               ", past the box width " + std::to_string(box.width);
      pixels += length;
    }
  }
  const std::uint64_t want = pixels * bpp;
  if (payload.size() - at != want)
    return std::to_string(payload.size() - at) + " pixel bytes after the run table, its " + std::to_string(pixels) +
           " pixels take " + std::to_string(want);
  return {};
}

std::size_t span_payload_size(std::span<const std::uint8_t> dense, const PixelBox& box, std::size_t bpp) {
  std::size_t bytes = 0;
  runs_of(dense, box, bpp, [&](std::uint32_t, std::uint32_t, std::uint32_t n) { bytes += 4 + n * bpp; },
          [&](std::uint32_t, std::uint32_t) { bytes += 2; });
  return bytes;
}

std::vector<std::uint8_t> to_spans(std::span<const std::uint8_t> dense, const PixelBox& box, std::size_t bpp) {
  std::vector<std::uint8_t> table, pixels;
  LeWriter t(table);
  std::size_t row_start = 0;
  std::uint32_t last_end = 0;
  runs_of(
      dense, box, bpp,
      [&](std::uint32_t y, std::uint32_t x, std::uint32_t n) {
        if (table.size() == row_start) t.u16(0);  // the row's count, filled in when it is done
        t.u16(static_cast<std::uint16_t>(x - last_end));
        t.u16(static_cast<std::uint16_t>(n - 1));
        const std::uint8_t* src = dense.data() + (std::size_t{y} * box.width + x) * bpp;
        pixels.insert(pixels.end(), src, src + std::size_t{n} * bpp);
        last_end = x + n;
      },
      [&](std::uint32_t, std::uint32_t runs) {
        if (table.size() == row_start) t.u16(0);
        table[row_start] = static_cast<std::uint8_t>(runs);
        table[row_start + 1] = static_cast<std::uint8_t>(runs >> 8);
        row_start = table.size();
        last_end = 0;
      });
  table.insert(table.end(), pixels.begin(), pixels.end());
  return table;
}

std::vector<std::uint8_t> from_spans(std::span<const std::uint8_t> payload, const PixelBox& box, std::size_t bpp) {
  std::vector<std::uint8_t> dense(static_cast<std::size_t>(box.area()) * bpp, 0);
  for_each_span(payload, box, bpp, [&](const Span& s, const std::uint8_t* px) {
    std::memcpy(dense.data() + (std::size_t{s.row} * box.width + s.x) * bpp, px, std::size_t{s.length} * bpp);
  });
  return dense;
}

void compact(Tile& tile) {
  if ((tile.encoding != PixelEncoding::rgba8 && tile.encoding != PixelEncoding::rgba16f) || tile.box.empty() ||
      validate(tile))
    return;
  const std::size_t bpp = bytes_per_pixel(tile.encoding);
  if (span_payload_size(tile.pixels, tile.box, bpp) >= tile.pixels.size()) return;
  tile.pixels = to_spans(tile.pixels, tile.box, bpp);
  tile.encoding = tile.encoding == PixelEncoding::rgba8 ? PixelEncoding::rgba8_spans : PixelEncoding::rgba16f_spans;
}

Tile expanded(const Tile& tile) {
  if (!is_span_encoding(tile.encoding) || validate(tile)) return tile;
  Tile out = tile;
  out.encoding = dense_encoding(tile.encoding);
  out.pixels = tile.box.empty() ? std::vector<std::uint8_t>{} : from_spans(tile.pixels, tile.box, bytes_per_pixel(tile.encoding));
  return out;
}

}  // namespace helio::proto
