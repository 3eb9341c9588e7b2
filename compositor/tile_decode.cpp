#include "compositor/tile_decode.hpp"

#include <cmath>
#include <string>

#include "proto/pixel_codec.hpp"
#include "proto/span_codec.hpp"

namespace helio {
namespace {

bool valid_premultiplied(const float* p) {
  for (int c = 0; c < 4; ++c)
    if (!(p[c] >= 0.0f && p[c] <= 1.0f)) return false;  // also rejects NaN
  return p[0] <= p[3] && p[1] <= p[3] && p[2] <= p[3];
}

DecodedTile failure(proto::TileErrorKind kind, std::string message) {
  return {FloatTile{}, proto::TileError{kind, std::move(message)}};
}

}  // namespace

DecodedTile to_float_tile(const proto::Tile& wire) {
  if (proto::TileError e = proto::validate(wire)) return {FloatTile{}, std::move(e)};
  const proto::PixelEncoding format = proto::dense_encoding(wire.encoding);
  if (format != proto::PixelEncoding::rgba8 && format != proto::PixelEncoding::rgba16f)
    return failure(proto::TileErrorKind::unsupported_encoding,
                   proto::describe(wire) + ": " + proto::to_string(wire.encoding) +
                       " tiles are merged by depth, not composited in order");
  if (wire.box.empty()) return {};

  DecodedTile out;
  out.tile = transparent_tile(wire.box);
  const bool is8 = format == proto::PixelEncoding::rgba8;
  const std::size_t bpp = proto::bytes_per_pixel(wire.encoding);
  // Decodes `n` pixels from `in` to box pixels first, first + 1, ...; false at a bad one.
  std::size_t bad = 0;
  const auto run = [&](std::size_t first, std::size_t n, const std::uint8_t* in) {
    for (std::size_t i = 0; i < n; ++i) {
      float* p = out.tile.rgba.data() + 4 * (first + i);
      if (is8)
        proto::dequantize_rgba8(in + bpp * i, p);
      else
        proto::dequantize_rgba16f(in + bpp * i, p);
      if (!valid_premultiplied(p)) {
        bad = first + i;
        return false;
      }
    }
    return true;
  };
  bool ok = true;
  if (proto::is_span_encoding(wire.encoding))
    proto::for_each_span(wire.pixels, wire.box, bpp, [&](const proto::Span& s, const std::uint8_t* in) {
      ok = ok && run(std::size_t{s.row} * wire.box.width + s.x, s.length, in);
    });
  else
    ok = run(0, static_cast<std::size_t>(wire.box.area()), wire.pixels.data());
  if (!ok) {
    const float* p = out.tile.rgba.data() + 4 * bad;
    const std::size_t x = wire.box.x0 + bad % wire.box.width, y = wire.box.y0 + bad / wire.box.width;
    return failure(proto::TileErrorKind::bad_pixel,
                   proto::describe(wire) + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                       ") is not premultiplied RGBA in [0, 1] (r " + std::to_string(p[0]) + ", g " +
                       std::to_string(p[1]) + ", b " + std::to_string(p[2]) + ", a " + std::to_string(p[3]) + ")");
  }
  return out;
}

}  // namespace helio
