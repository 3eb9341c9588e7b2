#include "examples/fourier_modes.hpp"

#include <cmath>
#include <numbers>
#include <set>

namespace helio::demo {
namespace {

std::array<Complex, 3> cross(const std::array<double, 3>& k, const std::array<Complex, 3>& a) {
  return {k[1] * a[2] - k[2] * a[1], k[2] * a[0] - k[0] * a[2], k[0] * a[1] - k[1] * a[0]};
}

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Distinct integer vectors n with 1 <= |n| <= n_max, one of each +-n pair (a real mode and its
// mirror would be the same wave).
std::vector<std::array<int, 3>> draw_wave_numbers(const SpectrumSpec& spec, Rng& rng) {
  std::set<std::array<int, 3>> seen;
  std::vector<std::array<int, 3>> out;
  const int span = 2 * spec.n_max + 1;
  int available = 0;  // lattice points in the shell, halved: bounds the loop below
  for (int a = -spec.n_max; a <= spec.n_max; ++a)
    for (int b = -spec.n_max; b <= spec.n_max; ++b)
      for (int c = spec.dim == 3 ? -spec.n_max : 0; c <= (spec.dim == 3 ? spec.n_max : 0); ++c) {
        const int q = a * a + b * b + c * c;
        available += q >= 1 && q <= spec.n_max * spec.n_max;
      }
  const int want = std::min(spec.count, available / 2);
  while (static_cast<int>(out.size()) < want) {
    std::array<int, 3> n{};
    for (int a = 0; a < 3; ++a) n[a] = static_cast<int>(rng.uniform() * span) - spec.n_max;
    if (spec.dim == 2) n[2] = 0;
    const int q = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (q < 1 || q > spec.n_max * spec.n_max) continue;
    const std::array<int, 3> m{-n[0], -n[1], -n[2]};
    if (seen.count(n) || seen.count(m)) continue;
    seen.insert(n);
    out.push_back(n);
  }
  return out;
}

Mode base_mode(const std::array<int, 3>& n, const SpectrumSpec& spec, Rng& rng) {
  Mode m;
  for (int a = 0; a < 3; ++a) m.k[a] = 2.0 * std::numbers::pi * n[a] / spec.box[a];
  m.omega = (rng.uniform() < 0.5 ? -1.0 : 1.0) * spec.phase_speed * norm(m.k);
  return m;
}

// o[i] += Re((a + i b) tx[i]); `o` and `tx` never overlap, which lets the loop vectorize.
void add_row(double* __restrict o, const Complex* __restrict tx, std::size_t n, double a, double b) {
  const double* t = reinterpret_cast<const double*>(tx);  // std::complex is (re, im) pairs
  for (std::size_t i = 0; i < n; ++i) o[i] += a * t[2 * i] - b * t[2 * i + 1];
}

}  // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream) {
  // Spread (seed, stream) over the engine's seed sequence so nearby seeds give unrelated draws.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  engine_.seed(seq);
}

double Rng::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double Rng::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::vector<Mode> scalar_modes(const SpectrumSpec& spec, Rng& rng) {
  std::vector<Mode> out;
  for (const auto& n : draw_wave_numbers(spec, rng)) {
    Mode m = base_mode(n, spec, rng);
    m.amp[0] = rng.complex_normal() * std::pow(norm(m.k), spec.slope);
    out.push_back(m);
  }
  return out;
}

std::vector<Mode> solenoidal_modes(const SpectrumSpec& spec, Rng& rng) {
  std::vector<Mode> out;
  for (const auto& n : draw_wave_numbers(spec, rng)) {
    Mode m = base_mode(n, spec, rng);
    const double kk = norm(m.k);
    // Two unit vectors across k: e1 = k x (an axis not along k), e2 = k^ x e1.
    const std::array<double, 3> khat{m.k[0] / kk, m.k[1] / kk, m.k[2] / kk};
    const std::array<double, 3> axis = std::fabs(khat[0]) < 0.6 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
    std::array<double, 3> e1{khat[1] * axis[2] - khat[2] * axis[1], khat[2] * axis[0] - khat[0] * axis[2],
                             khat[0] * axis[1] - khat[1] * axis[0]};
    const double n1 = norm(e1);
    for (double& v : e1) v /= n1;
    const std::array<double, 3> e2{khat[1] * e1[2] - khat[2] * e1[1], khat[2] * e1[0] - khat[0] * e1[2],
                                   khat[0] * e1[1] - khat[1] * e1[0]};
    const Complex alpha = rng.complex_normal(), beta = rng.complex_normal();
    // |b| = |k| |a|: scale a so that the field amplitude follows the spectrum.
    const double scale = std::pow(kk, spec.slope) / kk;
    std::array<Complex, 3> a;
    for (int c = 0; c < 3; ++c) a[c] = scale * (alpha * e1[c] + beta * e2[c]);
    const std::array<Complex, 3> kxa = cross(m.k, a);
    for (int c = 0; c < 3; ++c) m.amp[c] = Complex(0.0, 1.0) * kxa[c];
    out.push_back(m);
  }
  return out;
}

std::vector<Mode> curl_modes(const std::vector<Mode>& modes) {
  std::vector<Mode> out = modes;
  for (Mode& m : out) {
    const std::array<Complex, 3> kxb = cross(m.k, m.amp);
    for (int c = 0; c < 3; ++c) m.amp[c] = Complex(0.0, 1.0) * kxb[c];
  }
  return out;
}

double mean_square(const std::vector<Mode>& modes) {
  double s = 0.0;
  for (const Mode& m : modes)
    for (const Complex& a : m.amp) s += 0.5 * std::norm(a);
  return s;
}

void normalize_rms(std::vector<Mode>& modes, double rms) {
  const double now = std::sqrt(mean_square(modes));
  if (!(now > 0.0)) return;
  for (Mode& m : modes)
    for (Complex& a : m.amp) a *= rms / now;
}

void add_modes(const std::vector<Mode>& modes, const Cells& cells, double t, std::vector<Array>& out) {
  const std::size_t n0 = cells.x[0].size(), n1 = cells.x[1].size(), n2 = cells.x[2].size();
  const std::size_t nc = out.size(), nm = modes.size();
  // Per-axis phase tables, mode-major: table[a][m * n_a + i] = e^{i k_a x_a[i]}; the time
  // factor is folded into the x2 table.
  std::array<std::vector<Complex>, 3> table;
  for (int a = 0; a < 3; ++a) {
    const std::size_t na = cells.x[a].size();
    table[a].resize(nm * na);
    for (std::size_t m = 0; m < nm; ++m)
      for (std::size_t i = 0; i < na; ++i)
        table[a][m * na + i] = std::polar(1.0, modes[m].k[a] * cells.x[a][i] - (a == 1 ? modes[m].omega * t : 0.0));
  }
  // Rows of x1 stay in cache while every mode adds to them (modes outermost would stream the
  // whole block through memory once per mode). Plain complex products: no NaN/Inf recovery
  // is needed for unit phases and finite amplitudes.
  const auto mul = [](const Complex& a, const Complex& b) {
    return Complex(a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real());
  };
  std::vector<double> wr(nc), wi(nc);
  for (std::size_t k = 0; k < n2; ++k)
    for (std::size_t j = 0; j < n1; ++j) {
      const std::size_t row = cells.index(0, j, k);
      for (std::size_t m = 0; m < nm; ++m) {
        const Complex yz = mul(table[1][m * n1 + j], table[2][m * n2 + k]);
        for (std::size_t c = 0; c < nc; ++c) {
          const Complex w = mul(modes[m].amp[c], yz);
          wr[c] = w.real();
          wi[c] = w.imag();
        }
        const Complex* tx = table[0].data() + m * n0;
        for (std::size_t c = 0; c < nc; ++c) add_row(out[c].data() + row, tx, n0, wr[c], wi[c]);
      }
    }
}

}  // namespace helio::demo
