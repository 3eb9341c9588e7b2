#include "sim_side/geometry/lattice_limit.hpp"

#include <cmath>

namespace helio {

std::optional<Diagnostic> lattice_error(double ds, double reach, double step_size, const std::string& what) {
  if (!(ds > 0.0) || !std::isfinite(ds)) return error_at(step_key(step_size), "the ray step must be finite and > 0");
  if (reach / ds >= kMaxLatticeIndex)
    return error_at(step_key(step_size), "the ray step is too fine (" + std::to_string(reach / ds) + " steps " + what +
                                             "; at most 2^24)");
  return std::nullopt;
}

}  // namespace helio
