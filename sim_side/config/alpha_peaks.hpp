#pragma once
// Folds a scene's alpha_peaks into its opacity ramp: the ramp that is, at every position, the
// largest of the ramp and the peaks' tents. It is exact (the maximum of piecewise-linear
// functions is piecewise linear, with corners where two cross), so everything that reads the
// ramp (the kernels' LUT, the double references, pre-integration) sees the bands unchanged.
#include <span>
#include <vector>

#include "sim_side/config/config.hpp"

namespace helio {

// `ramp` may be empty (no ramp: zero opacity but for the peaks); steps in it are kept. Every
// point lies in [0, 1]; positions never decrease.
std::vector<AlphaPoint> alpha_envelope(std::span<const AlphaPoint> ramp, std::span<const AlphaPeak> peaks);

}  // namespace helio
