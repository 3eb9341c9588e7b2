#pragma once
// The root's last compositing step: the reduced tile goes over the background once, into a
// frame the size of the render region, which is then quantized to 8 bits.
// (A minimal frame type of its own; compositor/image.hpp may later take its place.)
#include <array>
#include <cstdint>
#include <vector>

#include "compositor/float_tile.hpp"

namespace helio {

struct RgbFloatFrame {
  std::uint32_t width = 0, height = 0;
  std::vector<float> rgb;  // 3 floats per pixel, row-major, top row first
};

struct Rgb8Frame {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, row-major, top row first
};

// out = c + (1 - a) * background per pixel; pixels the tile does not cover get the
// background. The part of the tile outside width x height (none for validated tiles) is
// ignored. `background` is an opaque colour with channels in [0, 1].
RgbFloatFrame apply_background(const FloatTile& composite, std::uint32_t width,
                               std::uint32_t height, const std::array<float, 3>& background);

// Nearest 8-bit code of v clamped to [0, 1] (NaN as 0), halves rounding up.
std::uint8_t to_8bit(float v);
Rgb8Frame to_rgb8(const RgbFloatFrame& frame);

}  // namespace helio
