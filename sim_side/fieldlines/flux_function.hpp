#pragma once
// The 2D Cartesian flux function psi, whose iso-contours are the in-plane field lines:
// B_x = d psi / dy, B_y = -d psi / dx, i.e. grad psi = (-B_y, B_x).
//
// psi lives on the nodes of the coarse, replicated field (coarse_field.hpp), so every rank
// computes the same psi in one local pass and the contour levels are global.
//
// Formulation. Integrating grad psi along a path depends on the path wherever div B != 0
// (the curl of (-B_y, B_x) is div B), so a path integral drifts with the divergence error it
// crosses. Instead psi is the least-squares fit of its differences along every grid edge to
// the field there:
//   minimize  sum over edges w_ab (psi_b - psi_a - g_ab)^2,
//   g_ab = (-B_y, B_x) at the edge midpoint (mean of its two nodes) . (x_b - x_a),
// with w = dy/dx on x-edges and dx/dy on y-edges (a quadrature of the area integral of
// |grad psi - (-B_y, B_x)|^2), whose normal equations are the weighted Neumann graph
// Laplacian L psi = D^T W g. That is the Poisson
// solve for the curl-free (gradient) part of (-B_y, B_x): the divergence part drops out
// instead of accumulating, and for a divergence-free field psi is exact up to a constant.
// L is separable and diagonalised by the DCT-II along each axis, so the solve is direct and
// O(N log N) (cosine_transform.hpp); the mean of psi is set to zero.
//
// Levels: `levels` values evenly spaced over psi's range [min, max] on the whole grid,
// level k = min + (k + 1/2) (max - min) / levels, so adjacent contours carry equal flux and
// their on-screen density follows |B|.
#include <vector>

#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/geometry/metric.hpp"

namespace helio {

struct FluxFunction {
  CoarseGrid grid;          // node layout (the coarse field's)
  std::vector<double> psi;  // one per node, x fastest
  double min = 0.0, max = 0.0;
  int levels = 0;
  double spacing() const { return levels > 0 ? (max - min) / levels : 0.0; }
  double level(int k) const { return min + (k + 0.5) * spacing(); }
  double at(std::int64_t i, std::int64_t j) const { return psi[static_cast<std::size_t>(i + grid.n[0] * j)]; }
  // Bicubic (Catmull-Rom) between nodes at code point (c0, c1), clamped at the outer nodes:
  // its gradient is continuous across the evenly spaced node lines (all but the last, shorter
  // interval's), so the contours bend smoothly where a bilinear psi would kink at every node
  // line (and their width, d psi / |grad psi|, would jump there).
  double sample(double c0, double c1) const;
};

// psi of the coarse field (components 1, 2 = B_x, B_y) on a 2D minkowski grid.
FluxFunction flux_function(const CoarseField& field, const MetricGeometry& grid, int levels);

}  // namespace helio
