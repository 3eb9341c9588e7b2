#pragma once
// The kernels carry lattice indices (t_k = k ds) as float, so every index a ray can reach
// must be exact in float: below 2^24. One check for the volume and dome views.
#include <optional>
#include <string>

#include "sim_side/config/config.hpp"

namespace helio {

constexpr double kMaxLatticeIndex = 16777216.0;  // 2^24

// The step's key: render.volume.step_size when one is set, else render.volume.samples.
inline const char* step_key(double step_size) {
  return step_size > 0.0 ? "render.volume.step_size" : "render.volume.samples";
}

// An error when ds is not finite and > 0, or when a ray reaching `reach` (world units from
// its start) takes an index of 2^24 or more; `what` says what the reach is.
std::optional<Diagnostic> lattice_error(double ds, double reach, double step_size, const std::string& what);

}  // namespace helio
