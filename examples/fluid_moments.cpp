#include "examples/fluid_moments.hpp"

#include <cmath>

namespace helio::demo {
bool fluid_moment(const FieldRequest& r, BlockFields& f, const std::vector<SpeciesParams>& species, Engine engine,
                  Array& out) {
  if (!r.is_moment() || r.quantity == Quantity::Vmag) return false;
  std::vector<int> list;  // 0-based
  if (r.species.empty()) {
    for (std::size_t s = 0; s < species.size(); ++s)
      if (species[s].mass > 0) list.push_back(static_cast<int>(s));
  } else {
    for (int id : r.species) {
      if (id < 1 || id > static_cast<int>(species.size())) return false;
      list.push_back(id - 1);
    }
  }
  const std::size_t n = f.cells().size();
  out.assign(n, 0.0);

  switch (r.quantity) {
    case Quantity::N:
    case Quantity::Nppc:
    case Quantity::Rho:
    case Quantity::Charge:
      for (int s : list) {
        const SpeciesParams& sp = species[static_cast<std::size_t>(s)];
        const double scale = r.quantity == Quantity::Rho ? sp.mass
                             : r.quantity == Quantity::Charge ? sp.charge
                             : r.quantity == Quantity::Nppc ? kParticlesPerCell
                                                            : 1.0;
        const Array& dens = f.density(s);
        for (std::size_t i = 0; i < n; ++i) out[i] += scale * dens[i];
      }
      return true;
    case Quantity::V: {
      const int c = r.index[0];
      if (c < 0 || c > 3 || (c == 0 && engine != Engine::grpic)) return false;
      bool all_massless = true;
      for (int s : list) all_massless = all_massless && !(species[static_cast<std::size_t>(s)].mass > 0);
      std::vector<Array> v(3, Array(n, 0.0));
      Array weight(n, 0.0);
      for (int s : list) {
        const double m = all_massless ? 1.0 : species[static_cast<std::size_t>(s)].mass;
        const Array& dens = f.density(s);
        for (int a = 0; a < 3; ++a) {
          const Array& vs = f.velocity(s, a + 1);
          for (std::size_t i = 0; i < n; ++i) v[static_cast<std::size_t>(a)][i] += m * dens[i] * vs[i];
        }
        for (std::size_t i = 0; i < n; ++i) weight[i] += m * dens[i];
      }
      const Array* alpha = engine == Engine::grpic && c == 0 ? f.lapse() : nullptr;
      for (std::size_t i = 0; i < n; ++i) {
        if (!(weight[i] > 0)) continue;
        double v2 = 0;
        for (int a = 0; a < 3; ++a) v2 += std::pow(v[static_cast<std::size_t>(a)][i] / weight[i], 2);
        const double gamma = 1.0 / std::sqrt(1.0 - v2);
        if (engine != Engine::grpic)
          out[i] = v[static_cast<std::size_t>(c - 1)][i] / weight[i];
        else if (c == 0)
          out[i] = gamma / (alpha ? (*alpha)[i] : 1.0);
        else
          out[i] = gamma * v[static_cast<std::size_t>(c - 1)][i] / weight[i];
      }
      return true;
    }
    case Quantity::T: {
      const int mu = r.index[0], nu = r.index[1];
      if (mu < 0 || mu > 3 || nu < 0 || nu > 3) return false;
      for (int s : list) {
        const SpeciesParams& sp = species[static_cast<std::size_t>(s)];
        if (!(sp.mass > 0)) continue;
        const double theta = f.temperature(s);
        const Array& dens = f.density(s);
        const Array* vmu = mu > 0 ? &f.velocity(s, mu) : nullptr;
        const Array* vnu = nu > 0 ? &f.velocity(s, nu) : nullptr;
        const Array& v1 = f.velocity(s, 1);
        const Array& v2 = f.velocity(s, 2);
        const Array& v3 = f.velocity(s, 3);
        for (std::size_t i = 0; i < n; ++i) {
          const double gamma = 1.0 / std::sqrt(1.0 - (v1[i] * v1[i] + v2[i] * v2[i] + v3[i] * v3[i]));
          const double proper = dens[i] / gamma;
          const double p = sp.mass * proper * theta;
          const double w = sp.mass * proper + 2.5 * p;
          const double a = vmu ? (*vmu)[i] : 1.0, b = vnu ? (*vnu)[i] : 1.0;
          const double eta = mu != nu ? 0.0 : mu == 0 ? -1.0 : 1.0;
          out[i] += w * gamma * gamma * a * b + p * eta;
        }
      }
      return true;
    }
    default: return false;
  }
}

}  // namespace helio::demo
