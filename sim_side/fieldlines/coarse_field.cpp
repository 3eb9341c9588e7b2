#include "sim_side/fieldlines/coarse_field.hpp"

#include <algorithm>
#include <numbers>
#include <climits>
#include <cmath>

#include "sim_side/geometry/spatial_metric.hpp"

namespace helio {
namespace {

constexpr int kSums = 4;  // three weighted component sums and the weight

// Physical volume of fine cell (i, j, k) up to a constant factor: sqrt(det h) at the cell
// centre times the cell's physical widths. Cartesian cells are all alike (weight 1).
struct CellWeights {
  bool uniform = true;
  std::vector<double> w01;  // per (i, j) of the box; the metric does not depend on phi
  std::int64_t n0 = 0;
  double at(std::int64_t i, std::int64_t j) const { return uniform ? 1.0 : w01[static_cast<std::size_t>(i + n0 * j)]; }
};

CellWeights cell_weights(const MetricGeometry& g, const CellBox& box) {
  CellWeights cw;
  if (!is_spherical_type(g.metric)) return cw;
  cw.uniform = false;
  cw.n0 = box.n[0];
  cw.w01.resize(static_cast<std::size_t>(box.n[0] * box.n[1]));
  for (std::int64_t j = 0; j < box.n[1]; ++j) {
    const double y = static_cast<double>(box.lo[1] + j);
    const double th = g.dim >= 2 ? physical_from_code(g, 1, y + 0.5) : std::numbers::pi / 2;
    const double dth = g.dim >= 2 ? physical_from_code(g, 1, y + 1.0) - physical_from_code(g, 1, y) : 1.0;
    for (std::int64_t i = 0; i < box.n[0]; ++i) {
      const double x = static_cast<double>(box.lo[0] + i);
      const double r = physical_from_code(g, 0, x + 0.5);
      const double dr = physical_from_code(g, 0, x + 1.0) - physical_from_code(g, 0, x);
      const SpatialMetric h = spatial_metric(g, Vec3{r, th, 0.0});
      const double det = h.thth * (h.rr * h.phph - h.rph * h.rph);
      cw.w01[static_cast<std::size_t>(i + cw.n0 * j)] = std::sqrt(std::max(0.0, det)) * std::abs(dr * dth);
    }
  }
  return cw;
}

// Adds one component of one block into the sums. Cells masked earlier are skipped; a
// non-finite value masks its cell. Returns true when it masked a cell that earlier
// components had already added (the caller then redoes the pass with the full mask).
bool accumulate(const CoarseGrid& cg, const ScalarBlock& blk, const CellWeights& w, int component,
                std::vector<std::uint8_t>& mask, std::vector<double>& sums) {
  bool late = false;
  const CellBox& b = blk.box;
  std::size_t m = 0;
  for (std::int64_t k = 0; k < b.n[2]; ++k) {
    const std::int64_t ck = (b.lo[2] + k) / cg.bin;
    for (std::int64_t j = 0; j < b.n[1]; ++j) {
      const std::int64_t cj = (b.lo[1] + j) / cg.bin;
      const float* row = blk.data.data() + blk.index({b.lo[0], b.lo[1] + j, b.lo[2] + k});
      for (std::int64_t i = 0; i < b.n[0]; ++i, ++m) {
        if (mask[m]) continue;
        const float v = row[i];
        if (!std::isfinite(v)) {
          mask[m] = 1;
          late = late || component > 0;
          continue;
        }
        const std::size_t at = kSums * cg.index((b.lo[0] + i) / cg.bin, cj, ck);
        const double wt = w.at(i, j);
        sums[at + component] += wt * v;
        if (component == 2) sums[at + 3] += wt;
      }
    }
  }
  return late;
}

}  // namespace

double CoarseGrid::node(int axis, std::int64_t c) const {
  const std::int64_t lo = c * bin;
  const std::int64_t hi = std::min(lo + bin, fine[axis]);
  return 0.5 * static_cast<double>(lo + hi);
}

CoarseGrid make_coarse_grid(const MetricGeometry& g, int bin) {
  CoarseGrid cg;
  cg.dim = g.dim;
  cg.bin = std::max(1, bin);
  for (int a = 0; a < 3; ++a) {
    cg.fine[a] = a < g.dim ? static_cast<std::int64_t>(g.cells[a]) : 1;
    cg.n[a] = a < g.dim ? (cg.fine[a] + cg.bin - 1) / cg.bin : 1;
  }
  return cg;
}

NodeWeight node_weight(const CoarseGrid& g, int axis, double code) {
  NodeWeight w;
  const std::int64_t n = g.n[axis];
  if (n < 2 || !std::isfinite(code)) return w;
  // Nodes sit every bin code units except the last, which may be closer: the floor finds the
  // interval for every code short of the last node; beyond it the weight clamps to 1.
  const double q = std::floor(code / g.bin - 0.5);
  const std::int64_t c = q < 0.0 ? 0 : q > static_cast<double>(n - 2) ? n - 2 : static_cast<std::int64_t>(q);
  const double x0 = g.node(axis, c), x1 = g.node(axis, c + 1);
  w.c0 = c;
  w.c1 = c + 1;
  w.f = std::clamp((code - x0) / (x1 - x0), 0.0, 1.0);
  return w;
}

Vec3 CoarseField::sample(const Vec3& code) const {
  NodeWeight w[3];
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(code[a])) return {0.0, 0.0, 0.0};
    w[a] = node_weight(grid, a, code[a]);
  }
  Vec3 out{0.0, 0.0, 0.0};
  for (int corner = 0; corner < 8; ++corner) {
    double weight = 1.0;
    std::int64_t c[3];
    for (int a = 0; a < 3; ++a) {
      const bool up = (corner >> a) & 1;
      weight *= up ? w[a].f : 1.0 - w[a].f;
      c[a] = up ? w[a].c1 : w[a].c0;
    }
    if (weight == 0.0) continue;
    const Vec3 v = at(c[0], c[1], c[2]);
    out = out + weight * v;
  }
  return out;
}

