#pragma once
// Test-side FieldSource holding an analytic vector field: component c of a cell is
// field(physical centre of the cell)[c - 1]. Moments are not provided.
#include <cmath>
#include <functional>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/field/field_source.hpp"
#include "sim_side/geometry/metric.hpp"

namespace helio::test {

struct AnalyticVectorSource : FieldSource {
  MetricGeometry grid;
  std::function<Vec3(const Vec3&)> field;  // physical point -> physical-basis components
  int component_calls = 0;

  AnalyticVectorSource(const MetricGeometry& g, std::function<Vec3(const Vec3&)> f) : grid(g), field(std::move(f)) {}

  bool moment(const FieldRequest&, const BlockView&) override { return false; }
  bool vector_component(VectorField, int c, const BlockView& out) override {
    ++component_calls;
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
          Vec3 code{out.box.lo[0] + i + 0.5, out.box.lo[1] + j + 0.5, out.box.lo[2] + k + 0.5};
          for (int a = grid.dim; a < 3; ++a) code[a] = 0.0;
          const Vec3 v = field(physical_from_code(grid, code));
          out.at(i, j, k) = static_cast<float>(v[c - 1]);
        }
    return true;
  }
};

inline MetricGeometry make_grid(Metric metric, std::vector<std::int64_t> cells,
                                std::vector<std::array<double, 2>> extent, double qsph_r0 = 0.0, double qsph_h = 0.0,
                                double spin = 0.0) {
  GridConfig g;
  g.metric = metric;
  g.resolution = std::move(cells);
  g.extent = std::move(extent);
  g.qsph_r0 = qsph_r0;
  g.qsph_h = qsph_h;
  g.ks_a = spin;
  MetricBuild b = make_metric_geometry(g);
  return b.geometry;
}

inline CellBox whole(const MetricGeometry& g) {
  CellBox b;
  for (int a = 0; a < g.dim; ++a) b.n[a] = static_cast<std::int64_t>(g.cells[a]);
  return b;
}

inline CellBox whole(const GridConfig& g) {
  CellBox b;
  for (int a = 0; a < g.dim(); ++a) b.n[a] = g.resolution[a];
  return b;
}

}  // namespace helio::test
