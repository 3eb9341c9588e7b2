// The analytic problems' physics, checked against independent references: finite
// differences of the fields the problems return (div B, curl B = J, Faraday's law), closed-form
// values (a dipole, a split monopole, the Fadeev densities, the Kerr-Schild lapse), and the
// properties every rank relies on (the same value for a cell whatever block it is asked in).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "examples/accretion.hpp"
#include "examples/fluid_moments.hpp"
#include "examples/islands.hpp"
#include "examples/magnetosphere.hpp"
#include "examples/problem.hpp"
#include "examples/turbulence.hpp"

namespace helio::demo {
namespace {


MetricGeometry geometry(std::vector<std::int64_t> res, std::vector<std::array<double, 2>> extent, Metric m = Metric::minkowski,
                        double a = 0.0) {
  GridConfig g;
  g.resolution = std::move(res);
  g.extent = std::move(extent);
  g.metric = m;
  g.ks_a = a;
  const MetricBuild mb = make_metric_geometry(g);
  EXPECT_FALSE(mb.error) << mb.error->message;
  return mb.geometry;
}

ProblemSetup setup(const MetricGeometry& g, double front_speed = 0.0) {
  ProblemSetup s;
  s.grid = g;
  s.species = {{1.0, -1.0}, {1.0, 1.0}};
  s.seed = 11;
  s.front_speed = front_speed;
  return s;
}

// Cells at arbitrary coordinates: a regular lattice starting at `lo` with spacing `h`.
Cells lattice(std::array<double, 3> lo, double h, std::array<std::size_t, 3> n) {
  Cells c;
  for (int a = 0; a < 3; ++a)
    for (std::size_t i = 0; i < n[a]; ++i) c.x[a].push_back(lo[a] + h * static_cast<double>(i));
  return c;
}

// Cells at the given coordinates along each axis.
Cells points(std::vector<double> x1, std::vector<double> x2, std::vector<double> x3 = {0.0}) {
  Cells c;
  c.x = {std::move(x1), std::move(x2), std::move(x3)};
  return c;
}

std::array<const Array*, 3> vec(BlockFields& f, VectorField v) {
  return {f.field(v, 1), f.field(v, 2), f.field(v, 3)};
}

double max_abs(const Array& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::fabs(v));
  return m;
}

// --- turbulence -------------------------------------------------------------------------

class TurbulenceTest : public ::testing::Test {
 protected:
  MetricGeometry g = geometry({64, 64, 64}, {{0.0, 10.0}, {0.0, 10.0}, {0.0, 10.0}});
  Turbulence p{setup(g)};
  // 40^3 points at spacing h = L / 256: k_max h = 2 pi 4 / 256 ~ 0.1.
  double h = 10.0 / 256.0;
  Cells cells = lattice({1.3, 2.1, 4.7}, h, {40, 40, 40});
};

TEST_F(TurbulenceTest, MagneticFieldIsDivergenceFree) {
  auto f = p.on(cells, 1.7);
  const auto b = vec(*f, VectorField::B);
  double b_max = 0, div_max = 0, d11_max = 0;
  for (int c = 0; c < 3; ++c) b_max = std::max(b_max, max_abs(*b[static_cast<std::size_t>(c)]));
  for (std::size_t k = 1; k + 1 < 40; ++k)
    for (std::size_t j = 1; j + 1 < 40; ++j)
      for (std::size_t i = 1; i + 1 < 40; ++i) {
        const double d11 = ((*b[0])[cells.index(i + 1, j, k)] - (*b[0])[cells.index(i - 1, j, k)]) / (2 * h);
        const double d22 = ((*b[1])[cells.index(i, j + 1, k)] - (*b[1])[cells.index(i, j - 1, k)]) / (2 * h);
        const double d33 = ((*b[2])[cells.index(i, j, k + 1)] - (*b[2])[cells.index(i, j, k - 1)]) / (2 * h);
        div_max = std::max(div_max, std::fabs(d11 + d22 + d33));
        d11_max = std::max(d11_max, std::fabs(d11));
      }
  // In units of |B| / dx. The sum of the three terms must cancel far below the size of one of
  // them (a longitudinal part in B would leave a residue of that size); central differences
  // themselves leave a relative ~ (k h)^2 / 6 of a term.
  const double div = div_max * h / b_max, single = d11_max * h / b_max;
  std::printf("[turbulence] max |div B| dx / max|B| = %.2e (one term: %.2e)\n", div, single);
  EXPECT_LT(div, 2e-5);
  EXPECT_GT(single, 1e-3);
}

TEST_F(TurbulenceTest, CurrentIsTheCurlOfB) {
  auto f = p.on(cells, 0.4);
  const auto b = vec(*f, VectorField::B);
  const auto j = vec(*f, VectorField::J);
  const auto d = [&](int comp, int axis, std::size_t x, std::size_t y, std::size_t z) {
    std::array<std::size_t, 3> lo{x, y, z}, hi{x, y, z};
    lo[static_cast<std::size_t>(axis)] -= 1;
    hi[static_cast<std::size_t>(axis)] += 1;
    const Array& a = *b[static_cast<std::size_t>(comp)];
    return (a[cells.index(hi[0], hi[1], hi[2])] - a[cells.index(lo[0], lo[1], lo[2])]) / (2 * h);
  };
  double j_max = 0, err = 0;
  for (int c = 0; c < 3; ++c) j_max = std::max(j_max, max_abs(*j[static_cast<std::size_t>(c)]));
  for (std::size_t z = 1; z + 1 < 40; z += 3)
    for (std::size_t y = 1; y + 1 < 40; y += 3)
      for (std::size_t x = 1; x + 1 < 40; x += 3) {
        const std::size_t n = cells.index(x, y, z);
        const double curl[3] = {d(2, 1, x, y, z) - d(1, 2, x, y, z), d(0, 2, x, y, z) - d(2, 0, x, y, z),
                                d(1, 0, x, y, z) - d(0, 1, x, y, z)};
        for (int c = 0; c < 3; ++c) err = std::max(err, std::fabs(curl[c] - (*j[static_cast<std::size_t>(c)])[n]));
      }
  std::printf("[turbulence] max |curl B - J| / max|J| = %.2e\n", err / j_max);
  EXPECT_LT(err / j_max, 5e-3);  // (k h)^2 / 6 ~ 2e-3 for the finest modes
}

TEST_F(TurbulenceTest, ElectricFieldIsIdealAndSpeedsAreSubluminal) {
  auto f = p.on(lattice({0.0, 0.0, 0.0}, 10.0 / 24, {24, 24, 24}), 3.0);
  const auto e = vec(*f, VectorField::E);
  const auto b = vec(*f, VectorField::B);
  double worst = 0, fastest = 0;
  for (int s = 0; s < 2; ++s) {
    // Each species moves with the bulk flow plus a drift along B, so E = -v_s x B for both.
    const Array& v1 = f->velocity(s, 1);
    const Array& v2 = f->velocity(s, 2);
    const Array& v3 = f->velocity(s, 3);
    for (std::size_t n = 0; n < v1.size(); ++n) {
      const double vb[3] = {v2[n] * (*b[2])[n] - v3[n] * (*b[1])[n], v3[n] * (*b[0])[n] - v1[n] * (*b[2])[n],
                            v1[n] * (*b[1])[n] - v2[n] * (*b[0])[n]};
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs((*e[static_cast<std::size_t>(c)])[n] + vb[c]));
      fastest = std::max(fastest, std::sqrt(v1[n] * v1[n] + v2[n] * v2[n] + v3[n] * v3[n]));
    }
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(fastest, 1.0);
  EXPECT_GT(fastest, 0.1);  // the flow is there
}

TEST_F(TurbulenceTest, EveryBlockSeesTheSameField) {
  // What rank-independence needs: a cell's value does not depend on the block it is asked in.
  const CellBox whole{{0, 0, 0}, {64, 64, 64}};
  const CellBox part{{40, 8, 21}, {9, 17, 5}};
  auto fw = p.on(cell_centres(g, whole), 2.5);
  auto fp = p.on(cell_centres(g, part), 2.5);
  const Cells& cw = fw->cells();
  const Cells& cp = fp->cells();
  double worst = 0;
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t j = 0; j < 17; ++j)
      for (std::size_t i = 0; i < 9; ++i) {
        const std::size_t np = cp.index(i, j, k), nw = cw.index(i + 40, j + 8, k + 21);
        worst = std::max(worst, std::fabs((*fp->field(VectorField::B, 2))[np] - (*fw->field(VectorField::B, 2))[nw]));
        worst = std::max(worst, std::fabs(fp->density(1)[np] - fw->density(1)[nw]));
      }
  EXPECT_LT(worst, 1e-12);
}

