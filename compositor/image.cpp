#include "compositor/image.hpp"

namespace helio {

RgbImage::RgbImage(int w, int h, float r, float g, float b) : width(w), height(h) {
  const std::size_t n = (w > 0 && h > 0) ? static_cast<std::size_t>(w) * h : 0;
  rgb.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    rgb[3 * i] = r;
    rgb[3 * i + 1] = g;
    rgb[3 * i + 2] = b;
  }
}

std::uint8_t to_u8(float v) {
  // Exact in double (a float times 255 needs 32 bits of mantissa). Branch-free selects so the
  // conversion loop vectorizes; NaN fails `d > 0` and ends up as 0. The value is in
  // [0, 255.5) before the clamp, so truncation is floor.
  double d = static_cast<double>(v) * 255.0 + 0.5;
  d = d > 0.0 ? d : 0.0;
  d = d < 255.0 ? d : 255.0;
  return static_cast<std::uint8_t>(static_cast<int>(d));
}

Rgb8Image to_rgb8(const RgbImage& image) {
  Rgb8Image out;
  out.width = image.width;
  out.height = image.height;
  out.pixels.resize(image.rgb.size());
  for (std::size_t i = 0; i < image.rgb.size(); ++i) out.pixels[i] = to_u8(image.rgb[i]);
  return out;
}

}  // namespace helio
