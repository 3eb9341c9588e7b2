#pragma once
// Particle moments from a problem's species fluids, the way a PIC code's moments come out of
// its particles: per-species sums over the requested species (none listed = every massive
// species, mass > 0).
//   N       sum n_s (lab frame)            Nppc  16 N (as if 16 macro-particles per unit density)
//   Rho     sum m_s n_s                     Charge  sum q_s n_s
//   V_i     the Rho-weighted mean three-velocity v (srpic; massless species weigh by n);
//           grpic: the four-velocity u^i = Gamma v^i, and V0 = Gamma / alpha.
//   T^{mu nu}  sum of perfect fluids, particles only (the EM stress is not a particle
//           moment): w Gamma^2 v^mu v^nu + p eta^{mu nu} with v^0 = 1, eta = diag(-1, 1, 1, 1),
//           proper density n' = n / Gamma, p = m n' theta, enthalpy w = m n' + 5/2 p
//           (ideal gas, adiabatic index 5/3). T^{00} = w Gamma^2 - p; cold dust gives m n Gamma.
#include <vector>

#include "examples/demo_options.hpp"
#include "examples/problem.hpp"
#include "sim_side/config/field_request.hpp"

namespace helio::demo {

constexpr double kParticlesPerCell = 16.0;

// Fills `out` (cells.size()) with the moment `r` asks for. Returns false for a request that
// is no moment, or a species id outside 1..species.size().
bool fluid_moment(const FieldRequest& r, BlockFields& fields, const std::vector<SpeciesParams>& species, Engine engine,
                  Array& out);

}  // namespace helio::demo
