#pragma once
// When a ray may stop marching: once it is as opaque as render.volume.early_term_alpha asks
// AND what lies behind can no longer move an 8-bit channel by half a step (transmittance below
// 1/510). The second condition keeps early termination what the spec calls it, a speed
// optimisation only: each block of a split marches with its own alpha, so a block behind one
// that stopped adds light the one-block ray cut off; under half a step each, a split image
// stays within 1 LSB of the whole (at 0.99 alone it differed by up to 3 LSB in opaque shells).
#include <algorithm>

namespace helio {

inline constexpr double kInvisibleTransmittance = 1.0 / 510.0;

// The alpha at which the volume and dome marches stop, for a configured early_term_alpha.
inline double early_term_threshold(double configured) {
  return std::max(configured, 1.0 - kInvisibleTransmittance);
}

}  // namespace helio
