#include "examples/turbulence.hpp"

#include <cmath>
#include <numbers>

namespace helio::demo {
namespace {

constexpr double kTurbulentRms = 0.5;
constexpr double kFlowRms = 0.2;
constexpr double kLogDensityRms = 0.3;

// The ABC field as three plane waves of the mode form Re(b e^{i k.x}).
std::vector<Mode> abc_modes(const std::array<double, 3>& box) {
  const double tau = 2.0 * std::numbers::pi;
  const Complex i(0.0, 1.0);
  Mode a, b, c;
  a.k = {0.0, 0.0, tau / box[2]};  // A: (sin kz, cos kz, 0)
  a.amp = {-i, 1.0, 0.0};
  b.k = {tau / box[0], 0.0, 0.0};  // B: (0, sin kx, cos kx)
  b.amp = {0.0, -i, 1.0};
  c.k = {0.0, tau / box[1], 0.0};  // C: (cos ky, 0, sin ky)
  c.amp = {1.0, 0.0, -i};
  return {a, b, c};
}

double sign(double q) { return q > 0 ? 1.0 : q < 0 ? -1.0 : 0.0; }

class TurbulenceFields final : public BlockFields {
 public:
  TurbulenceFields(const Turbulence& p, Cells cells, double t) : BlockFields(std::move(cells), t), p_(p) {}

  const Array& density(int s) override {
    return kept(key("n", s), 1, [&](std::vector<Array>& out) {
      add_modes(p_.density_modes(s), cells(), time(), out);
      const double n0 = 1.0 / static_cast<double>(p_.setup().species.size());
      each_cell([&](std::size_t n, double x, double, double) {
        out[0][n] = n0 * std::exp(out[0][n]) * (1.0 + (Turbulence::kCompression - 1.0) * behind(x));
      });
    })[0];
  }

  const Array& velocity(int s, int c) override {
    const double q = sign(p_.setup().species[static_cast<std::size_t>(s)].charge);
    return kept(key("v", s), 3, [&](std::vector<Array>& out) {
      const auto& v = flow();
      const auto& b = kept_b();
      for (std::size_t n = 0; n < out[0].size(); ++n) {
        const double bb = std::sqrt(b[0][n] * b[0][n] + b[1][n] * b[1][n] + b[2][n] * b[2][n]);
        for (int a = 0; a < 3; ++a) out[a][n] = v[a][n] + (bb > 0 ? q * Turbulence::kDrift * b[a][n] / bb : 0.0);
      }
      cap_speed(out, 0.95);
    })[static_cast<std::size_t>(c - 1)];
  }

  double temperature(int) const override { return Turbulence::kTemperature; }

  const Array* field(VectorField f, int c) override {
    const std::size_t a = static_cast<std::size_t>(c - 1);
    switch (f) {
      case VectorField::B: return &kept_b()[a];
      case VectorField::J:
        return &kept("J", 3, [&](std::vector<Array>& out) { add_modes(p_.j_modes(), cells(), time(), out); })[a];
      case VectorField::E:
        return &kept("E", 3, [&](std::vector<Array>& out) { cross_into(flow(), kept_b(), -1.0, out); })[a];
    }
    return nullptr;
  }

 private:
  double behind(double x) const { return p_.behind_front(x, time()); }

  const std::vector<Array>& kept_b() {
    return kept("B", 3, [&](std::vector<Array>& out) { add_modes(p_.b_modes(), cells(), time(), out); });
  }

  // The bulk flow: the random set plus the downstream flow behind the front.
  const std::vector<Array>& flow() {
    return kept("V", 3, [&](std::vector<Array>& out) {
      add_modes(p_.v_modes(), cells(), time(), out);
      const double u = p_.setup().front_speed * (1.0 - 1.0 / Turbulence::kCompression);
      if (u > 0) each_cell([&](std::size_t n, double x, double, double) { out[0][n] += u * behind(x); });
      cap_speed(out, Turbulence::kFlowCap);
    });
  }

  const Turbulence& p_;
};

}  // namespace

Turbulence::Turbulence(const ProblemSetup& setup) : setup_(setup) {
  const MetricGeometry& g = setup.grid;
  SpectrumSpec spec;
  spec.dim = g.dim;
  for (int a = 0; a < 3; ++a) spec.box[a] = a < g.dim ? g.hi[a] - g.lo[a] : g.hi[0] - g.lo[0];
  Rng b_rng(setup.seed, 1), v_rng(setup.seed, 2);
  std::vector<Mode> turbulent = solenoidal_modes(spec, b_rng);
  normalize_rms(turbulent, kTurbulentRms);
  b_modes_ = abc_modes(spec.box);
  b_modes_.insert(b_modes_.end(), turbulent.begin(), turbulent.end());
  j_modes_ = curl_modes(b_modes_);
  v_modes_ = solenoidal_modes(spec, v_rng);
  normalize_rms(v_modes_, kFlowRms);
  SpectrumSpec dens = spec;
  dens.count = 16;
  for (std::size_t s = 0; s < setup.species.size(); ++s) {
    Rng rng(setup.seed, 10 + s);
    n_modes_.push_back(scalar_modes(dens, rng));
    normalize_rms(n_modes_.back(), kLogDensityRms);
  }
  front_width_ = 2.0 * (g.hi[0] - g.lo[0]) / g.cells[0];  // two cells
}

double Turbulence::behind_front(double x, double t) const {
  if (!(setup_.front_speed > 0)) return 0.0;
  const double front = setup_.grid.lo[0] + setup_.front_speed * t;  // enters at t = 0
  return 0.5 * (1.0 - std::tanh((x - front) / front_width_));
}

std::unique_ptr<BlockFields> Turbulence::on(Cells cells, double time) const {
  return std::make_unique<TurbulenceFields>(*this, std::move(cells), time);
}

}  // namespace helio::demo
