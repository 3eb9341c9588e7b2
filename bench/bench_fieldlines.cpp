// bench-fieldlines: what [render.fieldlines] bin and step_frac buy, measured on a dipole
// whose lines are known exactly (r = L sin^2 theta at fixed azimuth).
//
//   bench-fieldlines [--quick] [--csv PATH]
//
// Two cases, each traced the way a frame traces them (a seed lattice over the domain, the
// frame's limits, trace_lines with its occupancy skipping), through the whole chain: an
// analytic source handed over cell by cell, the coarse replicated field, the tracer.
//   meridional  2D qspherical (log r) grid, r in [1, 20], the meridional half-plane;
//   cartesian   3D box x in [1, 9], y, z in [-4, 4] beside a dipole at the origin (so no
//               singularity inside), lines leaving through the faces.
// For every bin in {1, 2, 4, 8, 16} x step_frac in {0.1, 0.25, 0.5, 1} one CSV row:
//   case,cells,bin,step_frac,lines,points,steps_stops,build_ms,trace_ms,dev_max,dev_median,
//   dev_px_max,dev_px_median,coarse_cells,coarse_bytes,peak_bytes
// deviation: the distance of the drawn polyline (its points and the middles of its segments)
// from the analytic line through its seed (first order: |r - L sin^2 theta| sin theta /
// sqrt(1 + 3 cos^2 theta) in the meridional plane, with the azimuthal drift added in 3D),
// relative to r (dev_*) and in pixels of a 512-pixel frame of the whole domain (dev_px_*);
// max and median over all lines. trace_ms: best of 3 traces; build_ms: the coarse field from the analytic
// source (evaluating the dipole per fine cell costs more than a simulation's copy);
// coarse_bytes / peak_bytes: coarse_field_memory (what every rank holds / peaks at).
// A last block of rows (case "memory") gives the replicated grid for larger 3D grids.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/fieldlines/fieldline_geometry.hpp"
#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/fieldlines/line_fields.hpp"
#include "tests/vector_source.hpp"

