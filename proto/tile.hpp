#pragma once
// The sparse tile one simulation rank produces per scene and frame: its premultiplied pixels
// cropped to the bounding box of its footprint, in the render region's pixel coordinates
// (origin top-left, y down, pixel (i, j) covers [i, i+1) x [j, j+1)). A rank with nothing to
// show sends a tile of zero area: the header alone, with no payload.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace helio::proto {

// Largest canvas side accepted; keeps area * pixel size far from overflowing on hostile input.
inline constexpr std::uint32_t kMaxCanvasSide = 1u << 16;

enum class PixelEncoding : std::uint8_t {
  rgba8 = 0,    // 4 bytes: premultiplied R, G, B, A, each round(v * 255)
  rgba16f = 1,  // 8 bytes: premultiplied R, G, B, A as IEEE binary16, little-endian
  abuffer = 2,  // 8 bytes: rgba8 as above, then the fragment's entry depth (float32,
                // little-endian); the dome merges these per pixel by depth
  abuffer16f = 3,  // 12 bytes: rgba16f as above, then the entry depth (float32, little-endian);
                   // the dome's fragments when the wire asks for rgba16f precision
  rgba8_spans = 4,    // rgba8 pixels in row spans: only the runs of pixels that are not fully
                      // transparent travel, after a table of the runs (proto/span_codec.hpp)
  rgba16f_spans = 5,  // rgba16f pixels in row spans
};

// Bytes per pixel of an encoding (for the span encodings, of one pixel of a run); 0 for a
// value outside the enum (a corrupt header).
std::size_t bytes_per_pixel(PixelEncoding encoding);
const char* to_string(PixelEncoding encoding);
bool is_span_encoding(PixelEncoding encoding);
// The pixel format without the span layout: rgba8_spans -> rgba8, rgba16f_spans -> rgba16f;
// any other encoding is returned as it is.
PixelEncoding dense_encoding(PixelEncoding encoding);

struct PixelBox {
  std::uint32_t x0 = 0, y0 = 0;  // top-left pixel
  std::uint32_t width = 0, height = 0;
  bool empty() const { return width == 0 || height == 0; }
  std::uint64_t area() const { return std::uint64_t{width} * height; }
  std::uint64_t x1() const { return std::uint64_t{x0} + width; }   // one past the last column
  std::uint64_t y1() const { return std::uint64_t{y0} + height; }  // one past the last row
  bool operator==(const PixelBox&) const = default;
};

struct Tile {
  // Which frame this belongs to.
  std::uint64_t session_id = 0;
  std::uint64_t cycle = 0;         // the simulation step that was rendered
  std::uint32_t scene_index = 0;   // position of the scene in the [render] table
  double sim_time = 0.0;
  std::uint32_t sim_rank = 0;      // the producing rank in the simulation communicator
  std::uint32_t order_position = 0;  // place in the front-to-back visibility order (0 = front)

  std::uint32_t canvas_width = 0, canvas_height = 0;  // the render region, in pixels
  PixelBox box;                                        // empty: header-only tile
  PixelEncoding encoding = PixelEncoding::rgba8;
  // Dense encodings: box.area() * bytes_per_pixel(encoding), row-major. Span encodings: the
  // run table and the runs' pixels (proto/span_codec.hpp).
  std::vector<std::uint8_t> pixels;
  bool operator==(const Tile&) const = default;
};

enum class TileErrorKind : std::uint8_t {
  none = 0,
  bad_canvas,       // zero or larger than kMaxCanvasSide
  bad_encoding,     // not a known PixelEncoding
  box_outside_canvas,
  payload_size,     // pixels.size() != box.area() * bytes_per_pixel, or a span payload that
                    // does not hold together
  bad_pixel,        // non-finite, outside [0, 1], or colour above alpha
  unsupported_encoding,  // valid on the wire but not accepted by this consumer
};

struct TileError {
  TileErrorKind kind = TileErrorKind::none;
  std::string message;  // names the tile (rank, scene, cycle) and what is wrong
  explicit operator bool() const { return kind != TileErrorKind::none; }
};

// Checks the header against the payload: canvas, encoding, box inside the canvas, payload
// size (for span encodings: the run table against the box and the pixels that follow it).
// Pixel values are checked where they are decoded.
TileError validate(const Tile& tile);

// "tile from rank R (scene S, cycle C)": the prefix error messages start with.
std::string describe(const Tile& tile);

}  // namespace helio::proto
