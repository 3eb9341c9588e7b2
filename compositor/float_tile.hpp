#pragma once
// A tile in the compositor's working form: premultiplied float RGBA over a pixel box of the
// render region (same coordinates as proto::Tile). Pixels outside the box are transparent.
#include <cstddef>
#include <vector>

#include "proto/tile.hpp"

namespace helio {

struct FloatTile {
  proto::PixelBox box;      // empty box: the transparent tile, with no pixels
  std::vector<float> rgba;  // 4 floats per pixel, row-major over the box

  bool empty() const { return box.empty(); }
  // Pixel at absolute region coordinates (x, y), which must lie inside the box.
  float* at(std::uint32_t x, std::uint32_t y) { return rgba.data() + offset(x, y); }
  const float* at(std::uint32_t x, std::uint32_t y) const { return rgba.data() + offset(x, y); }

 private:
  std::size_t offset(std::uint32_t x, std::uint32_t y) const {
    return 4 * ((std::size_t{y} - box.y0) * box.width + (std::size_t{x} - box.x0));
  }
};

// A fully transparent tile covering `box` (no pixels when the box is empty).
inline FloatTile transparent_tile(proto::PixelBox box) {
  FloatTile t;
  if (box.empty()) return t;
  t.box = box;
  t.rgba.assign(4 * static_cast<std::size_t>(box.area()), 0.0f);
  return t;
}

}  // namespace helio
