#include "sim_side/fieldlines/flux_function.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim_side/fieldlines/cosine_transform.hpp"

namespace helio {
namespace {

// Catmull-Rom weights of nodes c - 1 .. c + 2 at fraction f of [c, c + 1].
std::array<double, 4> catmull_rom(double f) {
  const double f2 = f * f, f3 = f2 * f;
  return {0.5 * (-f3 + 2.0 * f2 - f), 0.5 * (3.0 * f3 - 5.0 * f2 + 2.0), 0.5 * (-3.0 * f3 + 4.0 * f2 + f),
          0.5 * (f3 - f2)};
}

}  // namespace

double FluxFunction::sample(double c0, double c1) const {
  const NodeWeight w0 = node_weight(grid, 0, c0), w1 = node_weight(grid, 1, c1);
  const std::array<double, 4> a = catmull_rom(w0.f), b = catmull_rom(w1.f);
  const auto clamped = [](std::int64_t c, std::int64_t n) { return std::clamp<std::int64_t>(c, 0, n - 1); };
  double v = 0.0;
  for (int m = 0; m < 4; ++m) {
    const std::int64_t j = clamped(w1.c0 - 1 + m, grid.n[1]);
    double row = 0.0;
    for (int l = 0; l < 4; ++l) row += a[static_cast<std::size_t>(l)] * at(clamped(w0.c0 - 1 + l, grid.n[0]), j);
    v += b[static_cast<std::size_t>(m)] * row;
  }
  return v;
}

FluxFunction flux_function(const CoarseField& field, const MetricGeometry& g, int levels) {
  FluxFunction f;
  f.grid = field.grid;
  f.levels = std::max(0, levels);
  const std::int64_t n0 = f.grid.n[0], n1 = f.grid.n[1];
  const std::size_t count = static_cast<std::size_t>(n0 * n1);
  // Physical node positions (a minkowski axis is affine in the code coordinate).
  std::vector<double> x(static_cast<std::size_t>(n0)), y(static_cast<std::size_t>(n1));
  for (std::int64_t i = 0; i < n0; ++i) x[i] = physical_from_code(g, 0, f.grid.node(0, i));
  for (std::int64_t j = 0; j < n1; ++j) y[j] = physical_from_code(g, 1, f.grid.node(1, j));

  // The edges' weights make the sum a quadrature of the area integral of |grad psi - G|^2:
  // an x-edge stands for a dy-wide strip, so its squared difference of psi weighs dy / dx
  // (and a y-edge dx / dy). Without them anisotropic cells turn part of a divergence error
  // into psi at the boundary. The nominal coarse spacing keeps the weights constant per axis
  // (the solve stays separable); a short last cell only changes its target.
  const double wx = (g.hi[1] - g.lo[1]) / g.cells[1] / ((g.hi[0] - g.lo[0]) / g.cells[0]);
  const double wy = 1.0 / wx;

  // Right-hand side D^T W g: each edge adds its weighted target difference to its upper node
  // and takes it from its lower one. Non-finite field values were left out of the coarse field.
  std::vector<double> rhs(count, 0.0);
  auto node = [&](std::int64_t i, std::int64_t j) { return static_cast<std::size_t>(i + n0 * j); };
  for (std::int64_t j = 0; j < n1; ++j)
    for (std::int64_t i = 0; i + 1 < n0; ++i) {
      const double by = 0.5 * (field.at(i, j, 0)[1] + field.at(i + 1, j, 0)[1]);
      const double gx = -by * (x[i + 1] - x[i]) * wx;
      rhs[node(i + 1, j)] += gx;
      rhs[node(i, j)] -= gx;
    }
  for (std::int64_t j = 0; j + 1 < n1; ++j)
    for (std::int64_t i = 0; i < n0; ++i) {
      const double bx = 0.5 * (field.at(i, j, 0)[0] + field.at(i, j + 1, 0)[0]);
      const double gy = bx * (y[j + 1] - y[j]) * wy;
      rhs[node(i, j + 1)] += gy;
      rhs[node(i, j)] -= gy;
    }

  // Solve L psi = rhs in the DCT basis: L's eigenvalues are
  // wx (2 - 2 cos(pi k / n0)) + wy (2 - 2 cos(pi l / n1)); the constant mode (0, 0) is set to zero.
  const CosineTransform t0(static_cast<int>(n0)), t1(static_cast<int>(n1));
  for (std::int64_t j = 0; j < n1; ++j) t0.forward(rhs.data() + node(0, j), 1);
  for (std::int64_t i = 0; i < n0; ++i) t1.forward(rhs.data() + i, static_cast<int>(n0));
  for (std::int64_t l = 0; l < n1; ++l)
    for (std::int64_t k = 0; k < n0; ++k) {
      const double lambda = wx * (2.0 - 2.0 * std::cos(std::numbers::pi * k / n0)) + wy * (2.0 - 2.0 * std::cos(std::numbers::pi * l / n1));
      rhs[node(k, l)] = lambda > 0.0 ? rhs[node(k, l)] / lambda : 0.0;
    }
  for (std::int64_t i = 0; i < n0; ++i) t1.inverse(rhs.data() + i, static_cast<int>(n0));
  for (std::int64_t j = 0; j < n1; ++j) t0.inverse(rhs.data() + node(0, j), 1);
  f.psi = std::move(rhs);

  f.min = f.max = f.psi.empty() ? 0.0 : f.psi[0];
  for (double v : f.psi) {
    f.min = std::min(f.min, v);
    f.max = std::max(f.max, v);
  }
  // A range at rounding level (a field that is zero, or uniform along one axis only in
  // noise) has no contours worth drawing.
  double scale = 0.0;
  for (double v : f.psi) scale = std::max(scale, std::abs(v));
  if (!(f.max - f.min > 1e-12 * scale) || !std::isfinite(f.max - f.min)) f.levels = 0;
  return f;
}

}  // namespace helio
