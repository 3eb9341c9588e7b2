#include "proto/abuffer_codec.hpp"

#include <cstring>

#include "proto/pixel_codec.hpp"

namespace helio::proto {

bool is_fragment_encoding(PixelEncoding encoding) {
  return encoding == PixelEncoding::abuffer || encoding == PixelEncoding::abuffer16f;
}

bool encode_abuffer_pixels(const float* rgba, const float* depth, std::size_t count, PixelEncoding encoding,
                           std::vector<std::uint8_t>& out) {
  if (!is_fragment_encoding(encoding)) return false;
  const std::size_t bpp = bytes_per_pixel(encoding), colour = bpp - 4;
  out.resize(bpp * count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint8_t* p = out.data() + bpp * i;
    if (encoding == PixelEncoding::abuffer)
      quantize_rgba8(rgba + 4 * i, p);
    else
      quantize_rgba16f(rgba + 4 * i, p);
    std::uint32_t bits;
    std::memcpy(&bits, depth + i, 4);
    for (std::size_t b = 0; b < 4; ++b) p[colour + b] = static_cast<std::uint8_t>(bits >> (8 * b));
  }
  return true;
}

void decode_abuffer_pixel(const std::uint8_t* in, PixelEncoding encoding, float* rgba, float* depth) {
  const std::size_t colour = bytes_per_pixel(encoding) - 4;
  if (encoding == PixelEncoding::abuffer)
    dequantize_rgba8(in, rgba);
  else
    dequantize_rgba16f(in, rgba);
  std::uint32_t bits = 0;
  for (std::size_t b = 0; b < 4; ++b) bits |= static_cast<std::uint32_t>(in[colour + b]) << (8 * b);
  std::memcpy(depth, &bits, 4);
}

}  // namespace helio::proto
