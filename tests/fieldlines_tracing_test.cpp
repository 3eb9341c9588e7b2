// Traced field lines against analytic ones, through the whole chain a frame uses: an analytic
// field handed over cell by cell by a FieldSource, the coarse replicated field, the tracer.
//  - a dipole on 2D spherical and qspherical grids: lines stay on r = L sin^2(theta);
//  - a uniform and a helical 3D field: straight lines and helices;
//  - the coarse average on a log-radius grid is the volume average.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/fieldlines/line_fields.hpp"
#include "sim_side/geometry/spatial_metric.hpp"
#include "tests/vector_source.hpp"

namespace helio::test {
namespace {


std::shared_ptr<const CoarseField> coarse(AnalyticVectorSource& src, int bin) {
  const CellBox all = whole(src.grid);
  const CoarseBuild b = build_coarse_field(src, VectorField::B, src.grid, bin, std::span<const CellBox>(&all, 1),
                                           MPI_COMM_NULL);
  EXPECT_TRUE(b.field) << b.error;
  return b.field;
}

Vec3 dipole(const Vec3& p) {
  const double r = p[0], th = p[1];
  return {2.0 * std::cos(th) / (r * r * r), std::sin(th) / (r * r * r), 0.0};
}

// Max over a set of dipole lines (seeded on the equator at r = L) of the relative deviation
// of L = r / sin^2(theta) along each line.
double dipole_deviation(const MetricGeometry& g, int bin, double step_frac, int* points) {
  AnalyticVectorSource src(g, dipole);
  const auto field = coarse(src, bin);
  const MeridionalLineField lf(*field, g, step_frac);
  TraceLimits lim;
  lim.null_level = 1e-7 * field->max_magnitude;
  double worst = 0.0;
  *points = 0;
  for (double L : {1.5, 2.0, 3.0, 4.5, 6.0, 8.0}) {
    const FieldLine l = trace_line(lf, {L, 0.0, 0.0}, lim);
    EXPECT_GT(l.points.size(), 4u);
    EXPECT_EQ(l.stop_forward, LineStop::boundary);   // both ends on the inner sphere
    EXPECT_EQ(l.stop_backward, LineStop::boundary);
    for (const Vec3& p : l.points) {
      const double r = std::hypot(p[0], p[1]), s = p[0] / r;
      worst = std::max(worst, std::abs(r / (s * s) - L) / L);
    }
    EXPECT_NEAR(std::hypot(l.points.front()[0], l.points.front()[1]), g.lo[0], 1e-6);
    *points += static_cast<int>(l.points.size());
  }
  return worst;
}

void dipole_table(const MetricGeometry& g, const char* name, double bound_default) {
  std::printf("[fieldlines dipole] %s %gx%g, r in [%g, %g]: max relative deviation of L along the lines\n", name,
              g.cells[0], g.cells[1], g.lo[0], g.hi[0]);
  std::printf("  bin  step_frac=0.25   0.5        1.0\n");
  double prev_bin = 0.0;
  for (int bin : {1, 2, 4, 8}) {
    std::printf("  %-3d", bin);
    double row[3];
    int k = 0;
    for (double sf : {0.25, 0.5, 1.0}) {
      int points = 0;
      row[k++] = dipole_deviation(g, bin, sf, &points);
      std::printf("  %.2e (%4d)", row[k - 1], points);
    }
    std::printf("\n");
    if (bin == 4) {
      EXPECT_LT(row[1], bound_default) << name << ": the default bin 4, step_frac 0.5";
    }
    if (bin == 1) {
      EXPECT_LT(row[0], bound_default / 20) << name;
    }
    // What the deviation measures is the coarsening (it grows with bin; the step matters
    // less), and it stays of the order of the coarse cell: it never runs away.
    EXPECT_LT(row[1], 0.01 * bin) << name << " bin " << bin;
    EXPECT_GT(row[1], prev_bin) << name << " bin " << bin;
    prev_bin = row[1];
  }
}

TEST(FieldLinesTracing, DipoleStaysOnItsLinesOnASphericalGrid) {
  const MetricGeometry g = make_grid(Metric::spherical, {128, 128}, {{1.0, 20.0}, {0.0, std::numbers::pi}});
  dipole_table(g, "spherical", 0.02);
}

TEST(FieldLinesTracing, DipoleStaysOnItsLinesOnAQuasiSphericalGrid) {
  // Log radius and theta squeezed towards the equator: coarse cells follow the code grid.
  const MetricGeometry g = make_grid(Metric::qspherical, {128, 128}, {{1.0, 20.0}, {0.0, std::numbers::pi}}, 0.0, 0.4);
  dipole_table(g, "qspherical h=0.4", 0.02);
}

TEST(FieldLinesTracing, OrthonormalComponentsFromAKerrSchildSource) {
  // A GR source holds contravariant components and hands over orthonormal ones
  // (spatial_metric.hpp). Take B^r = 1 / sqrt(h_rr), B^theta = c / sqrt(h_thth): the
  // orthonormal field is (1, c), so the drawn line obeys r dtheta/dr = c, the logarithmic
  // spiral theta = theta0 + c ln(r / r0). Feeding B^theta unscaled would bend it by sqrt(h_thth).
  const double a = 0.6, c = 0.3;
  const MetricGeometry g = make_grid(Metric::kerr_schild, {128, 128}, {{1.5, 12.0}, {0.0, std::numbers::pi}}, 0.0, 0.0, a);
  AnalyticVectorSource src(g, [&](const Vec3& p) {
    const SpatialMetric h = spatial_metric(g, p);
    const Vec3 contra{1.0 / std::sqrt(h.rr - h.rph * h.rph / h.phph), c / std::sqrt(h.thth), 0.0};
    return orthonormal_from_contravariant(h, contra);
  });
  const auto field = coarse(src, 4);
  const MeridionalLineField lf(*field, g, 0.5);
  const double r0 = 3.0, th0 = 1.2;
  const FieldLine l = trace_line(lf, {r0 * std::sin(th0), r0 * std::cos(th0), 0.0}, {});
  double worst = 0.0;
  for (const Vec3& p : l.points) {
    const double r = std::hypot(p[0], p[1]), th = std::atan2(p[0], p[1]);
    worst = std::max(worst, std::abs(th - (th0 + c * std::log(r / r0))));
  }
  std::printf("[fieldlines kerr-schild] spiral theta0 + c ln(r/r0), a = %.1f: max |dtheta| %.2e rad over %zu points\n", a,
              worst, l.points.size());
  EXPECT_GT(l.points.size(), 50u);
  EXPECT_LT(worst, 2e-3);
}

struct HelixResult {
  double radius = 0.0, pitch = 0.0;
  std::size_t points = 0;
};

// B = (-y, x, c): helices about the z axis, R constant and z - z0 = c (phi - phi0).
HelixResult helix(int bin, double step_frac) {
  const double c = 0.2;
  const MetricGeometry g = make_grid(Metric::minkowski, {64, 64, 64}, {{-1, 1}, {-1, 1}, {-1, 1}});
  AnalyticVectorSource src(g, [&](const Vec3& p) { return Vec3{-p[1], p[0], c}; });
  const auto field = coarse(src, bin);
  const CartesianLineField lf(*field, g, step_frac);
  HelixResult out;
  for (double R : {0.25, 0.6}) {
    const double z0 = -0.3;
    const FieldLine l = trace_line(lf, {R, 0.0, z0}, {});
    EXPECT_EQ(l.stop_forward, LineStop::boundary);
    // phi unwrapped along the line; z - c phi must keep its value at the seed.
    std::vector<double> phi(l.points.size());
    std::size_t seed = 0;
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const double a = std::atan2(l.points[i][1], l.points[i][0]);
      phi[i] = i == 0 ? a : phi[i - 1] + std::remainder(a - std::atan2(l.points[i - 1][1], l.points[i - 1][0]), 2 * std::numbers::pi);
      if (l.points[i] == Vec3{R, 0.0, z0}) seed = i;
    }
    const double k = z0 - c * phi[seed];
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const Vec3& p = l.points[i];
      out.radius = std::max(out.radius, std::abs(std::hypot(p[0], p[1]) - R));
      out.pitch = std::max(out.pitch, std::abs(p[2] - c * phi[i] - k));
    }
    out.points += l.points.size();
  }
  return out;
}

