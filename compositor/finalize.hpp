#pragma once
// The root's last compositing step: the reduced tile goes over the background once, into a
// frame the size of the render region, which is then quantized to 8 bits.
#include <array>
#include <cstdint>
#include <vector>

#include "compositor/float_tile.hpp"
#include "compositor/image.hpp"

namespace helio {

// out = c + (1 - a) * background per pixel; pixels the tile does not cover get the
// background. The part of the tile outside width x height (none for validated tiles) is
// ignored. `background` is an opaque colour with channels in [0, 1].
RgbImage apply_background(const FloatTile& composite, std::uint32_t width,
                               std::uint32_t height, const std::array<float, 3>& background);


}  // namespace helio
