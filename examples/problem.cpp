#include "examples/problem.hpp"

#include <cmath>

#include "examples/accretion.hpp"
#include "examples/islands.hpp"
#include "examples/magnetosphere.hpp"
#include "examples/turbulence.hpp"

namespace helio::demo {

Cells cell_centres(const MetricGeometry& g, const CellBox& box) {
  Cells c;
  c.box = box;
  for (int a = 0; a < 3; ++a) {
    if (a >= g.dim) {
      c.x[a] = {0.0};
      continue;
    }
    c.x[a].resize(static_cast<std::size_t>(box.n[a]));
    for (std::int64_t i = 0; i < box.n[a]; ++i)
      c.x[a][static_cast<std::size_t>(i)] = physical_from_code(g, a, static_cast<double>(box.lo[a] + i) + 0.5);
  }
  return c;
}

const std::vector<Array>& BlockFields::kept(const std::string& key, std::size_t n,
                                            const std::function<void(std::vector<Array>&)>& fill) {
  auto it = kept_.find(key);
  if (it != kept_.end()) return it->second;
  std::vector<Array> arrays(n);
  for (Array& a : arrays) {
    if (spare_ && !spare_->empty()) {
      a = std::move(spare_->back());
      spare_->pop_back();
    }
    a.assign(cells_.size(), 0.0);
  }
  fill(arrays);
  return kept_.emplace(key, std::move(arrays)).first->second;
}

void BlockFields::release() {
  if (spare_)
    for (auto& [key, arrays] : kept_)
      for (Array& a : arrays) spare_->push_back(std::move(a));
  kept_.clear();
}

void cross_into(const std::vector<Array>& a, const std::vector<Array>& b, double scale, std::vector<Array>& out) {
  for (std::size_t i = 0; i < out[0].size(); ++i) {
    out[0][i] = scale * (a[1][i] * b[2][i] - a[2][i] * b[1][i]);
    out[1][i] = scale * (a[2][i] * b[0][i] - a[0][i] * b[2][i]);
    out[2][i] = scale * (a[0][i] * b[1][i] - a[1][i] * b[0][i]);
  }
}

void cap_speed(std::vector<Array>& v, double vmax) {
  for (std::size_t i = 0; i < v[0].size(); ++i) {
    const double s = std::sqrt(v[0][i] * v[0][i] + v[1][i] * v[1][i] + v[2][i] * v[2][i]);
    if (s > vmax)
      for (Array& c : v) c[i] *= vmax / s;
  }
}

std::unique_ptr<Problem> make_problem(ProblemKind kind, const ProblemSetup& setup) {
  switch (kind) {
    case ProblemKind::turbulence: return std::make_unique<Turbulence>(setup);
    case ProblemKind::islands: return std::make_unique<Islands>(setup);
    case ProblemKind::magnetosphere: return std::make_unique<Magnetosphere>(setup);
    case ProblemKind::accretion: return std::make_unique<Accretion>(setup);
  }
  return nullptr;
}

}  // namespace helio::demo
