#pragma once
// Shared plumbing of the slice tests: a 2D case (grid, view, analytic field in physical
// coordinates, transfer function), rendering it through the slice kernel for a given block
// split and composite, and measuring it against the double-precision reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/slice_renderer.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "tests/reference/slice_reference.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {

// One OpenCL runtime per test binary, so the slice program is compiled once.
inline OpenClRuntime& slice_runtime() {
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  return *rt;
}

struct SliceCase {
  GridConfig grid;
  RenderConfig render;  // width, height, extent, mirror, dome, wire
  std::function<double(double, double)> field;  // of physical coordinates (x, y) or (r, theta)
  std::string colormap = "viridis";
  double min = 0.0, max = 1.0;
  bool log = false;
  std::array<float, 3> background{0.12f, 0.2f, 0.31f};
};

struct Prepared {
  MetricGeometry geometry;
  SliceView view;
  GlobalField field;
  const Colormap* map = nullptr;
  ValueNormalization norm;
  std::vector<Rgba> lut;
};

inline Prepared prepare(const SliceCase& c) {
  Prepared p;
  const MetricBuild mb = make_metric_geometry(c.grid);
  EXPECT_FALSE(mb.error.has_value()) << (mb.error ? mb.error->message : "");
  p.geometry = mb.geometry;
  const SliceViewResult vr = resolve_slice_view(c.render, p.geometry, 0.0);
  EXPECT_FALSE(vr.error.has_value()) << (vr.error ? vr.error->key + ": " + vr.error->message : "");
  p.view = vr.view;
  const MetricGeometry& g = p.geometry;
  const CellBox box{{0, 0, 0}, {c.grid.resolution[0], c.grid.resolution[1], 1}};
  p.field = make_field(box, 2, [&](double x, double y, double) {
    return c.field(physical_from_code(g, 0, x), physical_from_code(g, 1, y));
  });
  p.map = find_colormap(c.colormap);
  EXPECT_NE(p.map, nullptr);
  p.norm = make_normalization(c.min, c.max, c.log);
  p.lut = build_slice_lut(*p.map, c.render.n_lut);
  return p;
}

struct KernelFrame {
  Rgb8Image frame;
  std::uint64_t non_finite = 0;
  std::vector<proto::Tile> tiles;
};

// Renders the prepared field split into `boxes` and composites the tiles like the daemon.
inline KernelFrame render_kernel(const Prepared& p, const std::vector<CellBox>& boxes, const SliceCase& c) {
  std::vector<ScalarBlock> blocks = make_blocks(p.field, boxes);
  std::vector<const ScalarBlock*> ptrs;
  std::vector<std::uint32_t> order;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    ptrs.push_back(&blocks[i]);
    order.push_back(static_cast<std::uint32_t>(i));  // 2D tiles are disjoint: any order
  }
  SliceRenderResult r = render_slice(slice_runtime(), p.view, p.geometry, ptrs, p.lut, p.norm, c.render.wire, order);
  KernelFrame out;
  out.non_finite = r.non_finite;
  out.frame = composite(r.tiles, static_cast<std::uint32_t>(p.view.width), static_cast<std::uint32_t>(p.view.height),
                        c.background);
  out.tiles = std::move(r.tiles);
  return out;
}

inline reference::SliceImage render_reference(const Prepared& p, const SliceCase& c) {
  return reference::render_slice(p.view, p.geometry, p.field.values, *p.map, p.norm,
                                 {c.background[0], c.background[1], c.background[2]});
}

struct Accuracy {
  int max_lsb_interior = 0;        // over pixels that are not at an edge
  std::int64_t over_1 = 0;         // pixels with some channel off by >= 2 LSB
  std::int64_t over_1_at_edge = 0; // ... of which lie within `edge_eps` px of a domain edge
  std::int64_t at_1 = 0;           // pixels off by exactly 1 LSB
  std::int64_t drawn = 0;          // pixels the reference draws
};

// A pixel is at an edge when moving its centre by edge_eps pixels along x or y changes
// whether the reference's sample point is inside (grid, disk or drawn half), or, in a
// meridional frame, when its centre lies within edge_eps pixels of the origin r = 0, where
// theta (and so the sampled cell) is undefined.
inline bool at_edge(const Prepared& p, int x, int y, double edge_eps) {
  const reference::SlicePoint centre = reference::slice_point(p.view, p.geometry, x + 0.5, y + 0.5);
  const bool c = centre.inside;
  if (p.view.kind == SliceKind::meridional || p.view.kind == SliceKind::meridional_dome) {
    const double px = p.view.kind == SliceKind::meridional ? (p.view.window.hi[0] - p.view.window.lo[0]) / p.view.width
                                                           : 2.0 * p.view.rim_radius / p.view.width;
    if (std::hypot(centre.x, centre.y) < edge_eps * px) return true;
  }
  const double d[4][2] = {{edge_eps, 0}, {-edge_eps, 0}, {0, edge_eps}, {0, -edge_eps}};
  for (const auto& o : d)
    if (reference::slice_point(p.view, p.geometry, x + 0.5 + o[0], y + 0.5 + o[1]).inside != c) return true;
  return false;
}

inline Accuracy measure(const Prepared& p, const Rgb8Image& k, const reference::SliceImage& ref, double edge_eps) {
  Accuracy a;
  EXPECT_EQ(k.width, ref.width);
  EXPECT_EQ(k.height, ref.height);
  if (k.pixels.size() != ref.rgb.size()) return a;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * ref.width + x;
      a.drawn += ref.drawn[at];
      int worst = 0;
      for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(int{k.pixels[3 * at + ch]} - int{ref.rgb[3 * at + ch]}));
      a.at_1 += worst == 1;
      if (worst >= 2) {
        ++a.over_1;
        if (at_edge(p, x, y, edge_eps)) {
          ++a.over_1_at_edge;
          continue;
        }
      }
      a.max_lsb_interior = std::max(a.max_lsb_interior, worst);
    }
  return a;
}

// Renders one block through the kernel and the reference and holds them to <= 1 LSB away
// from edges; pixels off by more must lie within 1e-4 px of a domain edge. Prints the figures.
inline Accuracy expect_matches_reference(const SliceCase& c, const std::string& name) {
  const Prepared p = prepare(c);
  const CellBox box{{0, 0, 0}, {c.grid.resolution[0], c.grid.resolution[1], 1}};
  const KernelFrame k = render_kernel(p, {box}, c);
  const reference::SliceImage ref = render_reference(p, c);
  const Accuracy a = measure(p, k.frame, ref, 1e-4);
  std::printf("[slice accuracy] %-34s %dx%d: drawn %lld px, max %d LSB off edges, %lld px at 1 LSB, "
              "%lld px >= 2 LSB (%lld of them within 1e-4 px of an edge)\n",
              name.c_str(), p.view.width, p.view.height, static_cast<long long>(a.drawn), a.max_lsb_interior,
              static_cast<long long>(a.at_1), static_cast<long long>(a.over_1), static_cast<long long>(a.over_1_at_edge));
  EXPECT_LE(a.max_lsb_interior, 1) << name;
  EXPECT_EQ(a.over_1, a.over_1_at_edge) << name;
  EXPECT_GT(a.drawn, 0) << name;
  EXPECT_EQ(k.non_finite, 0u) << name;
  return a;
}

}  // namespace helio::test
