#pragma once
// Which bricks of a block the transfer function makes fully transparent (kernels/bricks.cl):
// two small passes, a min/max over y and z, then over x with the LUT test. The volume renderer skips the
// flagged bricks; the flags are conservative, so skipping changes no bit of the image.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/lut_params.h"
#include "kernels/march_params.h"
#include "sim_side/field/block.hpp"
#include "sim_side/render/device/device_buffer.hpp"
#include "sim_side/render/device/opencl.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

struct BrickClassifier {
  cl::Kernel range_yz, classify;
  DeviceBuffer range_yz_buf;  // the partial ranges (1/32 of the block), kept between frames
};

// The kernels of `program` (the raymarch program, which includes bricks.cl).
BrickClassifier make_brick_classifier(const cl::Program& program);

// Enqueues the passes over `field` (a block of `n` active cells with one ghost layer) into
// `transparent`, one flag per brick of `brick` cells, x fastest.
void enqueue_brick_classification(OpenClRuntime& rt, BrickClassifier& c, const cl::Buffer& field,
                                  std::array<int, 3> n, int brick, const kernel_abi::Normalization& norm,
                                  const cl::Buffer& lut, const cl::Buffer& transparent);

// Threads for the host's scan and classification: a CPU device's compute units (they run
// while the device waits for them; render.device_threads caps the units), 1 beside a GPU,
// whose host cores are the simulation's.
int host_pass_threads(const OpenClRuntime& rt);

// The same flags from the host, in one pass over the block that also gives its scan_block
// result: plane by plane, the rows of each brick row's y footprint are folded together in
// strips (the two rows it shares with the next brick row read again, from cache) into the
// brick layers whose z footprints hold the plane, and a finished layer is folded along x.
// For devices that read the block in place from host memory, where this replaces two passes
// over the block (scan_block, then the kernels' 1.56 reads of every cell) with one. The LUT
// test is bricks.cl's, in double, whose margin covers the kernel's float rounding as it
// covers the samples'. `flags` receives one byte per brick of `brick` cells, x fastest.
// `threads` > 1 splits the block into as many slabs of brick layers, one per thread (a slab
// reads the two rows its footprint shares with the next one again).
BlockScan scan_and_classify_bricks(const ScalarBlock& block, int brick, std::span<const Rgba> lut,
                                   const ValueNormalization& norm, std::vector<std::uint8_t>& flags, int threads = 1);

// The jump reaches the march reads (HELIO_BRICK_OCTANTS planes of the classification's size,
// from its flags: HELIO_BRICK_TRANSPARENT or 0, x fastest over `nb` bricks). Plane o serves the
// rays whose direction is negative on the axes of o's set bits (bit a for axis a) and
// non-negative on the others. There each brick keeps its kind and gets the largest q (at most
// HELIO_BRICK_RADIUS) for which the cube of q + 1 bricks a side that starts at it and extends
// the ray's way (cut by the block's edges) is all of its kind: a ray in that brick can cross
// the rest of that cube in one step. One cube per octant rather than one centred on the brick:
// a ray passing an obstacle on its side is not held up by it (docs/PERFORMANCE.md, "Octant
// jumps"). Exact: the largest-cube recurrence over the seven neighbours ahead, one raster
// pass per octant.
// Only the planes of the octants set in `octants` (bit o for plane o) are filled; the others
// are left zero, for a camera whose rays never take them (ray_octants).
std::vector<std::uint8_t> brick_octant_reach(std::span<const std::uint8_t> flags, std::array<int, 3> nb,
                                             std::uint8_t octants = 0xff);

// The octants (bit o as above) that the rays of the march's footprint can take: from the
// signs of their directions at the footprint's corners (a direction is affine in the pixel
// position before it is normalized), both signs of an axis where a corner comes within
// rounding of zero. An orthographic camera's rays all take one.
std::uint8_t ray_octants(const kernel_abi::MarchParams& p);

// False when no brick of a block so scanned can be transparent: it has no non-finite active
// cell (a footprint of only non-finite cells is transparent) and no LUT entry near the range
// of its values has alpha 0. Then the block is marched whole, without classifying its bricks.
// The LUT test takes one more entry on each side than bricks.cl's, for the host's rounding.
bool may_hold_transparent_bricks(const BlockScan& scan, std::span<const Rgba> lut, const ValueNormalization& norm);

// The two steps a renderer that skips takes per block (the volume and dome marches).
// First the block's scan, and with `on_host` (a host-memory device, skipping, a block that
// draws) its brick flags from the same pass (scan_and_classify_bricks). `scan_first` is the
// block's memory between frames: set when its last range allowed no transparent brick, in
// which case the block is scanned alone first and classified only when its range now allows
// one. Returns whether `flags` were filled.
bool scan_block_for_skipping(const ScalarBlock& block, bool on_host, std::uint8_t& scan_first, int brick,
                             std::span<const Rgba> lut, const ValueNormalization& norm, int threads, BlockScan& scan,
                             std::vector<std::uint8_t>& flags);

// Then, once the block is on the device, whether its march skips: false when no brick can be
// transparent (may_hold_transparent_bricks) or none is; otherwise `flags` hold the
// classification, the host's (`classified`) or the device's passes over `field` into
// `device_flags`, read back.
bool block_skips(OpenClRuntime& rt, BrickClassifier& c, const cl::Buffer& field, std::array<int, 3> n, int brick,
                 const kernel_abi::Normalization& norm_arg, const cl::Buffer& lut_buf, const cl::Buffer& device_flags,
                 const BlockScan& scan, bool classified, std::span<const Rgba> lut, const ValueNormalization& norm,
                 std::vector<std::uint8_t>& flags);

inline std::size_t device_bytes(const BrickClassifier& c) { return c.range_yz_buf.bytes; }

}  // namespace helio