namespace {

using namespace helio;
using Clock = std::chrono::steady_clock;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Distance of a point from the dipole line through the seed (world units, first order in the
// offset). (rho, z) are the point's cylindrical coordinates about the dipole axis, L and phi0
// the seed's line.
double deviation(double rho, double z, double phi, double L, double phi0) {
  const double r = std::hypot(rho, z);
  const double s = rho / r, c = z / r;
  const double meridional = std::abs(r - L * s * s) * s / std::sqrt(1.0 + 3.0 * c * c);
  const double azimuthal = rho * std::abs(std::remainder(phi - phi0, 2.0 * std::numbers::pi));
  return std::hypot(meridional, azimuthal);
}

struct Case {
  std::string name;
  MetricGeometry grid;
  std::array<std::int64_t, 3> cells{1, 1, 1};
  std::function<Vec3(const Vec3&)> field;
  Vec3 seed_lo, seed_hi;
  double seed_spacing = 1.0;
  double max_length = 1.0;  // per direction, world units (3 box diagonals, as the frame)
  double pixel = 1.0;       // world size of a pixel of a 512-pixel frame of the whole domain
};

Case meridional_case(std::int64_t n) {
  Case c;
  c.name = "meridional";
  c.grid = test::make_grid(Metric::qspherical, {n, n}, {{1.0, 20.0}, {0.0, std::numbers::pi}});
  c.cells = {n, n, 1};
  c.field = [](const Vec3& p) {
    const double r = p[0], th = p[1];
    return Vec3{2.0 * std::cos(th) / (r * r * r), std::sin(th) / (r * r * r), 0.0};
  };
  c.seed_lo = {0.0, -20.0, 0.0};
  c.seed_hi = {20.0, 20.0, 0.0};
  c.seed_spacing = 40.0 / 64.0;  // 32 x 64 seeds: a 512-pixel frame at seed_px 8
  c.max_length = 3.0 * std::hypot(20.0, 40.0);
  c.pixel = 40.0 / 512.0;
  return c;
}

Case cartesian_case(std::int64_t n) {
  Case c;
  c.name = "cartesian";
  c.grid = test::make_grid(Metric::minkowski, {n, n, n}, {{1.0, 9.0}, {-4.0, 4.0}, {-4.0, 4.0}});
  c.cells = {n, n, n};
  c.field = [](const Vec3& p) {
    const double r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    const double r5 = r2 * r2 * std::sqrt(r2);
    return Vec3{3.0 * p[2] * p[0] / r5, 3.0 * p[2] * p[1] / r5, (3.0 * p[2] * p[2] - r2) / r5};
  };
  c.seed_lo = {1.0, -4.0, -4.0};
  c.seed_hi = {9.0, 4.0, 4.0};
  c.seed_spacing = 1.0;  // 8^3 seeds
  c.max_length = 3.0 * std::sqrt(3.0) * 8.0;
  c.pixel = 8.0 / 512.0;
  return c;
}

struct Deviation {
  double max = 0.0, median = 0.0;  // relative to r
  double max_px = 0.0, median_px = 0.0;  // in pixels of the case's 512-pixel frame
};

// Max and median of `v` (reordered).
std::pair<double, double> max_median(std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  const double mx = *std::max_element(v.begin(), v.end());
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return {mx, v[v.size() / 2]};
}

// The line's seed: the one point that is exactly a lattice point (trace_lines starts every
// line on one and keeps it among the line's points).
const Vec3* find_seed(const FieldLine& l, const SeedLattice& lat, int dim) {
  for (const Vec3& p : l.points) {
    int idx[3] = {0, 0, 0};
    bool ok = true;
    for (int a = 0; a < dim; ++a) {
      idx[a] = static_cast<int>(std::lround((p[a] - lat.origin[a]) / lat.spacing[a] - 0.5));
      ok = ok && idx[a] >= 0 && idx[a] < lat.n[a];
    }
    if (ok && lat.seed(idx[0], idx[1], idx[2]) == p) return &p;
  }
  return nullptr;
}

// Meridional points are (X, Z, 0); Cartesian ones (x, y, z) with the dipole along z.
Deviation line_deviation(const LineSet& set, const SeedLattice& lat, bool meridional, double pixel) {
  std::vector<double> rel, px;
  auto cyl = [&](const Vec3& p, double& rho, double& z, double& phi) {
    rho = meridional ? p[0] : std::hypot(p[0], p[1]);
    z = meridional ? p[1] : p[2];
    phi = meridional ? 0.0 : std::atan2(p[1], p[0]);
  };
  for (const FieldLine& l : set.lines) {
    const Vec3* seed = find_seed(l, lat, meridional ? 2 : 3);
    if (!seed) {
      std::fprintf(stderr, "bench-fieldlines: a line without its seed among its points\n");
      std::exit(1);
    }
    double rho, z, phi0;
    cyl(*seed, rho, z, phi0);
    const double r = std::hypot(rho, z), s = rho / r;
    const double L = r / (s * s);
    // The drawn line is the polyline: its points and the middles of its segments (where a
    // long step's chord sags furthest from the curve).
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      for (int half = 0; half < (i + 1 < l.points.size() ? 2 : 1); ++half) {
        const Vec3 p = half ? 0.5 * (l.points[i] + l.points[i + 1]) : l.points[i];
        double pr, pz, pp;
        cyl(p, pr, pz, pp);
        const double dist = deviation(pr, pz, pp, L, phi0);
        rel.push_back(dist / std::hypot(pr, pz));
        px.push_back(dist / pixel);
      }
    }
  }
  Deviation d;
  std::tie(d.max, d.median) = max_median(rel);
  std::tie(d.max_px, d.median_px) = max_median(px);
  return d;
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

void run_case(const Case& c, std::FILE* out) {
  test::AnalyticVectorSource src(c.grid, c.field);
  const CellBox all = test::whole(c.grid);
  const bool meridional = c.grid.dim == 2;
  const SeedLattice lat = make_seed_lattice(c.seed_lo, c.seed_hi, c.grid.dim, c.seed_spacing, 4096);
  for (int bin : {1, 2, 4, 8, 16}) {
    const auto t0 = Clock::now();
    const CoarseBuild b = build_coarse_field(src, VectorField::B, c.grid, bin, std::span<const CellBox>(&all, 1),
                                             MPI_COMM_NULL);
    const double build_ms = ms_since(t0);
    if (!b.field) {
      std::fprintf(stderr, "bench-fieldlines: %s bin %d: %s\n", c.name.c_str(), bin, b.error.c_str());
      std::exit(1);
    }
    const CoarseFieldMemory mem = coarse_field_memory(c.cells, c.grid.dim, bin);
    for (double sf : {0.1, 0.25, 0.5, 1.0}) {
      std::unique_ptr<LineField> lf;
      if (meridional) lf = std::make_unique<MeridionalLineField>(*b.field, c.grid, sf);
      else lf = std::make_unique<CartesianLineField>(*b.field, c.grid, sf);
      TraceLimits lim;  // as fieldline_geometry.cpp sets them from the defaults
      lim.max_steps = FieldLinesConfig{}.max_steps;
      lim.max_length = c.max_length;
      lim.null_level = kNullFraction * b.field->max_magnitude;
      auto accept = [&](const Vec3& p) { return lf->inside(p); };
      LineSet set;
      double best = 1e300;
      for (int rep = 0; rep < 3; ++rep) {
        const auto t1 = Clock::now();
        set = trace_lines(*lf, lat, lim, kMaxLinePoints, accept);
        best = std::min(best, ms_since(t1));
      }
      int steps_stops = 0;
      for (const FieldLine& l : set.lines)
        steps_stops += (l.stop_forward == LineStop::steps) + (l.stop_backward == LineStop::steps);
      const Deviation d = line_deviation(set, lat, meridional, c.pixel);
      std::fprintf(out, "%s,%lld,%d,%g,%zu,%lld,%d,%.1f,%.2f,%.4e,%.4e,%.4e,%.4e,%lld,%lld,%lld\n", c.name.c_str(),
                   static_cast<long long>(c.cells[0]), bin, sf, set.lines.size(), static_cast<long long>(set.points),
                   steps_stops, build_ms, best, d.max, d.median, d.max_px, d.median_px,
                   static_cast<long long>(mem.coarse_cells),
                   static_cast<long long>(mem.field_bytes), static_cast<long long>(mem.peak_bytes()));
      std::fflush(out);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string csv;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) {
      csv = argv[++i];
    } else {
      std::fprintf(stderr, "usage: bench-fieldlines [--quick] [--csv PATH]\n");
      return 2;
    }
  }
  std::unique_ptr<std::FILE, FileCloser> file;
  std::FILE* out = stdout;
  if (!csv.empty()) {
    file.reset(std::fopen(csv.c_str(), "w"));
    if (!file) {
      std::fprintf(stderr, "bench-fieldlines: cannot write %s\n", csv.c_str());
      return 1;
    }
    out = file.get();
  }
  std::fprintf(out, "case,cells,bin,step_frac,lines,points,steps_stops,build_ms,trace_ms,dev_max,dev_median,"
                    "dev_px_max,dev_px_median,coarse_cells,coarse_bytes,peak_bytes\n");
  run_case(meridional_case(quick ? 128 : 256), out);
  run_case(cartesian_case(quick ? 64 : 128), out);
  // The replicated grid of larger 3D simulations: memory only.
  for (std::int64_t n : {256, 512, 1024, 2048})
    for (int bin : {1, 2, 4, 8, 16}) {
      const CoarseFieldMemory m = coarse_field_memory({n, n, n}, 3, bin);
      std::fprintf(out, "memory,%lld,%d,,,,,,,,,,,%lld,%lld,%lld\n", static_cast<long long>(n), bin,
                   static_cast<long long>(m.coarse_cells), static_cast<long long>(m.field_bytes),
                   static_cast<long long>(m.peak_bytes()));
    }
  return 0;
}
