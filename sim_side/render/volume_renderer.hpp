#pragma once
// Volume rendering of 3D Cartesian (minkowski) blocks by ray-marching (kernels/raymarch.cl).
//
// What a frame computes, per pixel of a block's footprint:
//  - the camera ray (camera.hpp): orthographic rays start on the image plane through the eye,
//    perspective rays at the eye; only t >= 0 is drawn. With an orthographic eye inside the
//    region the image is therefore a cut at the eye's plane: the part of the volume behind
//    that plane is not drawn.
//  - global sampling: the lattice t_k = k * ds along the ray, the same on every block, with
//    ds = step_size when > 0, else (region diagonal) / samples. A block takes the k with t_k in
//    its half-open [t_enter, t_exit) of (block box ∩ region), so each sample is taken once.
//  - each sample: trilinear value of the cell-centred data (ghost layer included), the scene's
//    LUT with its opacity corrected for ds (done once per frame on the LUT, never per sample),
//    premultiplied front-to-back "over": C += (1 - A) a c, A += (1 - A) a. A sample touching
//    a non-finite cell is skipped (transparent). The march stops once the block's own alpha
//    reaches early_term_alpha (tested after visible samples; a run's views never ask for less
//    than early_termination.hpp's threshold).
//  - the spine (optional, [render] axes): the 12 edges of the region as opaque tubes of
//    spine_width pixels (measured at the hit depth), white over a dark background and black
//    over a light one. The nearest tube hit t_spine ends the ray: samples with t_k < t_spine,
//    then the spine colour. The hit is drawn by exactly one block (the one whose interval
//    holds t_spine; the first block along the ray also takes hits in front of the region and
//    the last one hits behind it; a ray missing the region goes to the block holding the
//    edge point nearest to it), so the composite shows each tube once.
//  - pre-integration (optional, [render.volume] preintegrate): each step between two samples
//    is composited as a segment along which the value runs linearly, from a (front, back)
//    table (preintegration.hpp), instead of one LUT lookup per sample; a step cut by the
//    block's faces or the region's ends is integrated at its own length, so the blocks
//    still split each ray's integral between them.
//  - empty-space skipping (optional): bricks of 8^3 cells whose value range can only give
//    alpha 0 are left out, the samples staying on the lattice; the image is bit-identical.
//    The point march takes each ray's stretches of its depth tile (depth_tiles.hpp); with
//    tubes or pre-integration the rays walk the bricks.
// The output is one proto::Tile per block: premultiplied pixels over the footprint (projected
// box ∩ region, 1 px margin, wider with the spine) tightened to its non-transparent pixels.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "proto/tile.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/volume_view.hpp"
#include "sim_side/render/brick_classification.hpp"
#include "sim_side/render/device/device_buffer.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/device/work_groups.hpp"
#include "sim_side/render/preintegration_cache.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/render/volume_tubes.hpp"

namespace helio {

struct VolumeFrame {
  std::vector<proto::Tile> tiles;     // one per block, in the order given
  std::int64_t non_finite_cells = 0;  // NaN / Inf active cells over all blocks (drawn transparent)
  std::string error;                  // non-empty: nothing was rendered; names the key at fault
  bool ok() const { return error.empty(); }
};

// Holds the kernels and the device buffers reused from frame to frame.
class VolumeRenderer {
 public:
  // Builds kernels/raymarch.cl (cached by the runtime); throws OpenClError on failure.
  explicit VolumeRenderer(OpenClRuntime& runtime);

  // `blocks`: the local blocks (dim 3, ghosts filled); `reference_lut`: the scene's LUT at the
  // reference step ds0 (build_lut); its opacity is corrected here for the frame's ds;
  // `order_positions[i]`: block i's place in the visibility order. The tiles carry canvas,
  // box, encoding, pixels and order position; the caller fills the frame and sender fields.
  // `tubes` (optional): field-line tubes drawn inside the march (volume_tubes.hpp); with
  // tubes->volume false the blocks' scalar is not sampled.
  // A view volume_view_error refuses, or inconsistent blocks, positions, LUT or tubes, give
  // `error`; OpenCL failures throw OpenClError.
  VolumeFrame render(const VolumeView& view, const MetricGeometry& grid,
                     std::span<const ScalarBlock* const> blocks, std::span<const Rgba> reference_lut,
                     const ValueNormalization& normalization, WireFormat wire,
                     std::span<const std::uint32_t> order_positions, const VolumeTubes* tubes = nullptr);

  // Bytes of the OpenCL buffers kept for the next frame (each grown to the largest size used).
  std::size_t device_bytes() const;

 private:
  OpenClRuntime* rt_;
  MarchBuilds march_;  // point-sampled and pre-integrated
  BrickClassifier classify_;
  WorkGroup2D group_;  // the march's work-group shape, from the device (work_groups.hpp)
  DeviceBuffer field_, lut_, bricks_, out_, depth_tiles_;
  DeviceBuffer tube_segs_, tube_offsets_, tube_items_, tube_strength_, tube_lut_;
  DeviceBuffer encoded_;  // the wire's bytes of a footprint (device_tile_builder.hpp)
  PreintegrationCache preintegration_;
  // Per block: its last range allowed no transparent brick. Then the next frame scans first
  // and classifies only if the range now says it could skip something, so such a field pays
  // scan_block alone, as without skipping; otherwise it takes the one pass that scans and
  // classifies. (A hint for speed; the flags, and so the image, do not depend on it.)
  std::vector<std::uint8_t> scan_first_;
  int host_threads_ = 1;  // threads of the host scan and classification (a CPU device's compute units)
};

}  // namespace helio
