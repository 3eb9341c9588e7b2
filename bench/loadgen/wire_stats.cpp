#include "bench/loadgen/wire_stats.hpp"

#include <vector>

#include "proto/pixel_codec.hpp"
#include "proto/span_codec.hpp"

namespace helio::loadgen {
namespace {

bool any(const float* p) { return p[0] != 0.0f || p[1] != 0.0f || p[2] != 0.0f || p[3] != 0.0f; }

// Active flags of a tile's box pixels, in its own encoding and after rgba8 quantization.
void activity(const proto::Tile& t, std::vector<char>& own, std::vector<char>& eight) {
  const std::size_t n = static_cast<std::size_t>(t.box.area());
  const std::size_t bpp = proto::bytes_per_pixel(t.encoding);
  own.assign(n, 0);
  eight.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    float rgba[4] = {0, 0, 0, 0};
    if (t.encoding == proto::PixelEncoding::rgba16f) proto::dequantize_rgba16f(t.pixels.data() + bpp * i, rgba);
    else proto::dequantize_rgba8(t.pixels.data() + bpp * i, rgba);
    own[i] = any(rgba);
    std::uint8_t q[4];
    proto::quantize_rgba8(rgba, q);
    eight[i] = (q[0] | q[1] | q[2] | q[3]) != 0;
  }
}

// Runs of active pixels in raster order over the region: a pixel starts a run unless the
// pixel before it (the previous one in its row, or the last one of the row above when it
// is in the first column) is inside the box and active.
std::uint64_t runs_of(const proto::Tile& t, const std::vector<char>& on, bool cut_rows) {
  const proto::PixelBox& b = t.box;
  const bool wraps = !cut_rows && b.x0 == 0 && b.width == t.canvas_width;
  std::uint64_t runs = 0;
  for (std::uint32_t y = 0; y < b.height; ++y)
    for (std::uint32_t x = 0; x < b.width; ++x) {
      const std::size_t i = std::size_t{y} * b.width + x;
      if (!on[i]) continue;
      bool continues = x > 0 ? on[i - 1] != 0 : (wraps && y > 0 && on[i - 1]);
      runs += !continues;
    }
  return runs;
}

}  // namespace

WireStats wire_stats(std::span<const proto::Tile> tiles) {
  WireStats s;
  std::vector<char> own, eight;
  for (const proto::Tile& sent : tiles) {
    ++s.tiles;
    s.message_bytes += proto::kTileFixedSize + sent.pixels.size();
    s.span_tiles += proto::is_span_encoding(sent.encoding);
    const proto::Tile t = proto::expanded(sent);  // the box, dense
    if (t.box.empty()) {
      ++s.empty_tiles;
      continue;
    }
    s.box_pixels += t.box.area();
    s.rows += t.box.height;
    activity(t, own, eight);
    for (char c : own) s.active += c != 0;
    for (char c : eight) s.active8 += c != 0;
    s.runs += runs_of(t, own, false);
    s.runs8 += runs_of(t, eight, false);
    s.row_runs += runs_of(t, own, true);
  }
  return s;
}

}  // namespace helio::loadgen
