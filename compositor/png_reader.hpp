#pragma once
// Decoding PNGs back to 8-bit pixels, for tests and tools that inspect written frames.
// Any bit depth or colour type is normalised: palette and grey expand to RGB, 16-bit is
// reduced to 8, and an alpha channel (or tRNS) is kept as a fourth channel.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "compositor/png_writer.hpp"

namespace helio {

struct DecodedPng {
  int width = 0, height = 0;
  int channels = 0;                  // 3 (RGB8) or 4 (RGBA8)
  std::vector<std::uint8_t> pixels;  // channels * width * height, top row first
  std::vector<PngText> text;         // tEXt, zTXt and iTXt chunks, in file order
  const std::uint8_t* pixel(int x, int y) const {
    return pixels.data() + static_cast<std::size_t>(channels) * (static_cast<std::size_t>(y) * width + x);
  }
};

struct PngReadResult {
  DecodedPng image;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

PngReadResult read_png(const std::string& path);
PngReadResult decode_png(const std::uint8_t* data, std::size_t size);

}  // namespace helio
