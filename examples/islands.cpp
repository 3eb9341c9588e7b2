#include "examples/islands.hpp"

#include <cmath>
#include <numbers>

namespace helio::demo {
namespace {

constexpr double kEpsStart = 0.1;
constexpr double kEpsEnd = 0.7;
constexpr double kSheetDrift = 0.3;  // the current carriers' speed, sets B0

class IslandsFields final : public BlockFields {
 public:
  IslandsFields(const Islands& p, Cells cells, double t) : BlockFields(std::move(cells), t), p_(p) {
    eps_ = p.epsilon(t);
    rate_ = p.epsilon_rate(t);
  }

  const Array& density(int) override {
    // Every species holds the same share.
    return kept("n", 1, [&](std::vector<Array>& out) {
      const double share = 1.0 / static_cast<double>(p_.setup().species.size());
      each([&](std::size_t n, const Point& q) { out[0][n] = share * (sheet(q) + Islands::kBackground); });
    })[0];
  }

  const Array& velocity(int s, int c) override {
    return kept(key("v", s), 3, [&](std::vector<Array>& out) {
      double q2 = 0.0;  // sum_s q_s^2 / n_species: per unit of total density
      for (const SpeciesParams& sp : p_.setup().species) q2 += sp.charge * sp.charge;
      q2 /= static_cast<double>(p_.setup().species.size());
      const double qs = p_.setup().species[static_cast<std::size_t>(s)].charge;
      each([&](std::size_t n, const Point& q) {
        const double ns = sheet(q), total = ns + Islands::kBackground;
        out[0][n] = Islands::kDrift * ns / total;
        out[2][n] = q2 > 0 ? qs * current(q) / (q2 * total) : 0.0;
      });
      cap_speed(out, 0.95);
    })[static_cast<std::size_t>(c - 1)];
  }

  double temperature(int) const override { return Islands::kTemperature; }

  const Array* field(VectorField f, int c) override {
    const std::size_t a = static_cast<std::size_t>(c - 1);
    const double k = p_.k(), b0 = p_.b0();
    switch (f) {
      case VectorField::B:
        return &kept("B", 3, [&](std::vector<Array>& out) {
          each([&](std::size_t n, const Point& q) {
            out[0][n] = b0 * k * std::sinh(q.ky) / q.d;
            out[1][n] = b0 * k * eps_ * std::sin(q.kx) / q.d;
          });
        })[a];
      case VectorField::J:
        return &kept("J", 3, [&](std::vector<Array>& out) {
          each([&](std::size_t n, const Point& q) { out[2][n] = current(q); });
        })[a];
      case VectorField::E:
        return &kept("E", 3, [&](std::vector<Array>& out) {
          each([&](std::size_t n, const Point& q) {
            out[2][n] = -b0 * (rate_ * std::cos(q.kx) + eps_ * k * Islands::kDrift * std::sin(q.kx)) / q.d;
          });
        })[a];
    }
    return nullptr;
  }

 private:
  struct Point {
    double kx, ky, d;  // k x', k y', cosh(k y') + eps cos(k x')
  };

  // Calls f(n, point) for every cell (z plays no part).
  template <class F>
  void each(F&& f) const {
    const double k = p_.k(), shift = p_.x_mid() + Islands::kDrift * time();
    each_cell([&](std::size_t n, double x, double y, double) {
      Point q;
      q.kx = k * (x - shift);
      q.ky = k * (y - p_.y_mid());
      q.d = std::cosh(q.ky) + eps_ * std::cos(q.kx);
      f(n, q);
    });
  }

  double sheet(const Point& q) const { return (1.0 - eps_ * eps_) / (q.d * q.d); }
  double current(const Point& q) const { return -p_.b0() * p_.k() * p_.k() * sheet(q); }

  const Islands& p_;
  double eps_ = 0.0, rate_ = 0.0;
};

}  // namespace

Islands::Islands(const ProblemSetup& setup) : setup_(setup) {
  const MetricGeometry& g = setup.grid;
  const double lx = g.hi[0] - g.lo[0];
  k_ = 4.0 * std::numbers::pi / lx;
  b0_ = kSheetDrift / (k_ * k_);
  tau_ = 0.5 * lx;
  x_mid_ = 0.5 * (g.lo[0] + g.hi[0]);
  y_mid_ = 0.5 * (g.lo[1] + g.hi[1]);
}

double Islands::epsilon(double t) const { return kEpsStart + (kEpsEnd - kEpsStart) * (1.0 - std::exp(-t / tau_)); }

double Islands::epsilon_rate(double t) const { return (kEpsEnd - kEpsStart) * std::exp(-t / tau_) / tau_; }

double Islands::flux(double x, double y, double t) const {
  return b0_ * std::log(std::cosh(k_ * (y - y_mid_)) + epsilon(t) * std::cos(k_ * (x - x_mid_ - kDrift * t)));
}

std::unique_ptr<BlockFields> Islands::on(Cells cells, double time) const {
  return std::make_unique<IslandsFields>(*this, std::move(cells), time);
}

}  // namespace helio::demo
