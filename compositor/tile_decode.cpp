#include "compositor/tile_decode.hpp"

#include <cmath>
#include <string>

#include "proto/pixel_codec.hpp"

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
  if (wire.encoding != proto::PixelEncoding::rgba8 &&
      wire.encoding != proto::PixelEncoding::rgba16f)
    return failure(proto::TileErrorKind::unsupported_encoding,
                   proto::describe(wire) + ": " + proto::to_string(wire.encoding) +
                       " tiles are merged by depth, not composited in order");
  if (wire.box.empty()) return {};

  DecodedTile out;
  out.tile = transparent_tile(wire.box);
  const bool is8 = wire.encoding == proto::PixelEncoding::rgba8;
  const std::size_t bpp = proto::bytes_per_pixel(wire.encoding);
  const std::size_t n = static_cast<std::size_t>(wire.box.area());
  for (std::size_t i = 0; i < n; ++i) {
    float* p = out.tile.rgba.data() + 4 * i;
    const std::uint8_t* in = wire.pixels.data() + bpp * i;
    if (is8)
      proto::dequantize_rgba8(in, p);
    else
      proto::dequantize_rgba16f(in, p);
    if (!valid_premultiplied(p)) {
      const std::size_t x = wire.box.x0 + i % wire.box.width, y = wire.box.y0 + i / wire.box.width;
      return failure(proto::TileErrorKind::bad_pixel,
                     proto::describe(wire) + ": pixel (" + std::to_string(x) + ", " +
                         std::to_string(y) + ") is not premultiplied RGBA in [0, 1] (r " +
                         std::to_string(p[0]) + ", g " + std::to_string(p[1]) + ", b " +
                         std::to_string(p[2]) + ", a " + std::to_string(p[3]) + ")");
    }
  }
  return out;
}

}  // namespace helio