TEST_F(TurbulenceTest, DensitiesArePositiveAndNearOneInTotal) {
  auto f = p.on(cell_centres(g, CellBox{{0, 0, 0}, {64, 64, 64}}), 0.0);
  double sum = 0, lo = 1e9;
  for (std::size_t n = 0; n < f->cells().size(); ++n) {
    const double total = f->density(0)[n] + f->density(1)[n];
    sum += total;
    lo = std::min(lo, total);
  }
  const double mean = sum / static_cast<double>(f->cells().size());
  EXPECT_GT(lo, 0.0);
  EXPECT_NEAR(mean, 1.0, 0.15);  // each species n0 exp(d), d of rms 0.3
  EXPECT_NE(f->density(0)[123], f->density(1)[123]);  // the species differ
}

TEST(Turbulence, FrontCompressesBehindItAndLeavesTheRestAlone) {
  const MetricGeometry g = geometry({128, 32}, {{0.0, 20.0}, {0.0, 5.0}});
  const Turbulence with(setup(g, 0.5)), without(setup(g));
  const double t = 20.0;  // the front is at x = 10
  const Cells c = lattice({1.0, 2.0, 0.0}, 1.0, {19, 1, 1});
  auto a = with.on(c, t), b = without.on(c, t);
  for (std::size_t i = 0; i < 19; ++i) {
    const double x = c.x[0][i], ratio = a->density(0)[i] / b->density(0)[i];
    if (x < 8.0) {
      EXPECT_NEAR(ratio, Turbulence::kCompression, 1e-6) << x;
    } else if (x > 12.0) {
      EXPECT_NEAR(ratio, 1.0, 1e-6) << x;
    }
  }
  // The downstream flow: front_speed (1 - 1/3) along +x behind the front.
  EXPECT_NEAR(a->velocity(0, 1)[0] - b->velocity(0, 1)[0], 0.5 * (1.0 - 1.0 / 3.0), 0.1);
}

