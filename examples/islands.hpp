#pragma once
// `islands` (2D minkowski; 3D extrudes it along z): a Fadeev chain of magnetic islands in a
// current sheet, growing and drifting.
//   psi = B0 ln(cosh(k y') + eps cos(k x')),  y' = y - y_mid,  x' = x - x_mid - v_d t,
//   B = (d psi/dy, -d psi/dx, 0) = B0 k (sinh(k y'), eps sin(k x'), 0) / D,  D = cosh + eps cos,
//   J = curl B = (0, 0, -lap psi) = (0, 0, -B0 k^2 (1 - eps^2) / D^2)   (B = grad psi x z),
//   E = (0, 0, -d psi/dt): the inductive field of the growing, drifting islands (Faraday's
//     law holds exactly; its drift part is -V x B of the moving chain).
// Two islands across the box (k = 4 pi / L_x); eps grows from 0.1 towards 0.7 over
// tau = L_x / 2 (c = 1) and the chain drifts along +x at v_d = 0.25 c. The sheet plasma has the
// Fadeev density n0 (1 - eps^2) / D^2 (peaked in the islands) on a background 0.2 n0, split
// evenly between the species; each species carries its share of J_z
// (V_z,s = q_s J_z / sum_s q_s^2 n_s, so sum_s q_s n_s V_z,s = J_z) and the sheet plasma moves
// with the chain. B0 = 0.3 n0 / k^2, so the sheet's current drift is 0.3 c.
#include "examples/problem.hpp"

namespace helio::demo {

class Islands final : public Problem {
 public:
  explicit Islands(const ProblemSetup& setup);
  std::unique_ptr<BlockFields> on(Cells cells, double time) const override;

  static constexpr double kDrift = 0.25;
  static constexpr double kBackground = 0.2;
  static constexpr double kTemperature = 0.1;

  double flux(double x, double y, double t) const;  // psi
  double epsilon(double t) const;
  double epsilon_rate(double t) const;  // d eps / dt

  const ProblemSetup& setup() const { return setup_; }
  double k() const { return k_; }
  double b0() const { return b0_; }
  double x_mid() const { return x_mid_; }
  double y_mid() const { return y_mid_; }

 private:
  ProblemSetup setup_;
  double k_ = 1.0, b0_ = 1.0, tau_ = 1.0, x_mid_ = 0.0, y_mid_ = 0.0;
};

}  // namespace helio::demo