TEST(FieldLinesTracing, HelicalFieldTracesHelices) {
  // The field is linear, so the coarse average and trilinear interpolation are exact: what
  // remains is RK4's error (fourth order in the step).
  std::printf("[fieldlines helix] B = (-y, x, 0.2) on 64^3: max |R - R0| and |z - z0 - c phi|\n");
  for (int bin : {2, 4, 8})
    for (double sf : {0.25, 0.5, 1.0}) {
      const HelixResult h = helix(bin, sf);
      std::printf("  bin %d step_frac %.2f: radius %.2e, pitch %.2e (%zu points)\n", bin, sf, h.radius, h.pitch,
                  h.points);
      // Even a step as long as the helix radius (bin 8, step_frac 1) stays within 1% of it.
      EXPECT_LT(h.radius, 5e-3) << bin << " " << sf;
      EXPECT_LT(h.pitch, 5e-3) << bin << " " << sf;
      if (bin == 4 && sf == 0.5) {
        EXPECT_LT(h.radius, 1e-4);
        EXPECT_LT(h.pitch, 1e-4);
      }
    }
}

TEST(FieldLinesTracing, UniformFieldTracesStraightLines) {
  const MetricGeometry g = make_grid(Metric::minkowski, {40, 32, 24}, {{0, 5}, {0, 4}, {-1, 2}});
  const Vec3 b{1.0, 0.5, -0.25};
  AnalyticVectorSource src(g, [&](const Vec3&) { return b; });
  const auto field = coarse(src, 4);
  const CartesianLineField lf(*field, g, 0.5);
  const Vec3 u = normalized(b);
  double worst = 0.0;
  for (const Vec3& seed : {Vec3{2.5, 2.0, 0.5}, Vec3{0.3, 3.7, 1.9}}) {
    const FieldLine l = trace_line(lf, seed, {});
    EXPECT_EQ(l.stop_forward, LineStop::boundary);
    EXPECT_EQ(l.stop_backward, LineStop::boundary);
    for (const Vec3& p : l.points) {
      const Vec3 d = p - seed;
      worst = std::max(worst, norm(d - dot(d, u) * u));
    }
  }
  std::printf("[fieldlines uniform] max distance from the straight line: %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(CoarseField, VolumeAverageOnALogRadiusGrid) {
  // B_r = r on a qspherical grid: the coarse value of a cell is the r^2-weighted mean of r
  // over the cell's physical radial range, (3/4)(r2^4 - r1^4) / (r2^3 - r1^3), not the value
  // at the cell's middle radius (the midpoint rule per fine cell leaves O(h^2)).
  const MetricGeometry g = make_grid(Metric::qspherical, {96, 48}, {{1.0, 50.0}, {0.0, std::numbers::pi}}, 0.0, 0.3);
  AnalyticVectorSource src(g, [](const Vec3& p) { return Vec3{p[0], 0.0, 0.0}; });
  const int bin = 8;
  const auto f = coarse(src, bin);
  ASSERT_TRUE(f);
  double worst = 0.0, worst_mid = 0.0;
  for (std::int64_t i = 0; i < f->grid.n[0]; ++i) {
    const double r1 = physical_from_code(g, 0, static_cast<double>(i * bin));
    const double r2 = physical_from_code(g, 0, static_cast<double>(std::min<std::int64_t>((i + 1) * bin, 96)));
    const double want = 0.75 * (std::pow(r2, 4) - std::pow(r1, 4)) / (std::pow(r2, 3) - std::pow(r1, 3));
    const double mid = physical_from_code(g, 0, f->grid.node(0, i));
    const double got = f->at(i, 3, 0)[0];
    worst = std::max(worst, std::abs(got - want) / want);
    worst_mid = std::max(worst_mid, std::abs(mid - want) / want);
  }
  std::printf("[coarse field] qspherical bin 8: volume average within %.2e (the node's own r is off by %.2e)\n", worst,
              worst_mid);
  EXPECT_LT(worst, 2e-3);
  EXPECT_GT(worst_mid, 10 * worst);  // the test can tell a plain mean from the volume mean
}

TEST(CoarseField, StrengthFromTheSameFetchesAsTheCoarseField) {
  const MetricGeometry g = make_grid(Metric::spherical, {40, 30}, {{1.0, 5.0}, {0.0, std::numbers::pi}});
  AnalyticVectorSource src(g, [](const Vec3& p) { return Vec3{p[0], std::cos(p[1]), 7.0}; });
  const std::vector<CellBox> boxes = split_even(whole(g), {2, 2, 1});
  std::vector<ScalarBlock> strength;
  const CoarseBuild b = build_coarse_field(src, VectorField::B, g, 4, boxes, MPI_COMM_NULL, &strength);
  ASSERT_TRUE(b.field);
  EXPECT_EQ(src.component_calls, 3 * 4);
  ASSERT_EQ(strength.size(), boxes.size());
  for (const ScalarBlock& blk : strength)
    for (std::int64_t j = 0; j < blk.box.n[1]; ++j)
      for (std::int64_t i = 0; i < blk.box.n[0]; ++i) {
        const Vec3 p = physical_from_code(g, Vec3{blk.box.lo[0] + i + 0.5, blk.box.lo[1] + j + 0.5, 0.0});
        // The in-plane (poloidal) part only: B_phi = 7 is not in it.
        EXPECT_NEAR(blk.at({blk.box.lo[0] + i, blk.box.lo[1] + j, 0}), std::hypot(p[0], std::cos(p[1])), 1e-5);
      }
}

TEST(CoarseField, MemoryPerRankFor512Cubed) {
  for (int bin : {4, 8}) {
    const CoarseFieldMemory m = coarse_field_memory({512, 512, 512}, 3, bin);
    std::printf("[coarse field] 512^3 at bin %d: %lld coarse cells, reduction %.1f MiB (transient), field %.1f MiB, "
                "peak %.1f MiB per rank\n",
                bin, static_cast<long long>(m.coarse_cells), m.reduction_bytes / 1048576.0, m.field_bytes / 1048576.0,
                m.peak_bytes() / 1048576.0);
    const std::int64_t n = (512 / bin) * (512 / bin) * (512 / bin);
    EXPECT_EQ(m.coarse_cells, n);
    EXPECT_EQ(m.field_bytes, 12 * n);
    EXPECT_EQ(m.reduction_bytes, 32 * n + 16);
  }
}

}  // namespace
}  // namespace helio::test