// --- islands ----------------------------------------------------------------------------

class IslandsTest : public ::testing::Test {
 protected:
  MetricGeometry g = geometry({256, 256}, {{-20.0, 20.0}, {-20.0, 20.0}});
  Islands p{setup(g)};
  double t = 13.0;
};

TEST_F(IslandsTest, FieldIsTheFluxFunctionsGradientTurned) {
  const Cells c = lattice({-19.0, -7.0, 0.0}, 0.77, {50, 19, 1});
  auto f = p.on(c, t);
  const double e = 1e-5;
  double worst = 0, scale = 0;
  for (std::size_t j = 0; j < c.x[1].size(); ++j)
    for (std::size_t i = 0; i < c.x[0].size(); ++i) {
      const double x = c.x[0][i], y = c.x[1][j];
      const double dpsi_dy = (p.flux(x, y + e, t) - p.flux(x, y - e, t)) / (2 * e);
      const double dpsi_dx = (p.flux(x + e, y, t) - p.flux(x - e, y, t)) / (2 * e);
      const std::size_t n = c.index(i, j, 0);
      worst = std::max({worst, std::fabs((*f->field(VectorField::B, 1))[n] - dpsi_dy),
                        std::fabs((*f->field(VectorField::B, 2))[n] + dpsi_dx)});
      scale = std::max(scale, std::hypot(dpsi_dx, dpsi_dy));
    }
  EXPECT_LT(worst / scale, 1e-7);
  EXPECT_EQ(max_abs(*f->field(VectorField::B, 3)), 0.0);
}

TEST_F(IslandsTest, CurrentIsMinusTheLaplacianAndFaradayHolds) {
  const Cells c = lattice({-13.0, -4.0, 0.0}, 1.3, {20, 7, 1});
  auto f = p.on(c, t);
  auto later = p.on(c, t + 1e-3), earlier = p.on(c, t - 1e-3);
  const double e = 1e-3;
  double j_err = 0, j_max = 0, faraday = 0, e_max = 0;
  for (std::size_t j = 0; j < c.x[1].size(); ++j)
    for (std::size_t i = 0; i < c.x[0].size(); ++i) {
      const double x = c.x[0][i], y = c.x[1][j];
      const double lap = (p.flux(x + e, y, t) + p.flux(x - e, y, t) + p.flux(x, y + e, t) + p.flux(x, y - e, t) -
                          4 * p.flux(x, y, t)) / (e * e);
      const std::size_t n = c.index(i, j, 0);
      const double jz = (*f->field(VectorField::J, 3))[n];
      j_err = std::max(j_err, std::fabs(jz + lap));
      j_max = std::max(j_max, std::fabs(jz));
      // dB/dt = -curl E with E = Ez z: dBx/dt = -dEz/dy. E_z = -dpsi/dt directly:
      const double dpsi_dt = (p.flux(x, y, t + 1e-4) - p.flux(x, y, t - 1e-4)) / 2e-4;
      const double ez = (*f->field(VectorField::E, 3))[n];
      faraday = std::max(faraday, std::fabs(ez + dpsi_dt));
      e_max = std::max(e_max, std::fabs(ez));
    }
  EXPECT_LT(j_err / j_max, 1e-4);
  EXPECT_LT(faraday / e_max, 1e-6);
  EXPECT_GT(e_max, 0.0);
}

