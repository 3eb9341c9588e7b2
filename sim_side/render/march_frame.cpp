#include "sim_side/render/march_frame.hpp"

#include "sim_side/render/preintegration.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace helio {

std::string lut_error(std::span<const Rgba> reference_lut) {
  return reference_lut.size() < 2 ? "render.n_lut: the LUT needs at least 2 entries" : "";
}

std::vector<Rgba> frame_lut(std::span<const Rgba> reference_lut, double ds, const Box& domain, bool preintegrate) {
  const double ds0 = reference_step(box_diagonal(domain));
  return correct_opacity(preintegrate ? preintegration_lut(reference_lut)
                                      : std::vector<Rgba>(reference_lut.begin(), reference_lut.end()),
                         ds / ds0);
}

MarchRegion march_region(const MetricGeometry& grid, const Box& region) {
  MarchRegion m;
  m.centre = box_center(region);
  for (int a = 0; a < 3; ++a) {
    m.inv_h[a] = static_cast<float>(grid.cells[a] / (grid.hi[a] - grid.lo[a]));
    m.centre_code[a] = static_cast<float>(code_from_physical(grid, a, m.centre[a]));
    m.lo_code[a] = std::max(0.0, code_from_physical(grid, a, region.lo[a]));
    m.hi_code[a] = std::min(grid.cells[a], code_from_physical(grid, a, region.hi[a]));
  }
  return m;
}

BlockSpan block_span(const MetricGeometry& grid, const MarchRegion& region, const CellBox& box) {
  BlockSpan s;
  s.inside = true;
  for (int a = 0; a < 3; ++a) {
    const float blo = static_cast<float>(box.lo[a]);
    const float bhi = static_cast<float>(box.lo[a] + box.n[a]);
    s.lo[a] = std::max(blo, static_cast<float>(region.lo_code[a]));
    s.hi[a] = std::min(bhi, static_cast<float>(region.hi_code[a]));
    s.inside = s.inside && s.lo[a] < s.hi[a];
    s.world.lo[a] = physical_from_code(grid, a, std::max<double>(box.lo[a], region.lo_code[a]));
    s.world.hi[a] = physical_from_code(grid, a, std::min<double>(box.lo[a] + box.n[a], region.hi_code[a]));
  }
  return s;
}

std::string block_shape_error(const ScalarBlock& block, std::size_t index, const char* renderer) {
  const auto extent = block.extent();
  if (block.dim != 3 || block.data.size() != static_cast<std::size_t>(extent[0] * extent[1] * extent[2]) ||
      block.data.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    return std::string(renderer) + ": block " + std::to_string(index) +
           " is not a 3D block with its ghost layer (or holds 2^31 values or more)";
  return "";
}

}  // namespace helio
