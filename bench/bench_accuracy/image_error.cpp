#include "bench/bench_accuracy/image_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace helio::bench {
namespace {

struct Accumulator {
  double sq = 0;
  std::int64_t channels = 0;
  ImageError e;
  void add(const std::uint8_t* a, const std::uint8_t* b) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a[c]) - int(b[c]));
      worst = std::max(worst, d);
      sq += double(d) * d;
    }
    channels += 3;
    e.max_lsb = std::max(e.max_lsb, worst);
    e.px_over_1 += worst > 1;
    ++e.px_compared;
  }
  ImageError done() {
    e.rmse_lsb = channels ? std::sqrt(sq / double(channels)) : 0.0;
    return e;
  }
};

}  // namespace

ImageError image_error(const Rgb8Image& frame, const ReferenceCache::Entry& ref, bool same_lattice) {
  const std::uint8_t ties = same_lattice ? static_cast<std::uint8_t>(~reference::kEarlyTermTie) : 0;
  Accumulator acc;
  const int s = ref.stride, o = ref.stride / 2;
  for (int j = 0; j < ref.image.height; ++j)
    for (int i = 0; i < ref.image.width; ++i) {
      const std::size_t rp = static_cast<std::size_t>(j) * ref.image.width + i;
      if (ref.image.ambiguous[rp] & ties) {
        ++acc.e.px_flagged;
        continue;
      }
      const std::size_t fp = static_cast<std::size_t>(s * j + o) * frame.width + (s * i + o);
      acc.add(&frame.pixels[3 * fp], &ref.image.rgb8[3 * rp]);
    }
  return acc.done();
}

ImageError image_difference(const Rgb8Image& a, const Rgb8Image& b) {
  Accumulator acc;
  const std::size_t n = std::min(a.pixels.size(), b.pixels.size()) / 3;
  for (std::size_t p = 0; p < n; ++p) acc.add(&a.pixels[3 * p], &b.pixels[3 * p]);
  if (a.pixels.size() != b.pixels.size()) acc.e.max_lsb = 255;
  return acc.done();
}

}  // namespace helio::bench
