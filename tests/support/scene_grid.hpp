#pragma once
// The grid part of the 3D test scenes (volume_scene.hpp, dome_scene.hpp): a global field on a
// Cartesian box, the render region cut from it, and the front-to-back order of a split into
// blocks as an eye sees it.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "sim_side/config/config.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/geometry/visibility_order.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {

struct SceneGrid {
  GlobalField field;
  std::array<double, 3> lo{-1, -1, -1}, hi{1, 1, 1};  // world box of the grid
  ExtentConfig extent;                               // render region (unset: whole domain)

  MetricGeometry grid() const {
    GridConfig g;
    g.resolution = {field.box.n[0], field.box.n[1], field.box.n[2]};
    g.extent = {{lo[0], hi[0]}, {lo[1], hi[1]}, {lo[2], hi[2]}};
    MetricBuild b = make_metric_geometry(g);
    EXPECT_FALSE(b.error.has_value());
    return b.geometry;
  }
  Box domain() const { return domain_box(grid()); }
  Box region() const {
    RegionResult r = resolve_region(extent, domain(), 3);
    EXPECT_FALSE(r.error.has_value());
    return r.box;
  }
};

// Each box's place in the k-d visibility order from `eye` (0 = front); a split that is no k-d
// decomposition fails the test.
inline std::vector<std::uint32_t> block_order(const MetricGeometry& g, const std::vector<CellBox>& boxes,
                                              const Eye& eye) {
  std::vector<Box> world;
  for (const CellBox& b : boxes) world.push_back(world_box(g, b, g.dim));
  VisibilityOrder order = visibility_order(world, eye);
  EXPECT_TRUE(order.error.empty()) << order.error;
  return order.position;
}

}  // namespace helio::test
