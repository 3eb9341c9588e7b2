#include "sim_side/render/dome_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/dome_params.h"
#include "kernels/march_params.h"
#include "sim_side/geometry/dome_footprint.hpp"
#include "sim_side/render/brick_classification.hpp"
#include "sim_side/render/device/kernel_args.hpp"
#include "sim_side/render/march_frame.hpp"
#include "sim_side/render/tile_builder.hpp"
#include "sim_side/render/tube_buckets.hpp"

namespace helio {

namespace {
constexpr int kBrick = 1 << kTubeBrickShift;  // the classification's bricks are the buckets'
}  // namespace

DomeRenderer::DomeRenderer(OpenClRuntime& runtime) : rt_(&runtime), march_(runtime, "dome", "dome") {
  classify_ = make_brick_classifier(rt_->program("dome", exact_division_options(rt_->device)));
  group_ = image_work_group(march_.point(), rt_->device);
  host_threads_ = host_pass_threads(*rt_);
}

DomeFrame DomeRenderer::render(const DomeView& view, const MetricGeometry& grid,
                               std::span<const ScalarBlock* const> blocks, std::span<const Rgba> reference_lut,
                               const ValueNormalization& normalization, WireFormat wire,
                               const VolumeTubes* tubes) {
  DomeFrame frame;
  const DomeCamera& cam = view.camera;
  if (const auto e = dome_view_error(view, grid)) {
    frame.error = e->key + ": " + e->message;
    return frame;
  }
  frame.error = lut_error(reference_lut);
  if (!frame.error.empty()) return frame;
  if (tubes && !tubes->style.mono && (tubes->strength.size() != blocks.size() || tubes->style.lut.size() < 2)) {
    frame.error = "dome renderer: tubes coloured by |field| need one strength block per block and a LUT";
    return frame;
  }
  const double ds = dome_step(view);
  const std::vector<Rgba> lut = frame_lut(reference_lut, ds, view.domain, view.preintegrate);

  kernel_abi::DomeParams p{};
  const MarchRegion region = march_region(grid, view.region);
  put3(p.eye, cam.eye - region.centre);
  put3(p.zenith, cam.zenith);
  put3(p.right, cam.right);
  put3(p.up, cam.up);
  for (int a = 0; a < 3; ++a) {
    p.inv_h[a] = region.inv_h[a];
    p.centre_code[a] = region.centre_code[a];
  }
  p.half_fov = static_cast<cl_float>(cam.half_fov);
  p.t_clip = cam.clip_radius > 0.0 ? static_cast<cl_float>(cam.clip_radius) : std::numeric_limits<cl_float>::infinity();
  p.ds = static_cast<cl_float>(ds);
  p.k_clip = static_cast<cl_int>(clip_steps(view, ds));
  p.early_term = static_cast<cl_float>(view.early_term_alpha);
  p.width = cam.width;
  p.height = cam.height;
  // Tubes: the world radius of radius_px fisheye pixels at the depth t, never under half a step.
  p.volume_on = !tubes || tubes->volume ? 1 : 0;
  p.brick_shift = kTubeBrickShift;
  std::vector<LineSegment> tube_segments;
  const double px_per_t = 2.0 * cam.half_fov / cam.width;
  if (tubes) {
    p.tube_mono = tubes->style.mono ? 1 : 0;
    if (tubes->style.mono)
      for (int a = 0; a < 3; ++a) p.tube_rgb[a] = (*tubes->style.mono)[a];
    p.tube_per_t = static_cast<cl_float>(tubes->radius_px * px_per_t);
    p.tube_min = static_cast<cl_float>(0.5 * ds);
    p.tube_px_per_t = static_cast<cl_float>(px_per_t);
    tube_segments = line_segments(tubes->lines, [&](const Vec3& q) { return q - region.centre; });
  }
  const TubeScale tube_scale{0.0, p.tube_per_t, p.tube_min, 0.0, p.tube_px_per_t};
  const TubeColours tube_colour = tube_colours(tubes);
  const kernel_abi::Normalization tube_norm = tube_colour.norm;
  const cl::Buffer& tube_lut_buf = upload(*rt_, tube_lut_, tube_colour.lut);

  const kernel_abi::Normalization norm = normalization_arg(normalization, lut.size());
  const cl::Buffer& lut_buf = upload(*rt_, lut_, lut);
  const PreintegrationArgs pi =
      view.preintegrate ? preintegration_.bind(*rt_, reference_lut, ds, view.domain) : PreintegrationArgs{};
  p.inv_ds0 = pi.inv_ds0;
  cl::Kernel& march = march_.get(view.preintegrate);

  std::vector<float> rgba, depth;
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const ScalarBlock& block = *blocks[bi];
    proto::Tile empty;
    empty.canvas_width = static_cast<std::uint32_t>(cam.width);
    empty.canvas_height = static_cast<std::uint32_t>(cam.height);
    empty.encoding = fragment_encoding(wire);
    frame.error = block_shape_error(block, bi, "dome renderer");
    if (!frame.error.empty()) {
      frame.tiles.clear();
      return frame;
    }
    const BlockSpan span = block_span(grid, region, block.box);
    for (int a = 0; a < 3; ++a) {
      p.march_lo[a] = span.lo[a];
      p.march_hi[a] = span.hi[a];
      p.block_lo[a] = static_cast<cl_int>(block.box.lo[a]);
      p.block_n[a] = static_cast<cl_int>(block.box.n[a]);
    }
    const proto::PixelBox fp = span.inside ? dome_footprint(cam, span.world) : proto::PixelBox{};
    // The block's tube buckets, one per brick, in the local world frame: segments within reach
    // of the block's farthest sample (its far corner, or the clip radius).
    SegmentBuckets buckets;
    if (tubes && !fp.empty()) {
      double far = farthest_corner(span.world, cam.eye);
      if (cam.clip_radius > 0.0) far = std::min(far, cam.clip_radius);
      buckets = bucket_block_tubes(tube_segments, grid, block.box, region.centre, tube_scale, far, ds);
    }
    // Skipping as in the volume renderer; with tubes only for point samples, whose runs between
    // the tubes' events leave out those in transparent bricks. A block that draws nothing is
    // only scanned. Lines alone: |B| is not drawn, nothing is scanned.
    const bool skip = view.skip_empty && p.volume_on && (buckets.empty() || !view.preintegrate);
    if (scan_first_.size() < blocks.size()) scan_first_.resize(blocks.size(), 0);
    std::vector<std::uint8_t> flags;
    BlockScan scan;
    const bool classified =
        p.volume_on && scan_block_for_skipping(block, skip && rt_->host_memory && !fp.empty(), scan_first_[bi], kBrick,
                                               lut, normalization, host_threads_, scan, flags);
    frame.non_finite_cells += scan.non_finite;
    if (fp.empty()) {
      frame.tiles.push_back(std::move(empty));
      continue;
    }
    p.fx0 = static_cast<cl_int>(fp.x0);
    p.fy0 = static_cast<cl_int>(fp.y0);
    p.fw = static_cast<cl_int>(fp.width);
    p.fh = static_cast<cl_int>(fp.height);

    cl::Buffer field_in_place;
    const cl::Buffer& field_buf = block_input(*rt_, field_, block.data, field_in_place);
    const std::size_t n = static_cast<std::size_t>(fp.area());
    cl::Buffer& out_buf = grow(*rt_, out_, n * 4 * sizeof(float), CL_MEM_WRITE_ONLY);
    cl::Buffer& depth_buf = grow(*rt_, depth_, n * sizeof(float), CL_MEM_WRITE_ONLY);
    march.setArg(1, sizeof(norm), &norm);
    march.setArg(2, field_buf);
    march.setArg(3, lut_buf);
    march.setArg(4, out_buf);
    march.setArg(5, depth_buf);
    pi.set_args(march, 6, lut_buf);
    const std::array<int, 3> bricks = tube_bricks(block.box);
    for (int a = 0; a < 3; ++a) p.brick_n[a] = bricks[a];
    const std::size_t n_bricks = static_cast<std::size_t>(bricks[0]) * bricks[1] * bricks[2];
    cl::Buffer& brick_buf = grow(*rt_, bricks_, n_bricks * HELIO_BRICK_OCTANTS, CL_MEM_READ_WRITE);
    p.skip_empty = skip && block_skips(*rt_, classify_, field_buf, {p.block_n[0], p.block_n[1], p.block_n[2]}, kBrick,
                                       norm, lut_buf, brick_buf, scan, classified, lut, normalization, flags)
                       ? 1
                       : 0;
    p.brick_plane = 0;
    if (p.skip_empty && buckets.empty()) {
      // Jump reaches for every octant: the rays from an eye inside the box take all of them.
      const std::vector<std::uint8_t> reach = brick_octant_reach(flags, bricks);
      rt_->queue.enqueueWriteBuffer(brick_buf, CL_TRUE, 0, reach.size(), reach.data());
      p.brick_plane = static_cast<cl_int>(n_bricks);
    } else if (p.skip_empty && classified) {  // tubes: the runs read the flags alone
      rt_->queue.enqueueWriteBuffer(brick_buf, CL_TRUE, 0, n_bricks, flags.data());
    }
    march.setArg(15, brick_buf);
    p.tubes_on = !buckets.empty() ? 1 : 0;
    if (buckets.offsets.empty()) buckets.offsets.assign(2, 0);
    march.setArg(0, sizeof(p), &p);
    march.setArg(9, upload(*rt_, tube_segs_, buckets.segments));
    march.setArg(10, upload(*rt_, tube_offsets_, buckets.offsets));
    march.setArg(11, upload(*rt_, tube_items_, buckets.items));
    cl::Buffer strength_in_place;
    if (p.tubes_on && !p.tube_mono)
      march.setArg(12, block_input(*rt_, tube_strength_, tubes->strength[bi]->data, strength_in_place));
    else march.setArg(12, grow(*rt_, tube_strength_, 16, CL_MEM_READ_ONLY));
    march.setArg(13, tube_lut_buf);
    march.setArg(14, sizeof(tube_norm), &tube_norm);
    rt_->queue.enqueueNDRangeKernel(march, cl::NullRange, group_.global(fp.width, fp.height), group_.local());
    rgba.resize(4 * n);
    depth.resize(n);
    rt_->queue.enqueueReadBuffer(out_buf, CL_TRUE, 0, n * 4 * sizeof(float), rgba.data());
    rt_->queue.enqueueReadBuffer(depth_buf, CL_TRUE, 0, n * sizeof(float), depth.data());
    frame.tiles.push_back(build_abuffer_tile(rgba, depth, fp, empty.canvas_width, empty.canvas_height, empty.encoding));
  }
  return frame;
}

}  // namespace helio
