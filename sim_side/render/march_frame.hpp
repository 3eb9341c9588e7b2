#pragma once
// What the volume and dome marches derive alike, so that both hand their kernels bit-identical
// floats for the same region and block: the LUT corrected for the frame's step, the region in
// code coordinates about its centre, and each block's box ∩ region.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

// "" or why the scene's LUT cannot be marched (fewer than 2 entries), naming render.n_lut.
std::string lut_error(std::span<const Rgba> reference_lut);

// The scene's LUT (opacity at the reference step of `domain`) corrected for the step ds. With
// `preintegrate` it is first resampled as pre-integration tabulates it (preintegration_lut),
// so the kernel's normalization, its table and the brick classification index one LUT.
std::vector<Rgba> frame_lut(std::span<const Rgba> reference_lut, double ds, const Box& domain,
                            bool preintegrate = false);

// The region of a frame in the kernels' frames: local world (relative to `centre`) and code.
struct MarchRegion {
  Vec3 centre;                           // region centre: the local-world origin
  std::array<float, 3> inv_h{}, centre_code{};
  std::array<double, 3> lo_code{}, hi_code{};  // region in code coordinates, clipped to the grid
};
MarchRegion march_region(const MetricGeometry& grid, const Box& region);

// One block's part of the region: box ∩ region in code coordinates (floats, derived the same
// way on every block, so neighbours agree at their shared face) and in world coordinates.
struct BlockSpan {
  bool inside = false;  // the intersection is not empty
  std::array<float, 3> lo{}, hi{};
  Box world;
};
BlockSpan block_span(const MetricGeometry& grid, const MarchRegion& region, const CellBox& box);

// "" or why block `index` cannot be marched: not 3D with its ghost layer, or 2^31 values or more.
std::string block_shape_error(const ScalarBlock& block, std::size_t index, const char* renderer);

}  // namespace helio
