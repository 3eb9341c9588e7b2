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
//    reaches early_term_alpha (tested after visible samples, so 0 means "at the first
//    visible sample").
//  - the spine (optional, [render] axes): the 12 edges of the region as opaque tubes of
//    spine_width pixels (measured at the hit depth), white over a dark background and black
//    over a light one. The nearest tube hit t_spine ends the ray: samples with t_k < t_spine,
//    then the spine colour. The hit is drawn by exactly one block (the one whose interval
//    holds t_spine; the first block along the ray also takes hits in front of the region and
//    the last one hits behind it; a ray missing the region goes to the block holding the
//    edge point nearest to it), so the composite shows each tube once.
//  - empty-space skipping (optional): bricks of 8^3 cells whose value range can only give
//    alpha 0 are jumped over, landing back on the lattice; the image is bit-identical.
// The output is one proto::Tile per block: premultiplied pixels over the footprint (projected
// box ∩ region, 1 px margin, wider with the spine) tightened to its non-transparent pixels.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "proto/tile.hpp"
#include "sim_side/block.hpp"
#include "sim_side/box.hpp"
#include "sim_side/camera.hpp"
#include "sim_side/config.hpp"
#include "sim_side/metric.hpp"
#include "sim_side/opencl.hpp"
#include "sim_side/opencl_runtime.hpp"
#include "sim_side/transfer_function.hpp"
#include "sim_side/volume_tubes.hpp"

namespace helio {

// Everything a volume frame needs besides the data: the resolved camera (its width x height is
// the image), the render region and the global domain (world coordinates), and the
// [render.volume] / spine settings.
struct VolumeView {
  Camera camera;  // orthographic or perspective
  Box region;     // resolved (clamped, panned) render region
  Box domain;     // the global box: ds0 = its diagonal / 400
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 0.99;
  bool spine = false;
  double spine_width = 2.0;  // pixels
  std::array<double, 3> background{0.0, 0.0, 0.0};
  bool skip_empty = true;  // empty-space skipping (the result does not depend on it)
};

// The view of a frame from the resolved config.
VolumeView make_volume_view(const RenderConfig& render, const Camera& camera, const Box& region,
                            const Box& domain);

// The lattice step ds of the view (world units); not finite or <= 0 for an unusable view.
double volume_step(const VolumeView& view);

// The opaque spine colour: white when the background's luminance is below 1/2, else black.
std::array<float, 3> spine_colour(const std::array<double, 3>& background);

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
  // Bad input (grid not 3D minkowski, a dome camera, a step too fine) gives `error`;
  // OpenCL failures throw OpenClError.
  VolumeFrame render(const VolumeView& view, const MetricGeometry& grid,
                     std::span<const ScalarBlock* const> blocks, std::span<const Rgba> reference_lut,
                     const ValueNormalization& normalization, WireFormat wire,
                     std::span<const std::uint32_t> order_positions, const VolumeTubes* tubes = nullptr);

  // Bytes of the OpenCL buffers kept for the next frame (each grown to the largest size used).
  std::size_t device_bytes() const;

 private:
  struct DeviceBuffer {
    cl::Buffer buffer;
    std::size_t bytes = 0;
  };
  cl::Buffer& buffer(DeviceBuffer& b, std::size_t bytes, cl_mem_flags flags);
  // A block-sized input (the field, the line strength): on a host-memory device `in_place`
  // wraps `data` itself for this block's kernels; elsewhere it is copied into `kept`.
  const cl::Buffer& block_buffer(DeviceBuffer& kept, const std::vector<float>& data, cl::Buffer& in_place);

  OpenClRuntime* rt_;
  cl::Kernel march_;
  cl::Kernel classify_;
  DeviceBuffer field_, lut_, bricks_, out_;
  DeviceBuffer tube_segs_, tube_offsets_, tube_items_, tube_strength_, tube_lut_;
};

}  // namespace helio
