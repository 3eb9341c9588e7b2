#pragma once
// A kernel frame against a double reference image (volume or dome), leaving out the pixels the
// reference flags as float-vs-double ties.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "compositor/image.hpp"
#include "tests/reference/march_reference.hpp"

namespace helio::test {

struct RefDiff {
  int max_lsb = 0;                // over unflagged pixels
  std::int64_t at_1 = 0, at_2 = 0, over_2 = 0;  // unflagged pixels at 1, 2, > 2 LSB
  std::int64_t flagged = 0;       // pixels left out
  int max_lsb_flagged = 0;
  std::string summary() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "max %d LSB (%lld px at 1, %lld at 2, %lld above); %lld tie px (max %d LSB)",
                  max_lsb, static_cast<long long>(at_1), static_cast<long long>(at_2),
                  static_cast<long long>(over_2), static_cast<long long>(flagged), max_lsb_flagged);
    return buf;
  }
};

// Frames of another size give max_lsb 255 (the callers check the size themselves).
inline RefDiff ref_diff(const Rgb8Image& k, const reference::MarchRefPixels& r) {
  RefDiff d;
  if (k.pixels.size() != r.rgb8.size()) {
    d.max_lsb = 255;
    return d;
  }
  for (std::size_t p = 0; p < r.ambiguous.size(); ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(k.pixels[3 * p + c]) - int(r.rgb8[3 * p + c])));
    if (r.ambiguous[p]) {
      ++d.flagged;
      d.max_lsb_flagged = std::max(d.max_lsb_flagged, worst);
      continue;
    }
    d.max_lsb = std::max(d.max_lsb, worst);
    d.at_1 += worst == 1;
    d.at_2 += worst == 2;
    d.over_2 += worst > 2;
  }
  return d;
}

}  // namespace helio::test
