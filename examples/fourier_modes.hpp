#pragma once
// Sums of plane waves on a block: f(x, t) = sum_m Re(amp_m exp(i (k_m . x - omega_m t))), for
// scalars (one amplitude) and vectors (three), and the seeded random mode sets the turbulence
// problem is built from. The random numbers come from std::mt19937_64, whose sequence the C++
// standard fixes, turned into doubles by hand, so every rank (and every machine) draws the
// same modes from the same seed.
#include <array>
#include <complex>
#include <cstdint>
#include <random>
#include <vector>

#include "examples/problem.hpp"

namespace helio::demo {

using Complex = std::complex<double>;

struct Mode {
  std::array<double, 3> k{0.0, 0.0, 0.0};
  std::array<Complex, 3> amp{};  // scalars use amp[0]
  double omega = 0.0;
};

// out[c] += Re(amp[c] e^{i (k.x - omega t)}) at every cell, for c < out.size() (1 or 3
// arrays of cells.size()). Separable: one table of e^{i k_a x_a} per axis and mode, so a
// cell costs a complex product per mode rather than a sine.
void add_modes(const std::vector<Mode>& modes, const Cells& cells, double t, std::vector<Array>& out);

// Mean square over a periodic box of the sum (distinct wave vectors, no k / -k pairs):
// sum_m sum_c |amp_m[c]|^2 / 2.
double mean_square(const std::vector<Mode>& modes);

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream);
  double uniform();  // [0, 1)
  double normal();   // standard normal (Box-Muller)
  Complex complex_normal() { return {normal(), normal()}; }

 private:
  std::mt19937_64 engine_;
};

struct SpectrumSpec {
  int count = 32;            // modes drawn
  int n_max = 4;             // |n| in [1, n_max], k = 2 pi n / L per axis
  int dim = 3;               // 2: n3 = 0
  std::array<double, 3> box{1.0, 1.0, 1.0};  // L per axis
  double slope = -11.0 / 6.0;  // per-mode amplitude ~ |k|^slope (a k^-5/3 energy spectrum in 3D)
  double phase_speed = 0.3;    // |omega| = phase_speed |k|, random sign
};

// `count` distinct integer wave vectors with random amplitudes following the spectrum.
// Scalar modes: amp[0] complex normal, scaled. Solenoidal modes: a random complex vector
// potential a perpendicular to k; the mode's amplitudes are then b = i k x a (so the field
// is curl A and divergence-free mode by mode). Neither set is normalized here.
std::vector<Mode> scalar_modes(const SpectrumSpec& spec, Rng& rng);
std::vector<Mode> solenoidal_modes(const SpectrumSpec& spec, Rng& rng);

// The curl of a solenoidal set: amplitudes i k x amp.
std::vector<Mode> curl_modes(const std::vector<Mode>& modes);

// Multiplies every amplitude so that the sum's root mean square becomes `rms`.
void normalize_rms(std::vector<Mode>& modes, double rms);

}  // namespace helio::demo