TEST_F(IslandsTest, DensityPeaksInTheIslandsAndSpeciesCarryTheCurrent) {
  const double eps = p.epsilon(t);
  const double x_x = p.x_mid() + Islands::kDrift * t;  // an X point: cos(k x') = 1
  const double x_o = x_x + std::numbers::pi / p.k();                 // an O point: cos(k x') = -1
  const Cells c = points({x_x, x_o}, {p.y_mid()});
  auto f = p.on(c, t);
  const double n_o = f->density(0)[1] + f->density(1)[1], n_x = f->density(0)[0] + f->density(1)[0];
  // Fadeev: n_sheet = (1 - eps^2) / (cosh + eps cos)^2 = (1 + eps) / (1 - eps) at O, (1 - eps) / (1 + eps) at X.
  EXPECT_NEAR(n_o, (1 + eps) / (1 - eps) + Islands::kBackground, 1e-9);
  EXPECT_NEAR(n_x, (1 - eps) / (1 + eps) + Islands::kBackground, 1e-9);
  EXPECT_GT(eps, p.epsilon(0.0));  // the islands grow
  for (std::size_t n = 0; n < 2; ++n) {
    const double carried = -f->density(0)[n] * f->velocity(0, 3)[n] + f->density(1)[n] * f->velocity(1, 3)[n];
    EXPECT_NEAR(carried, (*f->field(VectorField::J, 3))[n], 1e-12);
  }
}

// --- magnetosphere ----------------------------------------------------------------------

TEST(Magnetosphere, InsideIsTheDipole) {
  // r_* = 1, so mu = 1; r_open starts at 0.9 r_max = 900, far outside the points checked.
  const MetricGeometry g = geometry({64, 64}, {{1.0, 1000.0}}, Metric::spherical);
  const Magnetosphere p(setup(g));
  const Cells c = points({1.5, 3.0, 7.0, 20.0}, {0.2, 0.9, 1.4, 2.5, 3.0});
  auto f = p.on(c, 0.0);
  for (std::size_t j = 0; j < c.x[1].size(); ++j)
    for (std::size_t i = 0; i < c.x[0].size(); ++i) {
      const double r = c.x[0][i], th = c.x[1][j];
      const std::size_t n = c.index(i, j, 0);
      // The monopole's share 1 - w(r) is below 2e-5 here (r / r_open < 0.03).
      EXPECT_NEAR((*f->field(VectorField::B, 1))[n], 2 * std::cos(th) / (r * r * r), 1e-4 / (r * r * r));
      EXPECT_NEAR((*f->field(VectorField::B, 2))[n], std::sin(th) / (r * r * r), 1e-4 / (r * r * r));
    }
}

