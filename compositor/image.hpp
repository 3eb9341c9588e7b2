#pragma once
// The compositor's frame: linear float RGB, row-major, top row first, and its 8-bit form for
// PNG encoding. Floats keep blending (background, overlays) free of 8-bit banding; the only
// quantization happens once, in to_rgb8.
#include <cstdint>
#include <vector>

namespace helio {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 * width * height, each channel nominally in [0, 1]

  RgbImage() = default;
  RgbImage(int w, int h, float r = 0, float g = 0, float b = 0);
  float* pixel(int x, int y) { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
  const float* pixel(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};

struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // 3 * width * height
};

// round(v * 255) with halves going up, clamped to [0, 255]; NaN maps to 0. Rounding (not
// truncation) keeps the mean quantization error at zero, so 1.0 maps to 255 and 0.999 too.
std::uint8_t to_u8(float v);

Rgb8Image to_rgb8(const RgbImage& image);

}  // namespace helio
