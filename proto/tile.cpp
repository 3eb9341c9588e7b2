#include "proto/tile.hpp"

#include "proto/span_codec.hpp"

namespace helio::proto {

std::size_t bytes_per_pixel(PixelEncoding encoding) {
  switch (encoding) {
    case PixelEncoding::rgba8: return 4;
    case PixelEncoding::rgba16f: return 8;
    case PixelEncoding::abuffer: return 8;
    case PixelEncoding::abuffer16f: return 12;
    case PixelEncoding::rgba8_spans: return 4;
    case PixelEncoding::rgba16f_spans: return 8;
  }
  return 0;
}

bool is_span_encoding(PixelEncoding encoding) {
  return encoding == PixelEncoding::rgba8_spans || encoding == PixelEncoding::rgba16f_spans;
}

PixelEncoding dense_encoding(PixelEncoding encoding) {
  if (encoding == PixelEncoding::rgba8_spans) return PixelEncoding::rgba8;
  if (encoding == PixelEncoding::rgba16f_spans) return PixelEncoding::rgba16f;
  return encoding;
}

const char* to_string(PixelEncoding encoding) {
  switch (encoding) {
    case PixelEncoding::rgba8: return "rgba8";
    case PixelEncoding::rgba16f: return "rgba16f";
    case PixelEncoding::abuffer: return "abuffer";
    case PixelEncoding::abuffer16f: return "abuffer16f";
    case PixelEncoding::rgba8_spans: return "rgba8_spans";
    case PixelEncoding::rgba16f_spans: return "rgba16f_spans";
  }
  return "unknown";
}

std::string describe(const Tile& tile) {
  return "tile from rank " + std::to_string(tile.sim_rank) + " (scene " +
         std::to_string(tile.scene_index) + ", cycle " + std::to_string(tile.cycle) + ")";
}

TileError validate(const Tile& tile) {
  auto fail = [&](TileErrorKind kind, const std::string& what) {
    return TileError{kind, describe(tile) + ": " + what};
  };
  if (tile.canvas_width == 0 || tile.canvas_height == 0 || tile.canvas_width > kMaxCanvasSide ||
      tile.canvas_height > kMaxCanvasSide)
    return fail(TileErrorKind::bad_canvas,
                "canvas " + std::to_string(tile.canvas_width) + "x" +
                    std::to_string(tile.canvas_height) + " is not within 1.." +
                    std::to_string(kMaxCanvasSide) + " per side");
  const std::size_t bpp = bytes_per_pixel(tile.encoding);
  if (bpp == 0)
    return fail(TileErrorKind::bad_encoding,
                "unknown pixel encoding " + std::to_string(static_cast<int>(tile.encoding)));
  const PixelBox& b = tile.box;
  if (b.empty()) {
    // Header only; where an empty box sits does not matter.
    if (!tile.pixels.empty())
      return fail(TileErrorKind::payload_size, "empty box but " +
                                                   std::to_string(tile.pixels.size()) +
                                                   " payload bytes");
    return {};
  }
  if (b.x1() > tile.canvas_width || b.y1() > tile.canvas_height)
    return fail(TileErrorKind::box_outside_canvas,
                "box x " + std::to_string(b.x0) + "+" + std::to_string(b.width) + ", y " +
                    std::to_string(b.y0) + "+" + std::to_string(b.height) +
                    " does not fit the canvas " + std::to_string(tile.canvas_width) + "x" +
                    std::to_string(tile.canvas_height));
  if (is_span_encoding(tile.encoding)) {
    if (std::string e = check_spans(tile.pixels, b, bpp); !e.empty())
      return fail(TileErrorKind::payload_size, std::string(to_string(tile.encoding)) + " payload: " + e);
    return {};
  }
  const std::uint64_t expected = b.area() * bpp;
  if (tile.pixels.size() != expected)
    return fail(TileErrorKind::payload_size,
                std::to_string(tile.pixels.size()) + " payload bytes, expected " +
                    std::to_string(expected) + " (" + std::to_string(b.width) + "x" +
                    std::to_string(b.height) + " " + to_string(tile.encoding) + ")");
  return {};
}

}  // namespace helio::proto