TEST(Magnetosphere, OutsideIsASplitMonopole) {
  const MetricGeometry g = geometry({64, 64}, {{1.0, 50.0}}, Metric::spherical);
  const Magnetosphere p(setup(g));
  const double t = 200.0;  // r_open has settled near the light cylinder (15.7)
  const Cells c = points({30.0, 40.0}, {std::numbers::pi / 4, 3 * std::numbers::pi / 4});
  auto f = p.on(c, t);
  const Array& br = *f->field(VectorField::B, 1);
  // B_r ~ 1 / r^2 with no B_theta, opposite in the two hemispheres.
  EXPECT_NEAR(br[c.index(1, 0, 0)] / br[c.index(0, 0, 0)], (30.0 * 30.0) / (40.0 * 40.0), 1e-6);
  EXPECT_NEAR(br[c.index(0, 1, 0)], -br[c.index(0, 0, 0)], 1e-12);
  EXPECT_LT(std::fabs((*f->field(VectorField::B, 2))[0]), 1e-4 * std::fabs(br[0]));
  // The open flux through a hemisphere, 2 pi int B_r r^2 sin(theta) dtheta, is the dipole's
  // flux through the equator beyond r_open: 2 pi mu / r_open (mu = 1).
  std::vector<double> th;  // midpoints: the field, like a grid's cell centres, avoids the axis
  const std::size_t n = 4000;
  for (std::size_t i = 0; i < n; ++i) th.push_back(0.5 * std::numbers::pi * (static_cast<double>(i) + 0.5) / n);
  auto ring = p.on(points({40.0}, th), t);
  double flux = 0;
  for (std::size_t i = 0; i < n; ++i) flux += (*ring->field(VectorField::B, 1))[i] * 1600.0 * std::sin(th[i]);
  flux *= 2 * std::numbers::pi * (0.5 * std::numbers::pi / n);
  EXPECT_NEAR(flux, 2 * std::numbers::pi / p.r_open(t), 1e-4 * flux);
  EXPECT_NEAR(p.r_open(t), 1.0 / p.omega(), 1e-3);
}

// Spherical-coordinate finite differences of B around (r, theta), step e (axisymmetric).
struct SphericalDiff {
  const Problem& p;
  double t, e;
  std::array<double, 3> b(double r, double th) const {
    auto f = p.on(points({r}, {th}), t);
    return {(*f->field(VectorField::B, 1))[0], (*f->field(VectorField::B, 2))[0], (*f->field(VectorField::B, 3))[0]};
  }
  double div(double r, double th) const {
    const auto rp = b(r + e, th), rm = b(r - e, th), tp = b(r, th + e), tm = b(r, th - e);
    return ((r + e) * (r + e) * rp[0] - (r - e) * (r - e) * rm[0]) / (2 * e * r * r) +
           (std::sin(th + e) * tp[1] - std::sin(th - e) * tm[1]) / (2 * e * r * std::sin(th));
  }
  std::array<double, 3> curl(double r, double th) const {
    const auto rp = b(r + e, th), rm = b(r - e, th), tp = b(r, th + e), tm = b(r, th - e);
    const double s = std::sin(th);
    return {(std::sin(th + e) * tp[2] - std::sin(th - e) * tm[2]) / (2 * e * r * s),
            -((r + e) * rp[2] - (r - e) * rm[2]) / (2 * e * r),
            (((r + e) * rp[1] - (r - e) * rm[1]) / (2 * e) - (tp[0] - tm[0]) / (2 * e)) / r};
  }
};

TEST(Magnetosphere, DivergenceFreeAndJIsTheCurlOfB) {
  const MetricGeometry g = geometry({64, 64}, {{1.0, 20.0}}, Metric::spherical);
  const Magnetosphere p(setup(g));
  const double t = 5.0, ro = p.r_open(t);
  const SphericalDiff d{p, t, 1e-5};
  double worst_div = 0, worst_j = 0, j_scale = 0;
  // Points across the dipole, the transition at r_open and the monopole, in and off the sheet.
  for (double r : {2.0, 0.8 * ro, ro, 1.2 * ro, 18.0})
    for (double th : {0.3, 1.2, std::numbers::pi / 2 - 0.05, std::numbers::pi / 2 + 0.02, 2.6}) {
      const auto bb = d.b(r, th);
      worst_div = std::max(worst_div, std::fabs(d.div(r, th)) * d.e / std::hypot(bb[0], bb[1]));
      auto f = p.on(points({r}, {th}), t);
      const auto curl = d.curl(r, th);
      for (int k = 0; k < 3; ++k) {
        const double j = (*f->field(VectorField::J, k + 1))[0];
        worst_j = std::max(worst_j, std::fabs(curl[static_cast<std::size_t>(k)] - j));
        j_scale = std::max(j_scale, std::fabs(j));
      }
    }
  std::printf("[magnetosphere] max |div B| dr / |B| = %.2e, max |curl B - J| / max|J| = %.2e\n", worst_div,
              worst_j / j_scale);
  EXPECT_LT(worst_div, 1e-8);
  EXPECT_LT(worst_j / j_scale, 1e-4);
  EXPECT_GT(j_scale, 0.0);
}

