// The 2D flux function against the analytic one: the Fadeev island chain, its divergence-free
// form and the same field with a known divergence error added, where a path integral drifts
// and the least-squares psi must not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/fieldlines/flux_function.hpp"
#include "tests/vector_source.hpp"

namespace helio::test {
namespace {


// Fadeev equilibrium: psi = ln(cosh(k y) + eps cos(k x)), B = (d psi/dy, -d psi/dx).
struct Fadeev {
  double k = 1.0, eps = 0.5;
  double psi(double x, double y) const { return std::log(std::cosh(k * y) + eps * std::cos(k * x)); }
  Vec3 b(double x, double y) const {
    const double d = std::cosh(k * y) + eps * std::cos(k * x);
    return {k * std::sinh(k * y) / d, k * eps * std::sin(k * x) / d, 0.0};
  }
};

// A gradient added to B: div B = laplacian(phi) != 0. phi vanishes on the boundary, so the
// added (-d phi/dy, d phi/dx) is orthogonal to every gradient and the least-squares psi of the
// sum is the Fadeev psi again.
struct DivergenceError {
  double amp = 0.4, x0 = 0, x1 = 4 * std::numbers::pi, y0 = -3, y1 = 3;
  Vec3 grad(double x, double y) const {
    const double ax = std::numbers::pi / (x1 - x0), ay = std::numbers::pi / (y1 - y0);
    return {amp * ax * std::cos(ax * (x - x0)) * std::sin(ay * (y - y0)),
            amp * ay * std::sin(ax * (x - x0)) * std::cos(ay * (y - y0)), 0.0};
  }
};

MetricGeometry fadeev_grid() { return make_grid(Metric::minkowski, {128, 96}, {{0.0, 4 * std::numbers::pi}, {-3.0, 3.0}}); }

std::shared_ptr<const CoarseField> coarse_of(AnalyticVectorSource& src, int bin) {
  const CellBox all = whole(src.grid);
  const CoarseBuild b = build_coarse_field(src, VectorField::B, src.grid, bin, std::span<const CellBox>(&all, 1),
                                           MPI_COMM_NULL);
  EXPECT_TRUE(b.field) << b.error;
  return b.field;
}

// Largest |psi - psi_exact - c| over the nodes, c the mean offset, in level spacings.
double psi_error(const std::vector<double>& psi, const CoarseGrid& cg, const MetricGeometry& g, const Fadeev& f,
                 double spacing) {
  double mean = 0.0;
  const std::size_t n = psi.size();
  std::vector<double> exact(n);
  for (std::int64_t j = 0; j < cg.n[1]; ++j)
    for (std::int64_t i = 0; i < cg.n[0]; ++i) {
      const std::size_t at = static_cast<std::size_t>(i + cg.n[0] * j);
      exact[at] = f.psi(physical_from_code(g, 0, cg.node(0, i)), physical_from_code(g, 1, cg.node(1, j)));
      mean += psi[at] - exact[at];
    }
  mean /= static_cast<double>(n);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(psi[i] - exact[i] - mean));
  return worst / spacing;
}

// The naive alternative: psi integrated along x on the first row, then up each column.
std::vector<double> path_integral(const CoarseField& c, const MetricGeometry& g) {
  const CoarseGrid& cg = c.grid;
  std::vector<double> psi(static_cast<std::size_t>(cg.n[0] * cg.n[1]), 0.0);
  auto x = [&](std::int64_t i) { return physical_from_code(g, 0, cg.node(0, i)); };
  auto y = [&](std::int64_t j) { return physical_from_code(g, 1, cg.node(1, j)); };
  for (std::int64_t i = 1; i < cg.n[0]; ++i)
    psi[i] = psi[i - 1] - 0.5 * (c.at(i - 1, 0, 0)[1] + c.at(i, 0, 0)[1]) * (x(i) - x(i - 1));
  for (std::int64_t j = 1; j < cg.n[1]; ++j)
    for (std::int64_t i = 0; i < cg.n[0]; ++i)
      psi[i + cg.n[0] * j] =
          psi[i + cg.n[0] * (j - 1)] + 0.5 * (c.at(i, j - 1, 0)[0] + c.at(i, j, 0)[0]) * (y(j) - y(j - 1));
  return psi;
}

TEST(FluxFunction, FadeevPsiMatchesTheAnalyticOne) {
  const Fadeev f;
  const MetricGeometry g = fadeev_grid();
  AnalyticVectorSource src(g, [&](const Vec3& p) { return f.b(p[0], p[1]); });
  for (int bin : {1, 2, 4}) {
    const auto c = coarse_of(src, bin);
    const FluxFunction psi = flux_function(*c, g, 16);
    ASSERT_EQ(psi.levels, 16);
    const double err = psi_error(psi.psi, c->grid, g, f, psi.spacing());
    std::printf("[flux function] Fadeev eps 0.5, 128x96, bin %d: max |psi - psi_exact| = %.4f level spacings\n", bin,
                err);
    // What is left is the smoothing of the coarse average (second order in the coarse cell).
    EXPECT_LT(err, 0.01 * bin * bin) << bin;
    // psi is continuous and the levels span its range.
    EXPECT_GT(psi.max - psi.min, 0.0);
    EXPECT_NEAR(psi.level(0), psi.min + 0.5 * psi.spacing(), 1e-12);
  }
}

TEST(FluxFunction, StableUnderAKnownDivergenceError) {
  const Fadeev f;
  const DivergenceError e;
  const MetricGeometry g = fadeev_grid();
  AnalyticVectorSource clean(g, [&](const Vec3& p) { return f.b(p[0], p[1]); });
  AnalyticVectorSource dirty(g, [&](const Vec3& p) { return f.b(p[0], p[1]) + e.grad(p[0], p[1]); });
  const int bin = 2;
  const auto cc = coarse_of(clean, bin), cd = coarse_of(dirty, bin);
  const FluxFunction ref = flux_function(*cc, g, 16);
  const FluxFunction ls = flux_function(*cd, g, 16);
  const double spacing = ref.spacing();
  const double err_ls = psi_error(ls.psi, cd->grid, g, f, spacing);
  const double err_path = psi_error(path_integral(*cd, g), cd->grid, g, f, spacing);
  const double err_path_clean = psi_error(path_integral(*cc, g), cc->grid, g, f, spacing);
  // How large the error is: |div B| against |B| / (domain size).
  std::printf("[flux function] Fadeev + grad(phi) (|div B| up to %.2f): least squares %.4f level spacings, "
              "x-then-y path integral %.4f (on the clean field %.4f)\n",
              e.amp * (std::pow(std::numbers::pi / (4 * std::numbers::pi), 2) + std::pow(std::numbers::pi / 6.0, 2)), err_ls, err_path, err_path_clean);
  EXPECT_LT(err_ls, 0.05);
  EXPECT_GT(err_path, 0.5);      // the test field does break a path integral
  EXPECT_LT(err_path_clean, 0.05);  // which was fine without the divergence
}

TEST(FluxFunction, ZeroFieldHasNoContours) {
  const MetricGeometry g = fadeev_grid();
  AnalyticVectorSource src(g, [](const Vec3&) { return Vec3{0.0, 0.0, 0.0}; });
  const auto c = coarse_of(src, 4);
  const FluxFunction psi = flux_function(*c, g, 16);
  EXPECT_EQ(psi.levels, 0);
  for (double v : psi.psi) EXPECT_EQ(v, 0.0);
}

TEST(FluxFunction, UniformFieldGivesEvenlySpacedStraightContours) {
  // B = (0, -1): psi = x, so the levels are equally spaced vertical lines.
  const MetricGeometry g = make_grid(Metric::minkowski, {60, 40}, {{0.0, 3.0}, {0.0, 2.0}});
  AnalyticVectorSource src(g, [](const Vec3&) { return Vec3{0.0, -1.0, 0.0}; });
  const auto c = coarse_of(src, 4);
  const FluxFunction psi = flux_function(*c, g, 10);
  double worst = 0.0;
  for (std::int64_t j = 0; j < c->grid.n[1]; ++j)
    for (std::int64_t i = 0; i < c->grid.n[0]; ++i)
      worst = std::max(worst, std::abs(psi.at(i, j) - psi.at(0, 0) -
                                       (physical_from_code(g, 0, c->grid.node(0, i)) - physical_from_code(g, 0, c->grid.node(0, 0)))));
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace helio::test
