#include "compositor/finalize.hpp"

#include <algorithm>
#include <cmath>

namespace helio {

RgbImage apply_background(const FloatTile& composite, std::uint32_t width,
                          std::uint32_t height, const std::array<float, 3>& background) {
  RgbImage frame(static_cast<int>(width), static_cast<int>(height), background[0], background[1], background[2]);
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

}  // namespace helio
