#include "sim_side/render/volume_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kernels/march_params.h"
#include "sim_side/fieldlines/fieldline_segments.hpp"
#include "sim_side/render/brick_classification.hpp"
#include "sim_side/render/depth_tiles.hpp"
#include "sim_side/render/device_tile_builder.hpp"
#include "sim_side/render/device/kernel_args.hpp"
#include "sim_side/render/march_frame.hpp"
#include "sim_side/render/tile_builder.hpp"
#include "sim_side/render/tube_buckets.hpp"

namespace helio {
namespace {

constexpr int kBrickShift = kTubeBrickShift;  // the classification's bricks are the buckets'
constexpr int kBrick = 1 << kBrickShift;     // cells per brick edge
// Extra footprint margin for the spine: a tube reaches spine_width / 2 px beyond the box
// silhouette on axis, a little more off axis in perspective.
int spine_margin(const VolumeView& v) { return v.spine ? static_cast<int>(std::ceil(v.spine_width)) + 1 : 0; }

// Footprint of a world box: its projected corners' bounding rectangle with `margin` pixels,
// clipped to the image; the whole image when a perspective corner is not in front of the eye.
proto::PixelBox footprint(const Camera& cam, const Box& b, int margin) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  bool whole = false;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{(c & 1) ? b.hi[0] : b.lo[0], (c & 2) ? b.hi[1] : b.lo[1], (c & 4) ? b.hi[2] : b.lo[2]};
    const Projection pr = project(cam, p);
    if (cam.mode == CameraMode::perspective && !pr.in_front) {
      whole = true;
      break;
    }
    x0 = std::min(x0, pr.px);
    x1 = std::max(x1, pr.px);
    y0 = std::min(y0, pr.py);
    y1 = std::max(y1, pr.py);
  }
  if (whole) return {0, 0, static_cast<std::uint32_t>(cam.width), static_cast<std::uint32_t>(cam.height)};
  auto clip = [](double v, int hi) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi))); };
  const int ix0 = clip(std::floor(x0) - margin, cam.width), ix1 = clip(std::ceil(x1) + margin, cam.width);
  const int iy0 = clip(std::floor(y0) - margin, cam.height), iy1 = clip(std::ceil(y1) + margin, cam.height);
  if (ix1 <= ix0 || iy1 <= iy0) return {};
  return {static_cast<std::uint32_t>(ix0), static_cast<std::uint32_t>(iy0), static_cast<std::uint32_t>(ix1 - ix0),
          static_cast<std::uint32_t>(iy1 - iy0)};
}

}  // namespace

VolumeRenderer::VolumeRenderer(OpenClRuntime& runtime) : rt_(&runtime), march_(runtime, "raymarch", "raymarch") {
  classify_ = make_brick_classifier(rt_->program("raymarch", exact_division_options(rt_->device)));
  group_ = image_work_group(march_.point(), rt_->device);
  host_threads_ = host_pass_threads(*rt_);
}

std::size_t VolumeRenderer::device_bytes() const {
  std::size_t n = 0;
  for (const DeviceBuffer* b : {&field_, &lut_, &bricks_, &out_, &encoded_, &depth_tiles_, &tube_segs_, &tube_offsets_,
                                &tube_items_, &tube_strength_, &tube_lut_})
    n += b->bytes;
  return n + helio::device_bytes(classify_) + preintegration_.device_bytes();
}

