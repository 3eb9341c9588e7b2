#pragma once
// `magnetosphere` (2D spherical or qspherical, coordinates r, theta): an aligned rotating
// dipole whose field lines open into a split monopole beyond r_open(t).
//   Poloidal field from one flux function, so div B = 0 exactly:
//     B_r = psi_theta / (r^2 sin theta),  B_theta = -psi_r / (r sin theta),
//     psi = w(r) mu sin^2(theta) / r + (1 - w(r)) psi_c (1 - F(cos theta) / F(1)),
//     F(c) = Delta ln cosh(c / Delta) (a smooth |c|, so psi = 0 on the axis),
//   with the dipole moment mu = r_*^3 (|B| = 1 at the pole of the star r_* = the grid's inner
//   radius; inside w = 1 this is B_r = 2 mu cos(theta) / r^3, B_theta = mu sin(theta) / r^3),
//   w(r) = (1 - tanh((r - r_open) / (0.15 r_open))) / 2, and the open flux psi_c = mu / r_open,
//   the dipole flux through the equator at r_open. The monopole's sign flips across an
//   equatorial current sheet of angular width Delta = 0.1 in cos(theta).
//   Rotation at Omega = 1 / R_LC, the light cylinder R_LC = r_* + 0.3 (r_max - r_*): open field
//   lines are wound up, B_phi = I / (r sin theta) with the Michel current
//   I = -Omega psi (2 - psi / psi_c) tanh(cos(theta) / Delta) S(psi) (S switches it off on
//   closed lines, psi > psi_c); E = -(Omega x r) x B (corotation); V = E x B / (E^2 + B^2).
//   J = curl B analytically: J_phi = -Delta* psi / (r sin theta), J_r = I_theta / (r^2 sin theta),
//   J_theta = -I_r / (r sin theta).
//   r_open moves in from 0.9 r_max towards R_LC on the time scale R_LC (c = 1).
//   Plasma: pairs n = 100 (r_* / r)^2 (1 + 10 (1 - w) sech^2(cos(theta) / Delta)) (the sheet
//   is dense), split evenly between the species, plus the Goldreich-Julian charge
//   rho = -2 Omega B_z carried by the species of that sign; kT / mc^2 = 0.1.
#include "examples/problem.hpp"

namespace helio::demo {

class Magnetosphere final : public Problem {
 public:
  explicit Magnetosphere(const ProblemSetup& setup);
  std::unique_ptr<BlockFields> on(Cells cells, double time) const override;

  static constexpr double kSheet = 0.1;  // Delta
  static constexpr double kTemperature = 0.1;

  const ProblemSetup& setup() const { return setup_; }
  double mu() const { return mu_; }
  double omega() const { return omega_; }
  double r_open(double t) const;

  // Poloidal flux and its derivatives at (r, theta, t).
  struct Flux {
    double psi, psi_r, psi_t, psi_rr, psi_tt;
  };
  Flux flux(double r, double theta, double t) const;

 private:
  ProblemSetup setup_;
  double r_star_ = 1.0, r_max_ = 2.0, mu_ = 1.0, omega_ = 1.0, r_open0_ = 1.0;
};

}  // namespace helio::demo
