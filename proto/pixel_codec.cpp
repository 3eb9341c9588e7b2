#include "proto/pixel_codec.hpp"

#include <algorithm>
#include <cmath>

#include "proto/half.hpp"

namespace helio::proto {
namespace {

float clamp_unit(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0

std::uint8_t round_to_code(float v) {
  // In double, v * 255 + 0.5 is exact, so codes round at the true half-way points. It is not
  // negative, so truncation is its floor: one conversion instruction, where std::floor is a
  // libm call on the baseline x86-64 target (a fifth of a 1024^2 slice frame).
  return static_cast<std::uint8_t>(static_cast<int>(static_cast<double>(clamp_unit(v)) * 255.0 + 0.5));
}

void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xffu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

}  // namespace

void quantize_rgba8(const float* rgba, std::uint8_t* out) {
  const std::uint8_t a = round_to_code(rgba[3]);
  for (int c = 0; c < 3; ++c) out[c] = std::min(round_to_code(rgba[c]), a);
  out[3] = a;
}

void quantize_rgba16f(const float* rgba, std::uint8_t* out) {
  const std::uint16_t a = float_to_half(clamp_unit(rgba[3]));
  for (int c = 0; c < 3; ++c) {
    // Non-negative halves order like their bit patterns, so the cap can compare bits.
    const std::uint16_t v = std::min(float_to_half(clamp_unit(rgba[c])), a);
    put_u16(out + 2 * c, v);
  }
  put_u16(out + 6, a);
}

void dequantize_rgba8(const std::uint8_t* in, float* rgba) {
  for (int c = 0; c < 4; ++c) rgba[c] = static_cast<float>(in[c]) / 255.0f;
}

void dequantize_rgba16f(const std::uint8_t* in, float* rgba) {
  for (int c = 0; c < 4; ++c) rgba[c] = half_to_float(get_u16(in + 2 * c));
}

bool encode_pixels(const float* rgba, std::size_t count, PixelEncoding encoding, std::uint8_t* out) {
  if (encoding != PixelEncoding::rgba8 && encoding != PixelEncoding::rgba16f) return false;
  if (encoding == PixelEncoding::rgba8)
    for (std::size_t i = 0; i < count; ++i) quantize_rgba8(rgba + 4 * i, out + 4 * i);
  else
    for (std::size_t i = 0; i < count; ++i) quantize_rgba16f(rgba + 4 * i, out + 8 * i);
  return true;
}

bool encode_pixels(const float* rgba, std::size_t count, PixelEncoding encoding,
                   std::vector<std::uint8_t>& out) {
  if (encoding != PixelEncoding::rgba8 && encoding != PixelEncoding::rgba16f) return false;
  out.resize(count * bytes_per_pixel(encoding));
  return encode_pixels(rgba, count, encoding, out.data());
}

}  // namespace helio::proto
