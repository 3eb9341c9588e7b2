#pragma once
// `turbulence` (3D minkowski; 2D works on the z = 0 plane): a magnetized, turbulent pair
// plasma made of seeded random Fourier modes, identical on every rank.
//   B = B_ABC + dB. B_ABC = (A sin kz + C cos ky, B sin kx + A cos kz, C sin ky + B cos kx)
//     with A = B = C = 1 and k = 2 pi / L per axis (static, the large scale); dB = curl A of
//     32 random transverse vector-potential modes, |n| <= 4, per-mode amplitude ~ |k|^(-11/6)
//     (a k^(-5/3) spectrum), rms 0.5, each a wave with |omega| = 0.3 |k|. Every mode is
//     divergence-free on its own, so div B = 0 exactly; J = curl B mode by mode (i k x b).
//   V = a second random solenoidal set, rms 0.2 c (speeds capped at 0.9 c); E = -V x B.
//   Species s: n_s = exp(d_s) / n_species with d_s its own random scalar set (rms 0.3), so
//     N sums to about 1; each species streams along B with 0.05 c, positive charges with B
//     and negative against it; kT / mc^2 = 0.1.
//   [demo] front_speed > 0 adds a compressive front entering at the lower x1 face: density x3
//     behind it and the downstream flow front_speed (1 - 1/3) along +x1 (the jump conditions
//     of mass flux in the front frame); B is left uncompressed so it stays divergence-free.
//   T^{mu nu} is the particles' part only (a PIC code's moment): see fluid_moments.hpp.
#include <vector>

#include "examples/fourier_modes.hpp"
#include "examples/problem.hpp"

namespace helio::demo {

class Turbulence final : public Problem {
 public:
  explicit Turbulence(const ProblemSetup& setup);
  std::unique_ptr<BlockFields> on(Cells cells, double time) const override;

  static constexpr double kFlowCap = 0.9;
  static constexpr double kDrift = 0.05;
  static constexpr double kCompression = 3.0;
  static constexpr double kTemperature = 0.1;

  const ProblemSetup& setup() const { return setup_; }
  const std::vector<Mode>& b_modes() const { return b_modes_; }
  const std::vector<Mode>& j_modes() const { return j_modes_; }
  const std::vector<Mode>& v_modes() const { return v_modes_; }
  const std::vector<Mode>& density_modes(int s) const { return n_modes_[static_cast<std::size_t>(s)]; }
  // Share of the compressed state at x1 = x, time t (0 ahead of the front, 1 behind it).
  double behind_front(double x, double t) const;

 private:
  ProblemSetup setup_;
  std::vector<Mode> b_modes_, j_modes_, v_modes_;
  std::vector<std::vector<Mode>> n_modes_;
  double front_width_ = 1.0;
};

}  // namespace helio::demo
