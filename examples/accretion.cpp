#include "examples/accretion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace helio::demo {
namespace {

constexpr double kTorusDensity = 50.0;
constexpr double kB0 = 0.3;
constexpr double kTorusField = 6.0;  // the torus's own toroidal field at its peak, in B0

class AccretionFields final : public BlockFields {
 public:
  AccretionFields(const Accretion& p, Cells cells, double t) : BlockFields(std::move(cells), t), p_(p) {
    r_c_ = p.torus_centre(t);
    g_ = p.growth(t);
  }

  const Array& density(int) override {
    return kept("n", 1, [&](std::vector<Array>& out) {
      const double share = 1.0 / static_cast<double>(p_.setup().species.size());
      const double w = p_.torus_width(), rh = p_.r_hole();
      each([&](std::size_t n, double r, double th) {
        const double big_r = r * std::sin(th), z = r * std::cos(th);
        const double inner = r_c_ - w;
        const double sheet = 0.05 * kTorusDensity * g_ * std::exp(-std::pow(z / (0.15 * big_r + 0.3), 2)) * 0.5 *
                             (1.0 - std::tanh((big_r - inner) / 1.0)) * (big_r > rh ? 1.0 : big_r / rh);
        const double atmosphere = 4.0 * rh / r;
        out[0][n] = share * (torus(r, th) + sheet + atmosphere);
      });
    })[0];
  }

  const Array& velocity(int, int c) override {
    return kept("V", 3, [&](std::vector<Array>& out) {
      each([&](std::size_t n, double r, double th) {
        const double big_r = r * std::sin(th);
        const double in_torus = std::min(1.0, torus(r, th) / (0.05 * kTorusDensity));  // 0 outside, 1 inside
        const double kepler = 1.0 / std::sqrt(std::max(big_r, 1.0));
        const double drag = p_.zamo_omega(r, th) * big_r;
        out[0][n] = -(1.0 - in_torus) * 0.9 * std::sqrt(2.0 * p_.mass() / (r + 2.0));
        out[2][n] = in_torus * kepler + (1.0 - in_torus) * drag;
      });
      cap_speed(out, 0.95);
    })[static_cast<std::size_t>(c - 1)];
  }

  double temperature(int) const override { return Accretion::kTemperature; }

  const Array* field(VectorField f, int c) override {
    const std::size_t a = static_cast<std::size_t>(c - 1);
    switch (f) {
      case VectorField::B: return &kept_b()[a];
      case VectorField::E:
        return &kept("D", 3, [&](std::vector<Array>& out) {
          std::vector<Array> v(3);
          for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = velocity(0, i + 1);
          cross_into(v, kept_b(), -1.0, out);
        })[a];
      case VectorField::J: return nullptr;
    }
    return nullptr;
  }

  const Array* lapse() override {
    return &kept("alpha", 1, [&](std::vector<Array>& out) {
      const double a = p_.spin();
      each([&](std::size_t n, double r, double th) {
        const double sigma = r * r + a * a * std::cos(th) * std::cos(th);
        out[0][n] = 1.0 / std::sqrt(1.0 + 2.0 * p_.mass() * r / sigma);
      });
    })[0];
  }

 private:
  double torus(double r, double th) const {
    const double big_r = r * std::sin(th), z = r * std::cos(th), w = p_.torus_width();
    const double q = 1.0 - ((big_r - r_c_) * (big_r - r_c_) + 2.0 * z * z) / (w * w);
    return q > 0 ? kTorusDensity * std::pow(q, 1.5) : 0.0;
  }

  const std::vector<Array>& kept_b() {
    return kept("B", 3, [&](std::vector<Array>& out) {
      const double beta = 3.0 * g_, rh2 = p_.r_hole() * p_.r_hole();
      each([&](std::size_t n, double r, double th) {
        const double s = std::sin(th), co = std::cos(th);
        out[0][n] = kB0 * co * (1.0 + beta * rh2 / (r * r));
        out[1][n] = -kB0 * s;
        out[2][n] = kTorusField * kB0 * torus(r, th) / kTorusDensity - p_.zamo_omega(r, th) * r * s * out[0][n];
      });
    });
  }

  // Calls f(n, r, theta) for every cell (axisymmetric: phi plays no part).
  template <class F>
  void each(F&& f) const {
    each_cell([&](std::size_t n, double r, double th, double) { f(n, r, th); });
  }

  const Accretion& p_;
  double r_c_ = 1.0, g_ = 0.0;
};

}  // namespace

Accretion::Accretion(const ProblemSetup& setup) : setup_(setup) {
  const MetricGeometry& g = setup.grid;
  a_ = g.a;
  mass_ = g.metric == Metric::kerr_schild_0 ? 0.0 : 1.0;
  r_max_ = g.hi[0];
  const double horizon = horizon_radius(g);
  r_h_ = horizon > 0 ? horizon : std::max(g.lo[0], 1.0);
  r_c_ = 0.4 * r_max_;
  width_ = 0.2 * r_max_;
}

double Accretion::torus_centre(double t) const {
  return r_c_ * (1.0 + 0.05 * std::sin(2.0 * std::numbers::pi * t / r_max_));
}

double Accretion::growth(double t) const { return 1.0 - std::exp(-2.0 * t / r_max_); }

// The angular velocity of zero-angular-momentum observers, 2 a r / ((r^2 + a^2)^2 - a^2 Delta sin^2),
// Delta = r^2 - 2 r + a^2 (Boyer-Lindquist form, used on the Kerr-Schild r, theta).
double Accretion::zamo_omega(double r, double theta) const {
  const double a = a_, s = std::sin(theta);
  const double delta = r * r - 2.0 * mass_ * r + a * a;
  const double denom = (r * r + a * a) * (r * r + a * a) - a * a * delta * s * s;
  return denom > 0 ? 2.0 * mass_ * a * r / denom : 0.0;
}

std::unique_ptr<BlockFields> Accretion::on(Cells cells, double time) const {
  return std::make_unique<AccretionFields>(*this, std::move(cells), time);
}

}  // namespace helio::demo
