#pragma once
// Shared plumbing of the 2D field-line tests: a case (grid, frame, [render.fieldlines], an
// analytic vector field), rendered the way the Renderer does it for a given block split
// (coarse field from the blocks, geometry, fine strength with halos, slice kernel + line
// kernel per block, composite like the daemon), and its double-precision reference.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/fieldlines/line_strength.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/fieldlines/slice_lines_frame.hpp"
#include "sim_side/render/slice_renderer.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "tests/reference/fieldline_reference.hpp"
#include "tests/render_harness.hpp"
#include "tests/slice_support.hpp"
#include "tests/vector_source.hpp"

namespace helio::test {

struct LineSliceCase {
  GridConfig grid;
  RenderConfig render;  // width, height, mirror, extent, dome, fieldlines
  std::function<Vec3(const Vec3&)> field;   // physical point -> physical-basis components
  std::function<double(const Vec3&)> heatmap;  // empty: the lines alone
  std::array<float, 3> background{0.0f, 0.0f, 0.0f};
};

struct LineSliceFrame {
  MetricGeometry geometry;
  SliceView view;
  Box region;
  SliceLinesFrame lines;
  Rgb8Image frame;
  std::vector<proto::Tile> tiles;
  std::vector<float> strength;  // global fine strength (for the reference)
  std::int64_t non_finite_cells = 0;
};

inline LineSliceFrame render_line_slice(const LineSliceCase& c, const std::vector<CellBox>& boxes) {
  LineSliceFrame out;
  const MetricBuild mb = make_metric_geometry(c.grid);
  EXPECT_FALSE(mb.error.has_value());
  out.geometry = mb.geometry;
  const MetricGeometry& g = out.geometry;
  const SliceViewResult vr = resolve_slice_view(c.render, g, 0.0);
  EXPECT_FALSE(vr.error.has_value()) << (vr.error ? vr.error->message : "");
  out.view = vr.view;
  const RegionResult rr = resolve_region(c.render.extent, domain_box(g), 2);
  out.region = rr.box;
  AnalyticVectorSource src(g, c.field);
  // Every block is "local" here (no MPI): the coarse sums run over the blocks as the ranks'
  // partial sums would, so a split changes the order of the sums, as MPI would.
  const CoarseBuild cb = build_coarse_field(src, VectorField::B, g, c.render.fieldlines.bin, boxes, MPI_COMM_NULL);
  EXPECT_TRUE(cb.field) << cb.error;
  if (!cb.field) return out;
  out.non_finite_cells = cb.field->non_finite_cells;
  out.lines = build_slice_lines(*cb.field, g, out.view, out.region, c.render.fieldlines, c.render.n_lut);
  EXPECT_TRUE(out.lines.error.empty()) << out.lines.error;

  const CellBox global = whole(g);
  HaloExchange halo(boxes, global, 2, MPI_COMM_NULL);
  std::vector<ScalarBlock> strength;
  std::string err;
  EXPECT_TRUE(prepare_line_strength(VectorField::B, src, halo, 2, strength, &err)) << err;
  const GlobalField sf = make_field(global, 2, [&](double x, double y, double) {
    const Vec3 v = c.field(physical_from_code(g, Vec3{x, y, 0.0}));
    return std::hypot(v[0], v[1]);
  });
  out.strength = sf.values;

  std::vector<ScalarBlock> heat;
  const Colormap* map = find_colormap("viridis");
  std::vector<Rgba> lut = build_slice_lut(*map, c.render.n_lut);
  if (c.heatmap) {
    const GlobalField hf = make_field(global, 2, [&](double x, double y, double) {
      return c.heatmap(physical_from_code(g, Vec3{x, y, 0.0}));
    });
    heat = make_blocks(hf, boxes);
  }
  SliceLineOverlay overlay = out.lines.overlay;
  overlay.heatmap = static_cast<bool>(c.heatmap);
  std::vector<const ScalarBlock*> ptrs;
  std::vector<std::uint32_t> order;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    overlay.strength.push_back(&strength[i]);
    ptrs.push_back(c.heatmap ? &heat[i] : &strength[i]);
    order.push_back(static_cast<std::uint32_t>(i));
  }
  SliceRenderResult r = render_slice(slice_runtime(), out.view, g, ptrs, lut, make_normalization(0.0, 1.0, false),
                                     c.render.wire, order, &overlay);
  out.frame = composite(r.tiles, static_cast<std::uint32_t>(out.view.width),
                        static_cast<std::uint32_t>(out.view.height), c.background);
  out.tiles = std::move(r.tiles);
  return out;
}

inline reference::LineImage reference_lines(const LineSliceFrame& f, const LineSliceCase& c) {
  const bool mono = f.lines.overlay.style.mono.has_value();
  return reference::render_slice_lines(f.view, f.geometry, f.strength, f.lines.overlay,
                                       mono ? nullptr : find_colormap(c.render.fieldlines.colormap),
                                       f.lines.overlay.style.norm,
                                       {c.background[0], c.background[1], c.background[2]});
}

// Splits for the seamless tests: 1, 4 (2 x 2) and 8 (4 x 2) blocks, cut off the coarse
// cells' edges (uneven) so the coarse sums really straddle blocks.
inline std::vector<std::vector<CellBox>> seamless_splits(const CellBox& g) {
  std::vector<std::vector<CellBox>> out;
  out.push_back({g});
  out.push_back(split_at(g, {{{g.n[0] * 37 / 100}, {g.n[1] * 61 / 100}, {}}}));
  out.push_back(split_at(g, {{{g.n[0] * 23 / 100, g.n[0] / 2 + 1, g.n[0] * 77 / 100}, {g.n[1] * 45 / 100}, {}}}));
  return out;
}

}  // namespace helio::test
