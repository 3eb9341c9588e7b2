// png_diff A.png B.png [TOLERANCE]: the largest difference of any channel of any pixel, in
// 8-bit steps; exit 0 when the two images have the same size and differ by at most TOLERANCE
// (default 1), 1 otherwise, 2 when either cannot be read.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "compositor/png_reader.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: png_diff A.png B.png [TOLERANCE]\n");
    return 2;
  }
  const int tolerance = argc > 3 ? std::atoi(argv[3]) : 1;
  const helio::PngReadResult a = helio::read_png(argv[1]), b = helio::read_png(argv[2]);
  if (!a.ok() || !b.ok()) {
    std::fprintf(stderr, "png_diff: %s\n", (!a.ok() ? argv[1] + (": " + a.error) : argv[2] + (": " + b.error)).c_str());
    return 2;
  }
  const helio::DecodedPng &x = a.image, &y = b.image;
  if (x.width != y.width || x.height != y.height || x.channels != y.channels) {
    std::printf("png_diff: sizes differ: %dx%dx%d vs %dx%dx%d\n", x.width, x.height, x.channels, y.width, y.height,
                y.channels);
    return 1;
  }
  int worst = 0;
  std::size_t off = 0;
  for (std::size_t i = 0; i < x.pixels.size(); ++i) {
    const int d = std::abs(int{x.pixels[i]} - int{y.pixels[i]});
    worst = d > worst ? d : worst;
    off += d > tolerance;
  }
  std::printf("png_diff: max %d LSB, %zu of %zu values over %d\n", worst, off, x.pixels.size(), tolerance);
  return worst <= tolerance ? 0 : 1;
}
