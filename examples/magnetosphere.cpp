#include "examples/magnetosphere.hpp"

#include <cmath>

namespace helio::demo {
namespace {

double sech2(double x) {
  const double c = std::cosh(x);
  return 1.0 / (c * c);
}

class MagnetosphereFields final : public BlockFields {
 public:
  MagnetosphereFields(const Magnetosphere& p, Cells cells, double t) : BlockFields(std::move(cells), t), p_(p) {}

  const Array& density(int s) override {
    return kept(key("n", s), 1, [&](std::vector<Array>& out) {
      const auto& sp = p_.setup().species;
      const double q = sp[static_cast<std::size_t>(s)].charge;
      int same_sign = 0;  // species sharing the Goldreich-Julian excess of this sign
      for (const SpeciesParams& o : sp) same_sign += (o.charge > 0) == (q > 0) && o.charge != 0;
      const auto& b = kept_b();
      const double r_star = p_.setup().grid.lo[0], r_open = p_.r_open(time());
      each([&](std::size_t n, double r, double th) {
        const double w = 0.5 * (1.0 - std::tanh((r - r_open) / (0.15 * r_open)));
        const double pairs = 100.0 * (r_star / r) * (r_star / r) *
                             (1.0 + 10.0 * (1.0 - w) * sech2(std::cos(th) / Magnetosphere::kSheet));
        const double bz = b[0][n] * std::cos(th) - b[1][n] * std::sin(th);
        const double rho = -2.0 * p_.omega() * bz;
        double excess = 0.0;
        if (q != 0 && (rho > 0) == (q > 0)) excess = std::fabs(rho) / (std::fabs(q) * same_sign);
        out[0][n] = pairs / static_cast<double>(sp.size()) + excess;
      });
    })[0];
  }

  const Array& velocity(int, int c) override {
    return kept("V", 3, [&](std::vector<Array>& out) {
      const auto& e = kept_e();
      const auto& b = kept_b();
      cross_into(e, b, 1.0, out);
      for (std::size_t n = 0; n < out[0].size(); ++n) {
        double sum = 0;
        for (int a = 0; a < 3; ++a) sum += e[a][n] * e[a][n] + b[a][n] * b[a][n];
        for (Array& v : out) v[n] = sum > 0 ? v[n] / sum : 0.0;
      }
    })[static_cast<std::size_t>(c - 1)];
  }

  double temperature(int) const override { return Magnetosphere::kTemperature; }

  const Array* field(VectorField f, int c) override {
    const std::size_t a = static_cast<std::size_t>(c - 1);
    switch (f) {
      case VectorField::B: return &kept_b()[a];
      case VectorField::E: return &kept_e()[a];
      case VectorField::J:
        return &kept("J", 3, [&](std::vector<Array>& out) {
          each([&](std::size_t n, double r, double th) {
            const Magnetosphere::Flux q = p_.flux(r, th, time());
            const double s = std::sin(th), co = std::cos(th);
            const Current cur = current(q, th);
            out[0][n] = cur.i_t / (r * r * s);
            out[1][n] = -cur.i_r / (r * s);
            const double grad_shafranov = q.psi_rr + (q.psi_tt - co / s * q.psi_t) / (r * r);
            out[2][n] = -grad_shafranov / (r * s);
          });
        })[a];
    }
    return nullptr;
  }

 private:
  struct Current {
    double i, i_r, i_t;  // the poloidal current function I and its r, theta derivatives
  };

  Current current(const Magnetosphere::Flux& q, double th) const {
    const double d = Magnetosphere::kSheet, om = p_.omega();
    const double psi_c = p_.mu() / p_.r_open(time()), width = 0.05 * psi_c;
    const double t = std::tanh(std::cos(th) / d), t_th = -sech2(std::cos(th) / d) * std::sin(th) / d;
    const double f = -om * q.psi * (2.0 - q.psi / psi_c), f_psi = -om * (2.0 - 2.0 * q.psi / psi_c);
    const double u = (q.psi - psi_c) / width;
    const double sw = 0.5 * (1.0 - std::tanh(u)), sw_psi = -0.5 * sech2(u) / width;
    const double g = f * sw, g_psi = f_psi * sw + f * sw_psi;
    return {t * g, t * g_psi * q.psi_r, t_th * g + t * g_psi * q.psi_t};
  }

