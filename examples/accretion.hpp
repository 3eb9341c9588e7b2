#pragma once
// `accretion` (2D kerr_schild, qkerr_schild or kerr_schild_0; engine grpic): a thick torus
// around a spinning black hole (spin a = [grid.metric] ks_a, unit mass) threaded by a
// vertical field. The geometry is drawn in flat-space terms on the Kerr-Schild (r, theta):
// a picture to render, not a GR equilibrium.
//   Torus: n = 50 (1 - ((R - r_c)^2 + 2 Z^2) / w^2)^1.5 inside, R = r sin(theta), Z = r cos(theta),
//     r_c = 0.4 r_max breathing by 5 % with period r_max, w = 0.2 r_max; a thin inflow sheet
//     from its inner edge that builds up as g(t) = 1 - exp(-2 t / r_max); an atmosphere
//     4 r_h / r (r_h the outer horizon, or the inner radius without one).
//   B: poloidal from psi = B0 sin^2(theta) (r^2 + beta r_h^2) / 2, so div B = 0: a vertical field
//     B0 = 0.3 whose flux piles up on the hole as beta = 3 g(t) grows; toroidal
//     B_phi = 6 B0 n_torus / 50 - omega R B_r (the torus's own loops, and the vertical field
//     wound by frame dragging, omega the ZAMO angular velocity of the Kerr metric).
//   V: Keplerian rotation 1 / sqrt(R) in the torus; elsewhere free-fall-like infall
//     0.9 sqrt(2 / (r + 2)) and frame dragging omega R (kept below c).
//   D (the E slot in grpic) = -V x B. J is not defined here (the scene is skipped).
//   GR moments: V is the four-velocity u^i = Gamma v^i and V0 = Gamma / alpha, with the
//   Kerr-Schild lapse alpha = 1 / sqrt(1 + 2 r / (r^2 + a^2 cos^2 theta)).
#include "examples/problem.hpp"

namespace helio::demo {

class Accretion final : public Problem {
 public:
  explicit Accretion(const ProblemSetup& setup);
  std::unique_ptr<BlockFields> on(Cells cells, double time) const override;

  static constexpr double kTemperature = 0.05;

  const ProblemSetup& setup() const { return setup_; }
  double spin() const { return a_; }
  double mass() const { return mass_; }  // 1, or 0 for kerr_schild_0
  double r_hole() const { return r_h_; }
  double torus_centre(double t) const;
  double torus_width() const { return width_; }
  double growth(double t) const;  // g(t)
  double zamo_omega(double r, double theta) const;

 private:
  ProblemSetup setup_;
  double a_ = 0.0, mass_ = 1.0, r_h_ = 1.0, r_c_ = 1.0, width_ = 1.0, r_max_ = 1.0;
};

}  // namespace helio::demo
