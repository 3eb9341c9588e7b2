#pragma once
// How many bricks (8 cells a side, from the grid's origin) of a global field have a whole
// trilinear footprint (the brick and one cell around it, within the field) that maps to
// alpha 0: counted in double with a fine sweep of the value range, independently of the
// renderers' classification, so that a skipping test whose scene has nothing to skip fails
// instead of passing.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "sim_side/render/transfer_function.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {

inline int transparent_bricks(const GlobalField& field, std::span<const AlphaPoint> ramp,
                              const ValueNormalization& norm) {
  const auto& n = field.box.n;
  int count = 0;
  for (std::int64_t bz = 0; bz < n[2]; bz += 8)
    for (std::int64_t by = 0; by < n[1]; by += 8)
      for (std::int64_t bx = 0; bx < n[0]; bx += 8) {
        double lo = 1e300, hi = -1e300;
        for (std::int64_t k = std::max<std::int64_t>(bz - 1, 0); k <= std::min(bz + 8, n[2] - 1); ++k)
          for (std::int64_t j = std::max<std::int64_t>(by - 1, 0); j <= std::min(by + 8, n[1] - 1); ++j)
            for (std::int64_t i = std::max<std::int64_t>(bx - 1, 0); i <= std::min(bx + 8, n[0] - 1); ++i) {
              const double v = field.at(i, j, k);
              if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
            }
        bool clear = true;
        for (double t = normalize(norm, lo); t <= normalize(norm, hi) && clear; t += 1e-3)
          clear = ramp_alpha(ramp, t) == 0.0;
        count += clear;
      }
  return count;
}

}  // namespace helio::test
