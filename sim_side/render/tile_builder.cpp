#include "sim_side/render/tile_builder.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "proto/abuffer_codec.hpp"
#include "proto/pixel_codec.hpp"

namespace helio {

proto::PixelEncoding wire_encoding(WireFormat format) {
  return format == WireFormat::rgba16f ? proto::PixelEncoding::rgba16f : proto::PixelEncoding::rgba8;
}

proto::PixelBox tight_box(std::span<const float> rgba, const proto::PixelBox& footprint) {
  std::uint32_t x_lo = footprint.width, x_hi = 0, y_lo = footprint.height, y_hi = 0;
  for (std::uint32_t y = 0; y < footprint.height; ++y) {
    const float* row = rgba.data() + 4 * std::size_t{y} * footprint.width;
    for (std::uint32_t x = 0; x < footprint.width; ++x) {
      const float* p = row + 4 * std::size_t{x};
      // != 0 rather than > 0, so a stray negative or NaN still reaches the quantizer (which
      // clamps it) instead of being cut away unseen.
      if (!(p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f && p[3] == 0.0f)) {
        x_lo = std::min(x_lo, x);
        x_hi = std::max(x_hi, x + 1);
        y_lo = std::min(y_lo, y);
        y_hi = y + 1;
      }
    }
  }
  if (x_hi == 0) return {footprint.x0, footprint.y0, 0, 0};
  return {footprint.x0 + x_lo, footprint.y0 + y_lo, x_hi - x_lo, y_hi - y_lo};
}

proto::Tile build_tile(std::span<const float> rgba, const proto::PixelBox& footprint, std::uint32_t canvas_width,
                       std::uint32_t canvas_height, proto::PixelEncoding encoding) {
  if (rgba.size() != 4 * footprint.area())
    throw std::invalid_argument("build_tile: " + std::to_string(rgba.size()) + " floats for a footprint of " +
                                std::to_string(footprint.area()) + " pixels");
  if (encoding != proto::PixelEncoding::rgba8 && encoding != proto::PixelEncoding::rgba16f)
    throw std::invalid_argument(std::string("build_tile: encoding ") + proto::to_string(encoding) +
                                " is not a colour encoding");
  proto::Tile tile;
  tile.canvas_width = canvas_width;
  tile.canvas_height = canvas_height;
  tile.encoding = encoding;
  const proto::PixelBox box = tight_box(rgba, footprint);
  tile.box = box;
  if (box.empty()) {
    tile.box = {};
    return tile;
  }
  // Row by row straight from the footprint: no float copy of the box.
  const std::size_t row_bytes = std::size_t{box.width} * proto::bytes_per_pixel(encoding);
  tile.pixels.resize(row_bytes * box.height);
  for (std::uint32_t y = 0; y < box.height; ++y) {
    const std::size_t src = 4 * ((std::size_t{box.y0 - footprint.y0} + y) * footprint.width + (box.x0 - footprint.x0));
    proto::encode_pixels(rgba.data() + src, box.width, encoding, tile.pixels.data() + row_bytes * y);
  }
  return tile;
}

proto::PixelEncoding fragment_encoding(WireFormat wire) {
  return wire == WireFormat::rgba16f ? proto::PixelEncoding::abuffer16f : proto::PixelEncoding::abuffer;
}

proto::Tile build_abuffer_tile(std::span<const float> rgba, std::span<const float> depth,
                               const proto::PixelBox& footprint, std::uint32_t canvas_width,
                               std::uint32_t canvas_height, proto::PixelEncoding encoding) {
  if (!proto::is_fragment_encoding(encoding))
    throw std::invalid_argument(std::string("build_abuffer_tile: ") + proto::to_string(encoding) +
                                " is not a fragment encoding");
  if (rgba.size() != 4 * footprint.area() || depth.size() != footprint.area())
    throw std::invalid_argument("build_abuffer_tile: " + std::to_string(rgba.size()) + " colour floats and " +
                                std::to_string(depth.size()) + " depths for a footprint of " +
                                std::to_string(footprint.area()) + " pixels");
  proto::Tile tile;
  tile.canvas_width = canvas_width;
  tile.canvas_height = canvas_height;
  tile.encoding = encoding;
  const proto::PixelBox box = tight_box(rgba, footprint);
  if (box.empty()) return tile;
  tile.box = box;
  std::vector<float> c(4 * static_cast<std::size_t>(box.area())), d(static_cast<std::size_t>(box.area()));
  for (std::uint32_t y = 0; y < box.height; ++y) {
    const std::size_t src = (std::size_t{box.y0 - footprint.y0} + y) * footprint.width + (box.x0 - footprint.x0);
    std::copy_n(rgba.data() + 4 * src, 4 * std::size_t{box.width}, c.data() + 4 * std::size_t{y} * box.width);
    std::copy_n(depth.data() + src, std::size_t{box.width}, d.data() + std::size_t{y} * box.width);
  }
  proto::encode_abuffer_pixels(c.data(), d.data(), box.area(), encoding, tile.pixels);
  return tile;
}

}  // namespace helio
