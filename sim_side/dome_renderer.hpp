#pragma once
// Fulldome rendering of 3D Cartesian (minkowski) blocks (kernels/dome.cl), the eye anywhere,
// inside the box included.
//
// Per pixel of a block's footprint (dome_footprint.hpp) that lies in the disk:
//  - the fisheye ray of dome_camera.hpp, from the eye;
//  - global sampling: the lattice t_k = k * ds along the ray, the same on every block, with
//    ds = step_size when > 0, else clip_radius / samples (samples count steps across the clip
//    radius), or (region diagonal) / samples without a clip. A block takes the k with t_k in
//    its half-open [t_enter, t_exit) of (block box ∩ region) and k below the clip index
//    (clip_steps), so each sample is taken exactly once over all blocks;
//  - each sample: trilinear value, the scene's LUT corrected once per frame for ds (opacity
//    relative to ds0 = domain diagonal / 400), premultiplied front-to-back "over"; a sample
//    touching a non-finite cell is transparent; the march stops once the block's own alpha
//    reaches early_term_alpha;
//  - the fragment: the block's premultiplied RGBA and its entry depth t_enter.
// One proto::Tile per block in a fragment encoding (abuffer or abuffer16f), cropped to the footprint's pixels that
// are not transparent. Blocks never overlap, so along a ray their intervals are disjoint and
// sorting fragments by entry depth gives the front-to-back order: the compositor merges them
// per pixel (compositor/abuffer_merge.hpp) and no visibility order between ranks is needed.
// The dome draws no spine (the box surrounds the eye).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "proto/tile.hpp"
#include "sim_side/block.hpp"
#include "sim_side/box.hpp"
#include "sim_side/config.hpp"
#include "sim_side/dome_camera.hpp"
#include "sim_side/metric.hpp"
#include "sim_side/opencl.hpp"
#include "sim_side/opencl_runtime.hpp"
#include "sim_side/transfer_function.hpp"

namespace helio {

struct DomeView {
  DomeCamera camera;
  Box region;  // resolved (clamped, panned) render region
  Box domain;  // the global box: ds0 = its diagonal / 400
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 0.99;
};

DomeView make_dome_view(const RenderConfig& render, const DomeCamera& camera, const Box& region, const Box& domain);

// The lattice step ds of the view; not finite or <= 0 for an unusable view.
double dome_step(const DomeView& view);

// Rays take the lattice indices k < clip_steps: exactly `samples` when ds comes from the clip
// radius (so no float rounding decides whether t_k lands on the radius), else the first k
// with k * ds >= clip_radius (in double); without a clip, no limit (INT_MAX).
std::int64_t clip_steps(const DomeView& view, double ds);

struct DomeFrame {
  std::vector<proto::Tile> tiles;     // one per block, in the order given, abuffer encoding
  std::int64_t non_finite_cells = 0;  // NaN / Inf active cells over all blocks
  std::string error;                  // non-empty: nothing was rendered; names the key at fault
  bool ok() const { return error.empty(); }
};

class DomeRenderer {
 public:
  // Builds kernels/dome.cl (cached by the runtime); throws OpenClError on failure.
  explicit DomeRenderer(OpenClRuntime& runtime);

  // `blocks`: the local blocks (dim 3, ghosts filled); `reference_lut`: the scene's LUT at the
  // reference step (build_lut); `wire`: rgba8 gives abuffer tiles, rgba16f abuffer16f (the
  // 8-bit colour error adds up over the blocks along a ray, see tests/dome_seamless_test.cpp).
  // The tiles carry canvas, box, encoding and pixels, order
  // position 0; the caller fills the frame and sender fields. Bad input (grid not 3D
  // minkowski, an empty region, a step too fine) gives `error`; OpenCL failures throw.
  DomeFrame render(const DomeView& view, const MetricGeometry& grid, std::span<const ScalarBlock* const> blocks,
                   std::span<const Rgba> reference_lut, const ValueNormalization& normalization,
                   WireFormat wire = WireFormat::rgba8);

  // Bytes of the OpenCL buffers kept for the next frame (each grown to the largest size used).
  std::size_t device_bytes() const { return field_.bytes + lut_.bytes + out_.bytes + depth_.bytes; }

 private:
  struct DeviceBuffer {
    cl::Buffer buffer;
    std::size_t bytes = 0;
  };
  cl::Buffer& buffer(DeviceBuffer& b, std::size_t bytes, cl_mem_flags flags);

  OpenClRuntime* rt_;
  cl::Kernel march_;
  DeviceBuffer field_, lut_, out_, depth_;
};

// The fragment encoding of a wire format: abuffer (rgba8) or abuffer16f (rgba16f).
proto::PixelEncoding fragment_encoding(WireFormat wire);

// The fragment tile of one block from the kernel's float output over `footprint`: rgba (4 per
// pixel) and depth (1 per pixel), cropped to the pixels that are not transparent. Throws
// std::invalid_argument on mismatched sizes or a colour encoding.
proto::Tile build_abuffer_tile(std::span<const float> rgba, std::span<const float> depth,
                               const proto::PixelBox& footprint, std::uint32_t canvas_width,
                               std::uint32_t canvas_height, proto::PixelEncoding encoding);

}  // namespace helio