TEST(Magnetosphere, CorotationFieldAndGoldreichJulianCharge) {
  const MetricGeometry g = geometry({32, 32}, {{1.0, 20.0}}, Metric::spherical);
  const ProblemSetup s = setup(g);
  const Magnetosphere p(s);
  auto f = p.on(cell_centres(g, CellBox{{0, 0, 0}, {32, 32, 1}}), 3.0);
  const auto e = vec(*f, VectorField::E);
  const auto b = vec(*f, VectorField::B);
  FieldRequest charge;
  charge.quantity = Quantity::Charge;
  Array q;
  ASSERT_TRUE(fluid_moment(charge, *f, s.species, Engine::srpic, q));
  for (std::size_t n = 0; n < q.size(); ++n) {
    double eb = 0;
    for (int c = 0; c < 3; ++c) eb += (*e[static_cast<std::size_t>(c)])[n] * (*b[static_cast<std::size_t>(c)])[n];
    ASSERT_NEAR(eb, 0.0, 1e-12);  // ideal: E . B = 0
    const double th = f->cells().x[1][n / 32];
    const double bz = (*b[0])[n] * std::cos(th) - (*b[1])[n] * std::sin(th);
    ASSERT_NEAR(q[n], -2 * p.omega() * bz, 1e-9 * std::max(1.0, std::fabs(q[n])));
  }
}

// --- accretion --------------------------------------------------------------------------

TEST(Accretion, TorusLapseAndIdealDisplacement) {
  const MetricGeometry g = geometry({64, 64}, {{1.2, 30.0}}, Metric::kerr_schild, 0.9);
  const ProblemSetup s = setup(g);
  const Accretion p(s);
  EXPECT_NEAR(p.r_hole(), 1.0 + std::sqrt(1.0 - 0.81), 1e-12);
  const double rc = p.torus_centre(0.0);
  const Cells c = points({2.0, rc}, {std::numbers::pi / 2, std::numbers::pi / 3});
  auto f = p.on(c, 0.0);
  // Lapse 1 / sqrt(1 + 2 r / (r^2 + a^2 cos^2)): at r = 2 on the equator, 1 / sqrt(2).
  EXPECT_NEAR((*f->lapse())[c.index(0, 0, 0)], 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR((*f->lapse())[c.index(0, 1, 0)], 1.0 / std::sqrt(1.0 + 4.0 / (4.0 + 0.81 * 0.25)), 1e-12);
  // The torus peak (50) on the equator at r_c, split between the species, over the atmosphere.
  const std::size_t peak = c.index(1, 0, 0);
  EXPECT_NEAR(f->density(0)[peak] + f->density(1)[peak], 50.0 + 4.0 * p.r_hole() / rc, 1e-9);
  // D = -V x B everywhere; speeds below c; J is not defined.
  auto block = p.on(cell_centres(g, CellBox{{0, 0, 0}, {64, 64, 1}}), 7.0);
  const auto d = vec(*block, VectorField::E);
  const auto b = vec(*block, VectorField::B);
  const Array &v1 = block->velocity(0, 1), &v2 = block->velocity(0, 2), &v3 = block->velocity(0, 3);
  double worst = 0, fastest = 0;
  for (std::size_t n = 0; n < v1.size(); ++n) {
    const double vb[3] = {v2[n] * (*b[2])[n] - v3[n] * (*b[1])[n], v3[n] * (*b[0])[n] - v1[n] * (*b[2])[n],
                          v1[n] * (*b[1])[n] - v2[n] * (*b[0])[n]};
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs((*d[static_cast<std::size_t>(k)])[n] + vb[k]));
    fastest = std::max(fastest, std::sqrt(v1[n] * v1[n] + v2[n] * v2[n] + v3[n] * v3[n]));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(fastest, 1.0);
  EXPECT_EQ(block->field(VectorField::J, 1), nullptr);
}

TEST(Accretion, PoloidalFieldIsDivergenceFree) {
  const MetricGeometry g = geometry({64, 64}, {{1.2, 30.0}}, Metric::kerr_schild, 0.9);
  const Accretion p(setup(g));
  const double t = 9.0;
  const SphericalDiff d{p, t, 1e-5};
  for (double r : {1.5, 4.0, 12.0})
    for (double th : {0.4, 1.5, 2.7}) {
      const auto here = d.b(r, th);
      EXPECT_LT(std::fabs(d.div(r, th)) * d.e / std::hypot(here[0], here[1]), 1e-8) << r << " " << th;
    }
  EXPECT_GT(p.growth(t), p.growth(0.0));  // the flux piles up
}

}  // namespace
}  // namespace helio::demo
