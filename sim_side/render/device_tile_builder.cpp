#include "sim_side/render/device_tile_builder.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "proto/pixel_codec.hpp"
#include "sim_side/render/tile_builder.hpp"

namespace helio {
namespace {

// Whether the pixel's encoded bytes are all zero (a fully transparent pixel).
bool zero_pixel(const std::uint8_t* p, std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i)
    if (p[i]) return false;
  return true;
}

}  // namespace

proto::Tile build_tile_on_device(OpenClRuntime& rt, const cl::Buffer& rgba, const proto::PixelBox& footprint,
                                 std::uint32_t canvas_width, std::uint32_t canvas_height,
                                 proto::PixelEncoding encoding, DeviceBuffer& scratch) {
  if (encoding != proto::PixelEncoding::rgba8 && encoding != proto::PixelEncoding::rgba16f)
    throw std::invalid_argument(std::string("build_tile_on_device: encoding ") + proto::to_string(encoding) +
                                " is not a colour encoding");
  const std::size_t n = footprint.area();
  if (!rt.device.getInfo<CL_DEVICE_ENDIAN_LITTLE>()) {  // its halves would come back byte-swapped
    const MappedFloats floats(rt.queue, rgba, 4 * n);
    return build_tile(floats.values(), footprint, canvas_width, canvas_height, encoding);
  }
  if (n == 0) return tile_from_codes(nullptr, footprint, canvas_width, canvas_height, encoding);
  const std::size_t bpp = proto::bytes_per_pixel(encoding);
  cl::Buffer& out = grow(rt, scratch, n * bpp, CL_MEM_READ_WRITE);
  cl::Kernel k(rt.program("encode"), encoding == proto::PixelEncoding::rgba8 ? "encode_rgba8" : "encode_rgba16f");
  k.setArg(0, rgba);
  k.setArg(1, out);
  k.setArg(2, static_cast<cl_uint>(n));
  constexpr std::size_t kGroup = 64;
  rt.queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange((n + kGroup - 1) / kGroup * kGroup), cl::NullRange);
  const Mapped<std::uint8_t> bytes(rt.queue, out, n * bpp);
  return tile_from_codes(bytes.values().data(), footprint, canvas_width, canvas_height, encoding);
}

proto::Tile tile_from_codes(const std::uint8_t* px, const proto::PixelBox& footprint, std::uint32_t canvas_width,
                            std::uint32_t canvas_height, proto::PixelEncoding encoding) {
  proto::Tile tile;
  tile.canvas_width = canvas_width;
  tile.canvas_height = canvas_height;
  tile.encoding = encoding;
  const std::size_t bpp = proto::bytes_per_pixel(encoding);
  const std::uint32_t w = footprint.width, h = footprint.height;
  std::uint32_t x_lo = w, x_hi = 0, y_lo = h, y_hi = 0;
  for (std::uint32_t y = 0; y < h; ++y) {
    const std::uint8_t* row = px + std::size_t{y} * w * bpp;
    std::uint32_t a = 0;
    while (a < w && zero_pixel(row + std::size_t{a} * bpp, bpp)) ++a;
    if (a == w) continue;
    std::uint32_t b = w;
    while (b > a && zero_pixel(row + std::size_t{b - 1} * bpp, bpp)) --b;
    x_lo = std::min(x_lo, a);
    x_hi = std::max(x_hi, b);
    y_lo = std::min(y_lo, y);
    y_hi = y + 1;
  }
  if (x_hi == 0) return tile;
  tile.box = {footprint.x0 + x_lo, footprint.y0 + y_lo, x_hi - x_lo, y_hi - y_lo};
  const std::size_t row_bytes = std::size_t{tile.box.width} * bpp;
  tile.pixels.reserve(row_bytes * tile.box.height);  // appended row by row: no zero fill first
  for (std::uint32_t y = 0; y < tile.box.height; ++y) {
    const std::uint8_t* row = px + ((std::size_t{y_lo + y} * w) + x_lo) * bpp;
    tile.pixels.insert(tile.pixels.end(), row, row + row_bytes);
  }
  return tile;
}

}  // namespace helio
