#include "compositor/finalize.hpp"

#include <algorithm>
#include <cmath>

namespace helio {

RgbFloatFrame apply_background(const FloatTile& composite, std::uint32_t width,
                               std::uint32_t height, const std::array<float, 3>& background) {
  RgbFloatFrame frame{width, height, {}};
  frame.rgb.resize(std::size_t{width} * height * 3);
  for (std::size_t i = 0; i < frame.rgb.size(); i += 3)
    std::copy(background.begin(), background.end(), frame.rgb.begin() + i);
  if (composite.empty()) return frame;

  const proto::PixelBox& b = composite.box;
  const std::uint32_t x_end = static_cast<std::uint32_t>(std::min<std::uint64_t>(b.x1(), width));
  const std::uint32_t y_end = static_cast<std::uint32_t>(std::min<std::uint64_t>(b.y1(), height));
  for (std::uint32_t y = b.y0; y < y_end; ++y)
    for (std::uint32_t x = b.x0; x < x_end; ++x) {
      const float* p = composite.at(x, y);
      float* o = frame.rgb.data() + 3 * (std::size_t{y} * width + x);
      const float t = 1.0f - p[3];
      for (int c = 0; c < 3; ++c) o[c] = p[c] + t * background[c];
    }
  return frame;
}

std::uint8_t to_8bit(float v) {
  const float u = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
  // v * 255 + 0.5 is exact in double, so halves are recognised exactly.
  return static_cast<std::uint8_t>(std::floor(static_cast<double>(u) * 255.0 + 0.5));
}

Rgb8Frame to_rgb8(const RgbFloatFrame& frame) {
  Rgb8Frame out{frame.width, frame.height, {}};
  out.rgb.resize(frame.rgb.size());
  std::transform(frame.rgb.begin(), frame.rgb.end(), out.rgb.begin(), to_8bit);
  return out;
}

}  // namespace helio