  // Calls f(n, r, theta) for every cell (axisymmetric: phi plays no part).
  template <class F>
  void each(F&& f) const {
    each_cell([&](std::size_t n, double r, double th, double) { f(n, r, th); });
  }

  const std::vector<Array>& kept_b() {
    return kept("B", 3, [&](std::vector<Array>& out) {
      each([&](std::size_t n, double r, double th) {
        const Magnetosphere::Flux q = p_.flux(r, th, time());
        const double s = std::sin(th);
        out[0][n] = q.psi_t / (r * r * s);
        out[1][n] = -q.psi_r / (r * s);
        out[2][n] = current(q, th).i / (r * s);
      });
    });
  }

  // Corotation: E = -(Omega x r) x B = Omega r sin(theta) (B_theta, -B_r, 0).
  const std::vector<Array>& kept_e() {
    return kept("E", 3, [&](std::vector<Array>& out) {
      const auto& b = kept_b();
      each([&](std::size_t n, double r, double th) {
        const double v = p_.omega() * r * std::sin(th);
        out[0][n] = v * b[1][n];
        out[1][n] = -v * b[0][n];
      });
    });
  }

  const Magnetosphere& p_;
};

}  // namespace

Magnetosphere::Magnetosphere(const ProblemSetup& setup) : setup_(setup) {
  r_star_ = setup.grid.lo[0];
  r_max_ = setup.grid.hi[0];
  mu_ = r_star_ * r_star_ * r_star_;
  omega_ = 1.0 / (r_star_ + 0.3 * (r_max_ - r_star_));
  r_open0_ = 0.9 * r_max_;
}

double Magnetosphere::r_open(double t) const {
  const double r_lc = 1.0 / omega_;
  return r_lc + (r_open0_ - r_lc) * std::exp(-t * omega_);
}

Magnetosphere::Flux Magnetosphere::flux(double r, double theta, double t) const {
  const double s = std::sin(theta), c = std::cos(theta), d = kSheet;
  const double ro = r_open(t), width = 0.15 * ro, psi_c = mu_ / ro;
  // dipole
  const double pd = mu_ * s * s / r, pd_r = -mu_ * s * s / (r * r), pd_rr = 2.0 * mu_ * s * s / (r * r * r);
  const double pd_t = 2.0 * mu_ * s * c / r, pd_tt = 2.0 * mu_ * (c * c - s * s) / r;
  // split monopole, smoothed across the equator: |cos| ~ F(cos) = Delta ln cosh(cos / Delta),
  // scaled by F(1) so that no flux crosses the axis (psi = 0 at both poles)
  const double x = c / d, f1 = d * std::log(std::cosh(1.0 / d)), scale = psi_c / f1;
  const double pm = psi_c - scale * d * std::log(std::cosh(x));
  const double pm_t = scale * std::tanh(x) * s;
  const double pm_tt = scale * (c * std::tanh(x) - s * s * sech2(x) / d);
  // blend w(r): dipole inside r_open, monopole outside
  const double u = (r - ro) / width;
  const double w = 0.5 * (1.0 - std::tanh(u)), w_r = -0.5 * sech2(u) / width;
  const double w_rr = sech2(u) * std::tanh(u) / (width * width);
  Flux f;
  f.psi = w * pd + (1.0 - w) * pm;
  f.psi_r = w_r * (pd - pm) + w * pd_r;
  f.psi_rr = w_rr * (pd - pm) + 2.0 * w_r * pd_r + w * pd_rr;
  f.psi_t = w * pd_t + (1.0 - w) * pm_t;
  f.psi_tt = w * pd_tt + (1.0 - w) * pm_tt;
  return f;
}

std::unique_ptr<BlockFields> Magnetosphere::on(Cells cells, double time) const {
  return std::make_unique<MagnetosphereFields>(*this, std::move(cells), time);
}

}  // namespace helio::demo
