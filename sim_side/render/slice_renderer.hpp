#pragma once
// The 2D slice renderer: one opaque sample per pixel (kernels/slice2d.cl), following the map
// defined in sim_side/geometry/slice_view.hpp, one tile per local block.
//
// Ownership: a block paints exactly the pixels whose sample point has code coordinates in
// its half-open cell range [lo, lo + n) on both axes (the block on the global upper face
// also takes the face itself). Every block computes a pixel's sample point and bilinear
// weights from global quantities only, so a pixel is painted by one block, with the same
// value any decomposition gives: the composite of the tiles equals the one-block image.
#include <cstdint>
#include <span>
#include <vector>

#include "proto/tile.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/device/device_buffer.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/fieldlines/slice_lines.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

// Per block of a frame: its field copy (on a device of its own memory; a host-memory device
// reads the block in place), its float footprint image (frames with lines), its non-finite
// flags and the wire's bytes (written by the kernel itself for a flat slice without lines,
// else by device_tile_builder.hpp). Each only grows (device_buffer.hpp), so a run allocates
// once.
struct SliceBuffers {
  std::vector<DeviceBuffer> field, out, flags, encoded;
};
std::size_t device_bytes(const SliceBuffers& b);

struct SliceRenderResult {
  std::vector<proto::Tile> tiles;  // one per block, in the order of `blocks`
  std::uint64_t non_finite = 0;    // painted pixels whose sample was NaN or infinite (left
                                   // transparent), summed over the blocks, so the caller can
                                   // warn once per frame
};

// Renders `blocks` (2D ScalarBlocks of `grid` with their ghost layer filled) through the
// slice LUT (build_slice_lut) and `norm`. Tiles get canvas view.width x view.height, the
// footprint tightened to the painted pixels, `wire` encoding and `order_positions[i]`; the
// frame fields (session, cycle, scene, time, rank) are the caller's. Throws
// std::invalid_argument on a mismatch between blocks, order positions, grid and view (a
// programming error, not user input), OpenClError / cl::Error from the device.
// `lines` (optional) draws field lines over the slice (slice_lines.hpp); with
// lines->heatmap false the blocks only say where each block is (their data is not read).
// `kept` (optional): the device buffers to reuse from frame to frame (else allocated for this
// frame only).
SliceRenderResult render_slice(OpenClRuntime& cl, const SliceView& view, const MetricGeometry& grid,
                               std::span<const ScalarBlock* const> blocks, std::span<const Rgba> lut,
                               const ValueNormalization& norm, WireFormat wire,
                               std::span<const std::uint32_t> order_positions,
                               const SliceLineOverlay* lines = nullptr, SliceBuffers* kept = nullptr);

// The pixels a block can paint (canvas coordinates, possibly larger than what it paints;
// empty when it shows nowhere in the frame). Exposed for tests.
proto::PixelBox slice_footprint(const SliceView& view, const MetricGeometry& grid, const CellBox& box);

}  // namespace helio