VolumeFrame VolumeRenderer::render(const VolumeView& view, const MetricGeometry& grid,
                                   std::span<const ScalarBlock* const> blocks,
                                   std::span<const Rgba> reference_lut,
                                   const ValueNormalization& normalization, WireFormat wire,
                                   std::span<const std::uint32_t> order_positions, const VolumeTubes* tubes) {
  VolumeFrame frame;
  if (tubes && !tubes->style.mono && (tubes->strength.size() != blocks.size() || tubes->style.lut.size() < 2)) {
    frame.error = "volume renderer: tubes coloured by |field| need one strength block per block and a LUT";
    return frame;
  }
  const Camera& cam = view.camera;
  if (const auto e = volume_view_error(view, grid)) {
    frame.error = e->key + ": " + e->message;
    return frame;
  }
  if (blocks.size() != order_positions.size()) {
    frame.error = "volume renderer: one order position per block is required";
    return frame;
  }
  frame.error = lut_error(reference_lut);
  if (!frame.error.empty()) return frame;
  const double ds = volume_step(view);
  // With pre-integration the brick classification tests the LUT the table was made from, so
  // skipping still changes no bit.
  const std::vector<Rgba> lut = frame_lut(reference_lut, ds, view.domain, view.preintegrate);

  // Frame-wide parameters, shared by every block bit for bit.
  kernel_abi::MarchParams p{};
  const MarchRegion region = march_region(grid, view.region);
  const Vec3& centre = region.centre;
  put3(p.eye, cam.eye - centre);
  put3(p.right, cam.right);
  put3(p.up, cam.up);
  put3(p.fwd, cam.forward);
  for (int a = 0; a < 3; ++a) {
    p.inv_h[a] = region.inv_h[a];
    p.centre_code[a] = region.centre_code[a];
    p.region_lo[a] = static_cast<cl_float>(region.lo_code[a]);
    p.region_hi[a] = static_cast<cl_float>(region.hi_code[a]);
    p.edge_lo[a] = static_cast<cl_float>(view.region.lo[a] - centre[a]);
    p.edge_hi[a] = static_cast<cl_float>(view.region.hi[a] - centre[a]);
  }
  const double aspect = static_cast<double>(cam.width) / cam.height;
  p.ortho_height = static_cast<cl_float>(cam.ortho_height);
  p.tan_half_fov = static_cast<cl_float>(cam.tan_half_fov);
  p.aspect = static_cast<cl_float>(aspect);
  p.ds = static_cast<cl_float>(ds);
  p.early_term = static_cast<cl_float>(view.early_term_alpha);
  p.perspective = cam.mode == CameraMode::perspective ? 1 : 0;
  // Tube radius spine_width / 2 pixels, a pixel being the world size of one image row at the
  // hit depth: ortho_height / height, or t * 2 tan(fov / 2) / height in perspective.
  p.spine_radius = static_cast<cl_float>(p.perspective ? view.spine_width * cam.tan_half_fov / cam.height
                                                       : 0.5 * view.spine_width * cam.ortho_height / cam.height);
  const auto spine_rgb = spine_colour(view.background);
  for (int a = 0; a < 3; ++a) p.spine_rgb[a] = spine_rgb[a];
  p.spine_on = view.spine ? 1 : 0;
  p.skip_empty = view.skip_empty ? 1 : 0;
  p.width = cam.width;
  p.height = cam.height;
  p.brick_shift = kBrickShift;
  const bool volume_on = !tubes || tubes->volume;
  p.volume_on = volume_on ? 1 : 0;
  if (!volume_on) p.skip_empty = 1;  // no volume: only the bricks with tubes are visited
  // Tubes: the world radius of radius_px pixels at the depth t, never under half a step.
  std::vector<LineSegment> tube_segments;
  if (tubes) {
    p.tube_mono = tubes->style.mono ? 1 : 0;
    if (tubes->style.mono)
      for (int a = 0; a < 3; ++a) p.tube_rgb[a] = (*tubes->style.mono)[a];
    if (p.perspective) p.tube_per_t = static_cast<cl_float>(tubes->radius_px * 2.0 * cam.tan_half_fov / cam.height);
    else p.tube_radius = static_cast<cl_float>(tubes->radius_px * cam.ortho_height / cam.height);
    p.tube_min = static_cast<cl_float>(0.5 * ds);
    if (p.perspective) p.tube_px_per_t = static_cast<cl_float>(2.0 * cam.tan_half_fov / cam.height);
    else p.tube_px0 = static_cast<cl_float>(cam.ortho_height / cam.height);
    tube_segments = line_segments(tubes->lines, [&](const Vec3& q) { return q - centre; });
  }
  const TubeScale tube_scale{p.tube_radius, p.tube_per_t, p.tube_min, p.tube_px0, p.tube_px_per_t};
  const TubeColours tube_colour = tube_colours(tubes);
  const kernel_abi::Normalization tube_norm = tube_colour.norm;
  const cl::Buffer& tube_lut_buf = upload(*rt_, tube_lut_, tube_colour.lut);

  const kernel_abi::Normalization norm = normalization_arg(normalization, lut.size());
  const cl::Buffer& lut_buf = upload(*rt_, lut_, lut);
  const PreintegrationArgs pi =
      view.preintegrate ? preintegration_.bind(*rt_, reference_lut, ds, view.domain) : PreintegrationArgs{};
  p.inv_ds0 = pi.inv_ds0;
  // Tubes need the brick walk's build (raymarch.cl); a volume alone takes the one without it.
  cl::Kernel& march = march_.get(view.preintegrate, view.shading, tubes != nullptr);
  p.ambient = static_cast<cl_float>(view.ambient);
  p.diffuse = static_cast<cl_float>(view.diffuse);
  p.specular = static_cast<cl_float>(view.specular);
  p.shininess = static_cast<cl_float>(view.shininess);

  const proto::PixelEncoding encoding = wire_encoding(wire);
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const ScalarBlock& block = *blocks[bi];
    proto::Tile tile;
    tile.order_position = order_positions[bi];
    tile.canvas_width = static_cast<std::uint32_t>(cam.width);
    tile.canvas_height = static_cast<std::uint32_t>(cam.height);
    tile.encoding = encoding;
    frame.error = block_shape_error(block, bi, "volume renderer");
    if (!frame.error.empty()) {
      frame.tiles.clear();
      return frame;
    }
    const BlockSpan span = block_span(grid, region, block.box);
    const Box& march_world = span.world;
    for (int a = 0; a < 3; ++a) {
      p.march_lo[a] = span.lo[a];
      p.march_hi[a] = span.hi[a];
      p.block_lo[a] = static_cast<cl_int>(block.box.lo[a]);
      p.block_n[a] = static_cast<cl_int>(block.box.n[a]);
      p.brick_n[a] = static_cast<cl_int>((block.box.n[a] + kBrick - 1) / kBrick);
    }
    const proto::PixelBox fp = span.inside ? footprint(cam, march_world, 1 + spine_margin(view)) : proto::PixelBox{};
    // On a host-memory device the brick flags come from the host, in the pass that scans the
    // block; otherwise the block is scanned here and classified by the device below. A block
    // that draws nothing is only scanned (its non-finite cells are counted all the same).
    if (scan_first_.size() < blocks.size()) scan_first_.resize(blocks.size(), 0);
    std::vector<std::uint8_t> flags;
    BlockScan scan;
    const bool classified =
        volume_on && scan_block_for_skipping(block, view.skip_empty && rt_->host_memory && !fp.empty(),
                                             scan_first_[bi], kBrick, lut, normalization, host_threads_, scan, flags);
    frame.non_finite_cells += scan.non_finite;
    if (fp.empty()) {
      frame.tiles.push_back(std::move(tile));  // outside the region or the image: header only
      continue;
    }
    p.fx0 = static_cast<cl_int>(fp.x0);
    p.fy0 = static_cast<cl_int>(fp.y0);
    p.fw = static_cast<cl_int>(fp.width);
    p.fh = static_cast<cl_int>(fp.height);

    cl::Buffer field_in_place;
    const cl::Buffer& field_buf = block_input(*rt_, field_, block.data, field_in_place);
    const std::size_t n_bricks = static_cast<std::size_t>(p.brick_n[0]) * p.brick_n[1] * p.brick_n[2];
    cl::Buffer& brick_buf = grow(*rt_, bricks_, n_bricks * HELIO_BRICK_OCTANTS, CL_MEM_READ_WRITE);
    p.brick_plane = 0;
    p.depth_tiles_x = 0;
    if (!volume_on) {
      rt_->queue.enqueueFillBuffer(brick_buf, cl_uchar{HELIO_BRICK_TRANSPARENT}, 0, n_bricks);
    } else if (view.skip_empty) {
      // A block with no transparent brick is marched as one span, without the brick walk:
      // the walk cost about 40% of the march on a dense field (docs/PERFORMANCE.md, "Skipping
      // on dense fields"), and skipping changes no bit, so the tile is the same either way.
      p.skip_empty = block_skips(*rt_, classify_, field_buf, {p.block_n[0], p.block_n[1], p.block_n[2]}, kBrick, norm,
                                 lut_buf, brick_buf, scan, classified, lut, normalization, flags)
                         ? 1
                         : 0;
      if (p.skip_empty && !tubes && !view.preintegrate) {
        // Point samples: each ray takes its tile's stretches (depth_tiles.hpp) and walks no
        // brick, so the kernel reads no flag.
        const DepthTiles tiles = depth_tiles(p, flags);
        upload(*rt_, depth_tiles_, tiles.bounds);
        p.depth_tiles_x = tiles.nx;
        for (int a = 0; a < 3; ++a) {
          p.visible_lo[a] = tiles.box_lo[a];
          p.visible_hi[a] = tiles.box_hi[a];
        }
      } else if (p.skip_empty && !tubes) {
        // Pre-integrated segments are cut at the block's faces, so their rays walk the block's
        // whole interval (a segment that ends in a visible brick starts in the brick before).
        // The flags get jump reaches, one plane per octant of ray directions
        // (brick_octant_reach), so the walk crosses a stretch of one kind a cube of bricks at a
        // time rather than brick by brick.
        const std::vector<std::uint8_t> reach =
            brick_octant_reach(flags, {p.brick_n[0], p.brick_n[1], p.brick_n[2]}, ray_octants(p));
        rt_->queue.enqueueWriteBuffer(brick_buf, CL_TRUE, 0, reach.size(), reach.data());
        p.brick_plane = static_cast<cl_int>(n_bricks);
      } else if (p.skip_empty && classified) {  // tubes: every brick is walked, to meet their buckets
        rt_->queue.enqueueWriteBuffer(brick_buf, CL_TRUE, 0, n_bricks, flags.data());
      }
    }
    const std::size_t out_bytes = static_cast<std::size_t>(fp.area()) * 4 * sizeof(float);
    cl::Buffer& out_buf = grow(*rt_, out_, out_bytes, CL_MEM_WRITE_ONLY);
    march.setArg(0, sizeof(p), &p);
    march.setArg(1, sizeof(norm), &norm);
    march.setArg(2, field_buf);
    march.setArg(3, lut_buf);
    march.setArg(4, brick_buf);
    march.setArg(5, out_buf);
    // The block's tube buckets: one per brick, in the local world frame.
    SegmentBuckets buckets;
    if (tubes)
      buckets = bucket_block_tubes(tube_segments, grid, block.box, centre, tube_scale,
                                   farthest_corner(march_world, cam.eye), ds);
    p.tubes_on = !buckets.empty() ? 1 : 0;
    march.setArg(0, sizeof(p), &p);
    march.setArg(6, upload(*rt_, tube_segs_, buckets.segments));
    march.setArg(7, upload(*rt_, tube_offsets_, buckets.offsets));
    march.setArg(8, upload(*rt_, tube_items_, buckets.items));
    cl::Buffer strength_in_place;
    if (p.tubes_on && !p.tube_mono) march.setArg(9, block_input(*rt_, tube_strength_, tubes->strength[bi]->data, strength_in_place));
    else march.setArg(9, grow(*rt_, tube_strength_, 16, CL_MEM_READ_ONLY));
    march.setArg(10, tube_lut_buf);
    march.setArg(11, sizeof(tube_norm), &tube_norm);
    pi.set_args(march, 12, lut_buf);
    march.setArg(15, p.depth_tiles_x > 0 ? depth_tiles_.buffer : lut_buf);  // unread without tiles
    rt_->queue.enqueueNDRangeKernel(march, cl::NullRange, group_.global(fp.width, fp.height), group_.local());
    // Encoded on the device: only the wire's bytes come back.
    proto::Tile built = build_tile_on_device(*rt_, out_buf, fp, tile.canvas_width, tile.canvas_height, encoding, encoded_);
    built.order_position = tile.order_position;
    frame.tiles.push_back(std::move(built));
  }
  return frame;
}

}  // namespace helio