CoarseBuild build_coarse_field(FieldSource& source, VectorField which, const MetricGeometry& g, int bin,
                               std::span<const CellBox> local, MPI_Comm comm, std::vector<ScalarBlock>* strength) {
  CoarseBuild result;
  const CoarseGrid cg = make_coarse_grid(g, bin);
  const std::int64_t count = kSums * cg.cells() + 2;  // + non-finite cells + failed ranks
  if (count > INT_MAX) {
    result.error = "render.fieldlines.bin: the coarse grid of " + std::to_string(cg.cells()) +
                   " cells is too large to replicate; raise bin";
    return result;
  }
  std::vector<double> sums(static_cast<std::size_t>(count), 0.0);
  bool ok = true;
  std::vector<std::vector<std::uint8_t>> masks;
  for (const CellBox& box : local) masks.emplace_back(static_cast<std::size_t>(box.cells()), 0);
  // Usually one pass. A cell found non-finite in a later component than one already added
  // makes a second pass over everything with the now complete masks (rare: bad input only).
  for (int attempt = 0; attempt < 2 && ok; ++attempt) {
    std::fill(sums.begin(), sums.end(), 0.0);
    if (strength) {
      strength->clear();
      for (const CellBox& box : local) strength->emplace_back(box, g.dim);
    }
    bool late = false;
    for (std::size_t b = 0; b < local.size() && ok; ++b) {
      ScalarBlock scratch(local[b], g.dim);
      const CellWeights w = cell_weights(g, local[b]);
      for (int c = 0; c < 3 && ok; ++c) {
        ok = source.vector_component(which, c + 1, scratch.active());
        if (!ok) break;
        late = accumulate(cg, scratch, w, c, masks[b], sums) || late;
        // The same sum of squares, in the same order, as prepare_line_strength.
        if (strength && c < g.dim) {
          std::vector<float>& acc = (*strength)[b].data;
          for (std::size_t i = 0; i < acc.size(); ++i) acc[i] += scratch.data[i] * scratch.data[i];
        }
      }
    }
    if (!late) break;
  }
  if (strength)
    for (ScalarBlock& blk : *strength)
      for (float& v : blk.data) v = std::sqrt(v);
  std::int64_t masked = 0;
  for (const auto& m : masks) masked += static_cast<std::int64_t>(std::count(m.begin(), m.end(), std::uint8_t{1}));
  sums[sums.size() - 2] = static_cast<double>(masked);
  sums[sums.size() - 1] = ok ? 0.0 : 1.0;
  if (comm != MPI_COMM_NULL)
    MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(count), MPI_DOUBLE, MPI_SUM, comm);
  if (sums.back() > 0.0) {
    result.error = std::string(ok ? "another rank's" : "the") + " field source cannot provide the " +
                   (which == VectorField::B ? "B" : which == VectorField::E ? "E" : "J") + " components";
    return result;
  }
  auto field = std::make_shared<CoarseField>();
  field->grid = cg;
  field->non_finite_cells = static_cast<std::int64_t>(sums[sums.size() - 2]);
  field->values.resize(static_cast<std::size_t>(3 * cg.cells()));
  double max2 = 0.0;
  for (std::int64_t c = 0; c < cg.cells(); ++c) {
    const double* s = sums.data() + kSums * c;
    float* v = field->values.data() + 3 * c;
    double m2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      v[a] = s[3] > 0.0 ? static_cast<float>(s[a] / s[3]) : 0.0f;
      m2 += static_cast<double>(v[a]) * v[a];
    }
    max2 = std::max(max2, m2);
  }
  field->max_magnitude = std::sqrt(max2);
  result.field = std::move(field);
  return result;
}

CoarseFieldMemory coarse_field_memory(const std::array<std::int64_t, 3>& cells, int dim, int bin) {
  CoarseFieldMemory m;
  m.coarse_cells = 1;
  for (int a = 0; a < dim; ++a) m.coarse_cells *= (cells[a] + bin - 1) / bin;
  m.reduction_bytes = (kSums * m.coarse_cells + 2) * static_cast<std::int64_t>(sizeof(double));
  m.field_bytes = 3 * m.coarse_cells * static_cast<std::int64_t>(sizeof(float));
  return m;
}

}  // namespace helio
