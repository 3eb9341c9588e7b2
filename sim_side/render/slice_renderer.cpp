#include "sim_side/render/slice_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "kernels/line_params.h"
#include "kernels/slice_params.h"
#include "sim_side/render/device/device_buffer.hpp"
#include "sim_side/render/device/kernel_args.hpp"
#include "sim_side/render/device_tile_builder.hpp"
#include "sim_side/render/tile_builder.hpp"

namespace helio {
namespace {

constexpr int kLineBucket = 8;  // pixels per bucket side

constexpr std::size_t kSliceRun = 16;  // HELIO_SLICE_RUN in kernels/slice2d.cl

kernel_abi::LineParams line_params(const SliceLineOverlay& lines) {
  kernel_abi::LineParams lp{};
  lp.mode = lines.kind == SliceLineKind::contours ? 0 : 1;
  lp.mono = lines.style.mono ? 1 : 0;
  lp.has_strength = lines.style.mono ? 0 : 1;
  if (lines.style.mono) {
    lp.mono_r = (*lines.style.mono)[0];
    lp.mono_g = (*lines.style.mono)[1];
    lp.mono_b = (*lines.style.mono)[2];
  }
  lp.half_width = static_cast<cl_float>(lines.style.half_width);
  if (lines.kind == SliceLineKind::contours && lines.flux) {
    const FluxFunction& f = *lines.flux;
    lp.psi_n0 = static_cast<cl_int>(f.grid.n[0]);
    lp.psi_n1 = static_cast<cl_int>(f.grid.n[1]);
    lp.bin = f.grid.bin;
    lp.fine0 = static_cast<cl_int>(f.grid.fine[0]);
    lp.fine1 = static_cast<cl_int>(f.grid.fine[1]);
    lp.levels = f.levels;
    lp.psi_min = static_cast<cl_float>(f.min);
    lp.psi_spacing = static_cast<cl_float>(f.spacing());
  }
  lp.bucket_size = kLineBucket;
  return lp;
}

cl_int map_code(AxisMap m) {
  switch (m) {
    case AxisMap::uniform: return 0;
    case AxisMap::log_radius: return 1;
    case AxisMap::quasi_theta: return 2;
  }
  return 0;
}

cl_int projection_code(DomeProjection p) {
  switch (p) {
    case DomeProjection::equidistant: return 0;
    case DomeProjection::gnomonic: return 1;
    case DomeProjection::stereographic: return 2;
    case DomeProjection::orthographic: return 3;
  }
  return 0;
}

bool is_meridional(SliceKind k) { return k == SliceKind::meridional || k == SliceKind::meridional_dome; }
// The meridional dome always shows the full disk.
bool mirrored(const SliceView& v) { return v.mirror || v.kind == SliceKind::meridional_dome; }

// The world window the frame's pixel grid spans (the meridional dome's disk is the square
// [-rim, rim]^2; the flat dome has no linear window).
Window frame_window(const SliceView& view) {
  if (view.kind == SliceKind::meridional_dome) return {{-view.rim_radius, -view.rim_radius}, {view.rim_radius, view.rim_radius}};
  return view.window;
}

kernel_abi::SliceParams make_params(const SliceView& view, const MetricGeometry& g) {
  kernel_abi::SliceParams p{};
  p.kind = static_cast<cl_int>(view.kind);
  p.mirror = mirrored(view) ? 1 : 0;
  p.projection = projection_code(view.projection);
  p.map0 = map_code(g.map[0]);
  p.map1 = map_code(g.map[1]);
  p.canvas_w = view.width;
  p.canvas_h = view.height;
  p.cells0 = static_cast<float>(g.cells[0]);
  p.cells1 = static_cast<float>(g.cells[1]);
  p.u_lo0 = static_cast<float>(g.u_lo[0]);
  p.u_lo1 = static_cast<float>(g.u_lo[1]);
  p.u_scale0 = static_cast<float>(g.cells[0] / (g.u_hi[0] - g.u_lo[0]));
  p.u_scale1 = static_cast<float>(g.cells[1] / (g.u_hi[1] - g.u_lo[1]));
  p.r0 = static_cast<float>(g.r0);
  p.h = static_cast<float>(g.h);
  if (is_meridional(view.kind)) {
    p.pole_lo = g.lo[1] == 0.0 ? 1 : 0;
    p.pole_hi = g.hi[1] == std::numbers::pi ? 1 : 0;
  }
  const Window w = frame_window(view);
  switch (view.kind) {
    case SliceKind::flat: {
      // Code coordinates are affine in the pixel centre; folding the window and the axis map
      // into one centre and step (in double) keeps float precision relative to the grid.
      const double s0 = g.cells[0] / (g.hi[0] - g.lo[0]), s1 = g.cells[1] / (g.hi[1] - g.lo[1]);
      p.mid0 = static_cast<float>((0.5 * (w.lo[0] + w.hi[0]) - g.lo[0]) * s0);
      p.step0 = static_cast<float>((w.hi[0] - w.lo[0]) / view.width * s0);
      p.mid1 = static_cast<float>((0.5 * (w.lo[1] + w.hi[1]) - g.lo[1]) * s1);
      p.step1 = static_cast<float>((w.hi[1] - w.lo[1]) / view.height * s1);
      break;
    }
    case SliceKind::meridional:
      p.mid0 = static_cast<float>(0.5 * (w.lo[0] + w.hi[0]));
      p.step0 = static_cast<float>((w.hi[0] - w.lo[0]) / view.width);
      p.mid1 = static_cast<float>(0.5 * (w.lo[1] + w.hi[1]));
      p.step1 = static_cast<float>((w.hi[1] - w.lo[1]) / view.height);
      break;
    case SliceKind::flat_dome: {
      const double s0 = g.cells[0] / (g.hi[0] - g.lo[0]), s1 = g.cells[1] / (g.hi[1] - g.lo[1]);
      const double half_fov = 0.5 * view.dome_fov * std::numbers::pi / 180.0;
      p.dome_c0 = static_cast<float>((view.dome_center[0] - g.lo[0]) * s0);
      p.dome_c1 = static_cast<float>((view.dome_center[1] - g.lo[1]) * s1);
      p.dome_scale0 = static_cast<float>(view.dome_radius * s0);
      p.dome_scale1 = static_cast<float>(view.dome_radius * s1);
      p.dome_half_fov = static_cast<float>(half_fov);
      p.dome_inv_p_rim = static_cast<float>(1.0 / dome_profile(view.projection, half_fov));
      break;
    }
    case SliceKind::meridional_dome:
      p.dome_scale0 = p.dome_scale1 = static_cast<float>(view.rim_radius);
      break;
  }
  return p;
}

// Pixels whose centres may fall in the world rectangle [a, b] of a linear window, with one
// pixel to spare on each side for rounding.
proto::PixelBox rect_pixels(const Window& w, int width, int height, const std::array<double, 2>& a,
                            const std::array<double, 2>& b) {
  const double dx = (w.hi[0] - w.lo[0]) / width, dy = (w.hi[1] - w.lo[1]) / height;
  auto clampi = [](double v, int hi) {
    if (!(v > 0.0)) return 0;  // also NaN
    return v >= hi ? hi : static_cast<int>(v);
  };
  const int x0 = clampi(std::floor((a[0] - w.lo[0]) / dx - 0.5) - 1.0, width);
  const int x1 = clampi(std::ceil((b[0] - w.lo[0]) / dx - 0.5) + 2.0, width);
  const int y0 = clampi(std::floor((w.hi[1] - b[1]) / dy - 0.5) - 1.0, height);
  const int y1 = clampi(std::ceil((w.hi[1] - a[1]) / dy - 0.5) + 2.0, height);
  if (x1 <= x0 || y1 <= y0) return {};
  return {static_cast<std::uint32_t>(x0), static_cast<std::uint32_t>(y0), static_cast<std::uint32_t>(x1 - x0),
          static_cast<std::uint32_t>(y1 - y0)};
}

// Inverse of the dome profile, saturating where the plane point lies beyond the rim.
double dome_profile_inverse(DomeProjection projection, double x) {
  switch (projection) {
    case DomeProjection::equidistant: return x;
    case DomeProjection::gnomonic: return std::atan(x);
    case DomeProjection::stereographic: return 2.0 * std::atan(x);
    case DomeProjection::orthographic: return x >= 1.0 ? 0.5 * std::numbers::pi : std::asin(x);
  }
  return x;
}

struct DiskPoint {
  double px, py;  // continuous pixel coordinates (centre of pixel i at i + 1/2)
};

// World point -> its place in the flat dome's frame, pulled onto the rim when outside the
// disk (a retraction, so the bounding box of a mapped outline still covers what is inside).
DiskPoint dome_forward(const SliceView& v, double x, double y) {
  const double half_fov = 0.5 * v.dome_fov * std::numbers::pi / 180.0;
  const double dx = x - v.dome_center[0], dy = y - v.dome_center[1];
  const double rho = std::hypot(dx, dy);
  double u = 0.0, w = 0.0;
  if (rho > 0.0) {
    const double psi = dome_profile_inverse(v.projection, rho * dome_profile(v.projection, half_fov) / v.dome_radius);
    const double q = std::min(1.0, psi / half_fov);
    u = q * dx / rho;
    w = q * dy / rho;
  }
  return {0.5 * (u + 1.0) * v.width, 0.5 * (1.0 - w) * v.height};
}

struct PixelBounds {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  void add(const DiskPoint& p) {
    x0 = std::min(x0, p.px);
    x1 = std::max(x1, p.px);
    y0 = std::min(y0, p.py);
    y1 = std::max(y1, p.py);
  }
};

// Traces the image of the world segment a-b, halving until neighbouring images lie within a
// pixel of each other, so the bounds miss the true curve by less than a pixel.
void trace_dome_edge(const SliceView& v, std::array<double, 2> a, std::array<double, 2> b, DiskPoint pa,
                     DiskPoint pb, int depth, PixelBounds& bounds) {
  bounds.add(pb);
  if (depth >= 24 || std::hypot(pa.px - pb.px, pa.py - pb.py) <= 1.0) return;
  const std::array<double, 2> m{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  const DiskPoint pm = dome_forward(v, m[0], m[1]);
  trace_dome_edge(v, a, m, pa, pm, depth + 1, bounds);
  trace_dome_edge(v, m, b, pm, pb, depth + 1, bounds);
}

proto::PixelBox dome_pixels(const SliceView& v, const std::array<double, 2>& a, const std::array<double, 2>& b) {
  // The forward map is a homeomorphism of the plane onto the disk (radial and monotone), so
  // the image of the rectangle is bounded by the image of its outline.
  const std::array<std::array<double, 2>, 4> corner{{{a[0], a[1]}, {b[0], a[1]}, {b[0], b[1]}, {a[0], b[1]}}};
  PixelBounds bounds;
  for (int k = 0; k < 4; ++k) {
    const auto& p = corner[k];
    const auto& q = corner[(k + 1) % 4];
    trace_dome_edge(v, p, q, dome_forward(v, p[0], p[1]), dome_forward(v, q[0], q[1]), 0, bounds);
  }
  auto clampi = [](double x, int hi) {
    if (!(x > 0.0)) return 0;
    return x >= hi ? hi : static_cast<int>(x);
  };
  const int x0 = clampi(std::floor(bounds.x0 - 0.5) - 2.0, v.width), x1 = clampi(std::ceil(bounds.x1 - 0.5) + 3.0, v.width);
  const int y0 = clampi(std::floor(bounds.y0 - 0.5) - 2.0, v.height), y1 = clampi(std::ceil(bounds.y1 - 0.5) + 3.0, v.height);
  if (x1 <= x0 || y1 <= y0) return {};
  return {static_cast<std::uint32_t>(x0), static_cast<std::uint32_t>(y0), static_cast<std::uint32_t>(x1 - x0),
          static_cast<std::uint32_t>(y1 - y0)};
}

void check_inputs(const SliceView& view, const MetricGeometry& grid, std::span<const ScalarBlock* const> blocks,
                  std::span<const Rgba> lut, std::span<const std::uint32_t> order_positions) {
  if (grid.dim != 2) throw std::invalid_argument("render_slice: the grid is " + std::to_string(grid.dim) + "D, not 2D");
  if (view.width <= 0 || view.height <= 0 || view.width > static_cast<int>(proto::kMaxCanvasSide) ||
      view.height > static_cast<int>(proto::kMaxCanvasSide))
    throw std::invalid_argument("render_slice: frame of " + std::to_string(view.width) + " x " +
                                std::to_string(view.height) + " pixels");
  if (is_meridional(view.kind) != is_spherical_type(grid.metric))
    throw std::invalid_argument(std::string("render_slice: view and ") + metric_name(grid.metric) + " grid disagree");
  if (lut.size() < 2) throw std::invalid_argument("render_slice: the LUT needs at least 2 entries");
  if (order_positions.size() != blocks.size())
    throw std::invalid_argument("render_slice: " + std::to_string(order_positions.size()) + " order positions for " +
                                std::to_string(blocks.size()) + " blocks");
  for (const ScalarBlock* b : blocks) {
    if (b == nullptr || b->dim != 2 || b->box.n[2] != 1 || b->box.n[0] < 1 || b->box.n[1] < 1 ||
        b->data.size() != static_cast<std::size_t>((b->box.n[0] + 2) * (b->box.n[1] + 2)))
      throw std::invalid_argument("render_slice: a block is not a 2D ScalarBlock with one ghost layer");
    for (int a = 0; a < 2; ++a)
      if (b->box.lo[a] < 0 || static_cast<double>(b->box.lo[a] + b->box.n[a]) > grid.cells[a])
        throw std::invalid_argument("render_slice: a block leaves the grid on axis " + std::to_string(a + 1));
  }
}

// Work-items per footprint row: a run of kSliceRun pixels each for the flat kernels, else one
// per pixel.
std::size_t items_per_row(const proto::PixelBox& fp, bool flat) {
  return flat ? (fp.width + kSliceRun - 1) / kSliceRun : fp.width;
}

// Non-finite flags of a footprint: a byte per pixel, or a count per run of the direct kernels.
std::size_t flag_count(const proto::PixelBox& fp, bool flat, bool direct) {
  return (direct ? items_per_row(fp, flat) : std::size_t{fp.width}) * fp.height;
}

// The arguments the slice and the field-line kernels share: the frame, the block, the footprint.
void set_frame_args(cl::Kernel& k, const kernel_abi::SliceParams& params, const kernel_abi::SliceBlock& block,
                    const proto::PixelBox& fp) {
  k.setArg(0, sizeof(params), &params);
  k.setArg(1, sizeof(block), &block);
  k.setArg(2, static_cast<cl_int>(fp.x0));
  k.setArg(3, static_cast<cl_int>(fp.y0));
  k.setArg(4, static_cast<cl_int>(fp.width));
  k.setArg(5, static_cast<cl_int>(fp.height));
}

}  // namespace

proto::PixelBox slice_footprint(const SliceView& view, const MetricGeometry& grid, const CellBox& box) {
  std::array<double, 2> a{}, b{};
  for (int i = 0; i < 2; ++i) {
    a[i] = physical_from_code(grid, i, static_cast<double>(box.lo[i]));
    b[i] = physical_from_code(grid, i, static_cast<double>(box.lo[i] + box.n[i]));
  }
  switch (view.kind) {
    case SliceKind::flat: return rect_pixels(view.window, view.width, view.height, a, b);
    case SliceKind::flat_dome: return dome_pixels(view, a, b);
    case SliceKind::meridional:
    case SliceKind::meridional_dome: {
      const Window wedge = wedge_bounding_box(std::max(0.0, a[0]), b[0], std::clamp(a[1], 0.0, std::numbers::pi),
                                              std::clamp(b[1], 0.0, std::numbers::pi), mirrored(view));
      return rect_pixels(frame_window(view), view.width, view.height, wedge.lo, wedge.hi);
    }
  }
  return {};
}

SliceRenderResult render_slice(OpenClRuntime& cl, const SliceView& view, const MetricGeometry& grid,
                               std::span<const ScalarBlock* const> blocks, std::span<const Rgba> lut,
                               const ValueNormalization& norm, WireFormat wire,
                               std::span<const std::uint32_t> order_positions, const SliceLineOverlay* lines,
                               SliceBuffers* kept) {
  check_inputs(view, grid, blocks, lut, order_positions);
  if (lines && !lines->style.mono && lines->strength.size() != blocks.size())
    throw std::invalid_argument("render_slice: the line colour needs one strength block per block");
  if (lines && !lines->style.mono && lines->style.lut.size() < 2)
    throw std::invalid_argument("render_slice: the line LUT needs at least 2 entries");
  if (lines && lines->kind == SliceLineKind::contours && !lines->flux)
    throw std::invalid_argument("render_slice: contours without a flux function");
  const bool heatmap = !lines || lines->heatmap;
  SliceRenderResult result;
  result.tiles.resize(blocks.size());
  const proto::PixelEncoding encoding = wire_encoding(wire);
  const auto width = static_cast<std::uint32_t>(view.width), height = static_cast<std::uint32_t>(view.height);

  const kernel_abi::SliceParams params = make_params(view, grid);
  const kernel_abi::Normalization narg = normalization_arg(norm, lut.size());
  std::vector<proto::PixelBox> footprints(blocks.size());
  bool any = false;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    footprints[i] = slice_footprint(view, grid, blocks[i]->box);
    any = any || !footprints[i].empty();
  }
  // The wire's codes straight from the slice kernel (no float image, no encoding pass): a
  // flat map on a linear scale with nothing drawn over it, on a little-endian device (the
  // kernels pack each pixel's code into one integer).
  const bool flat = view.kind == SliceKind::flat && !norm.log;
  const bool direct = heatmap && !lines && flat &&
                      (encoding == proto::PixelEncoding::rgba8 || encoding == proto::PixelEncoding::rgba16f) &&
                      cl.device.getInfo<CL_DEVICE_ENDIAN_LITTLE>();
  const std::size_t bpp = proto::bytes_per_pixel(encoding);
  SliceBuffers local;
  SliceBuffers& buffers = kept ? *kept : local;
  if (buffers.out.size() < blocks.size()) {
    buffers.field.resize(blocks.size());
    buffers.out.resize(blocks.size());
    buffers.flags.resize(blocks.size());
    buffers.encoded.resize(blocks.size());
  }
  if (any) {
    const cl::Program& program = cl.program("slice2d");
    // The flat map on a linear scale has a kernel of its own that PoCL vectorizes; a
    // work-item of it paints a run of kSliceRun pixels along a row. Without lines to draw
    // over the colours it writes the wire's codes itself (`direct`).
    cl::Kernel kernel(program, !flat    ? "slice2d"
                               : direct ? (encoding == proto::PixelEncoding::rgba8 ? "slice2d_flat_rgba8"
                                                                                   : "slice2d_flat_rgba16f")
                                        : "slice2d_flat");
    std::optional<cl::Kernel> line_kernel;
    cl::Buffer lut_buffer = upload_once(cl, lut_floats(lut));
    kernel_abi::LineParams lp{};
    kernel_abi::Normalization line_norm{};
    std::optional<cl::Buffer> line_lut, psi;
    if (lines) {
      line_kernel.emplace(cl.program("fieldlines2d"), "fieldlines2d");
      lp = line_params(*lines);
      const ValueNormalization& ln = lines->style.norm;
      line_norm = normalization_arg(ln, std::max<std::size_t>(2, lines->style.lut.size()));
      std::vector<float> lf = lut_floats(lines->style.lut);
      if (lf.empty()) lf.assign(8, 0.0f);
      line_lut = upload_once(cl, lf);
      std::vector<float> psi_f;
      if (lines->kind == SliceLineKind::contours)
        for (double v : lines->flux->psi) psi_f.push_back(static_cast<float>(v));
      psi = upload_once(cl, psi_f);
    }
    std::vector<cl::Buffer> keep;  // device buffers must outlive the queued work
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const proto::PixelBox& fp = footprints[i];
      if (fp.empty()) continue;
      const ScalarBlock& block = *blocks[i];
      const kernel_abi::SliceBlock barg{static_cast<cl_int>(block.box.lo[0]), static_cast<cl_int>(block.box.lo[1]),
                               static_cast<cl_int>(block.box.n[0]), static_cast<cl_int>(block.box.n[1])};
      const std::size_t out_bytes = (direct ? bpp : 4 * sizeof(float)) * static_cast<std::size_t>(fp.area());
      cl::Buffer& out = grow(cl, direct ? buffers.encoded[i] : buffers.out[i], out_bytes, CL_MEM_READ_WRITE);
      if (heatmap) {
        cl::Buffer in_place;
        const cl::Buffer& field = block_input(cl, buffers.field[i], block.data, in_place);
        set_frame_args(kernel, params, barg, fp);
        kernel.setArg(6, field);
        kernel.setArg(7, lut_buffer);
        kernel.setArg(8, sizeof(narg), &narg);
        kernel.setArg(9, out);
        cl::Buffer& flag_buffer = grow(cl, buffers.flags[i], flag_count(fp, flat, direct), CL_MEM_READ_WRITE);
        kernel.setArg(10, flag_buffer);
        cl.queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(items_per_row(fp, flat), fp.height));
        if (in_place()) keep.push_back(std::move(in_place));
      } else {
        cl.queue.enqueueFillBuffer(out, 0.0f, 0, out_bytes);
      }
      if (lines) {
        kernel_abi::LineParams blp = lp;
        SegmentBuckets buckets;
        if (lines->kind == SliceLineKind::segments) {
          BucketGrid g;
          g.origin = {static_cast<double>(fp.x0), static_cast<double>(fp.y0), 0.0};
          g.cell = {kLineBucket, kLineBucket, 1.0};
          g.n = {static_cast<int>((fp.width + kLineBucket - 1) / kLineBucket),
                 static_cast<int>((fp.height + kLineBucket - 1) / kLineBucket), 1};
          const double m = lines->style.half_width + 1.0;
          buckets = bucket_segments(lines->segments, g, {m, m, 0.0});
          blp.bucket_x0 = static_cast<cl_int>(fp.x0);
          blp.bucket_y0 = static_cast<cl_int>(fp.y0);
          blp.bucket_nx = g.n[0];
          blp.bucket_ny = g.n[1];
        }
        cl::Buffer strength = lines->style.mono ? upload_once(cl, std::vector<float>{})
                                                : upload_once(cl, lines->strength[i]->data);
        cl::Buffer segs = upload_once(cl, buckets.segments);
        cl::Buffer offs = upload_once(cl, buckets.offsets);
        cl::Buffer items = upload_once(cl, buckets.items);
        cl::Kernel& lk = *line_kernel;
        set_frame_args(lk, params, barg, fp);
        lk.setArg(6, sizeof(blp), &blp);
        lk.setArg(7, strength);
        lk.setArg(8, *line_lut);
        lk.setArg(9, sizeof(line_norm), &line_norm);
        lk.setArg(10, *psi);
        lk.setArg(11, segs);
        lk.setArg(12, offs);
        lk.setArg(13, items);
        lk.setArg(14, out);
        cl.queue.enqueueNDRangeKernel(lk, cl::NullRange, cl::NDRange(fp.width, fp.height));
        for (cl::Buffer* b : {&strength, &segs, &offs, &items}) keep.push_back(std::move(*b));
      }
    }
    cl.queue.finish();
  }
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (footprints[i].empty()) {
      result.tiles[i].canvas_width = width;
      result.tiles[i].canvas_height = height;
      result.tiles[i].encoding = encoding;
    } else {
      // Read in place where the device works in host memory (a copy elsewhere).
      const proto::PixelBox& fp = footprints[i];
      if (heatmap) {  // non-finite painted pixels
        const Mapped<cl_uchar> flags(cl.queue, buffers.flags[i].buffer, flag_count(fp, flat, direct));
        for (cl_uchar x : flags.values()) result.non_finite += x;
      }
      if (direct) {
        const Mapped<std::uint8_t> codes(cl.queue, buffers.encoded[i].buffer, bpp * fp.area());
        result.tiles[i] = tile_from_codes(codes.values().data(), fp, width, height, encoding);
      } else {
        result.tiles[i] = build_tile_on_device(cl, buffers.out[i].buffer, fp, width, height, encoding,
                                               buffers.encoded[i]);
      }
    }
    result.tiles[i].order_position = order_positions[i];
  }
  return result;
}

std::size_t device_bytes(const SliceBuffers& b) {
  std::size_t n = 0;
  for (const auto* v : {&b.field, &b.out, &b.flags, &b.encoded})
    for (const DeviceBuffer& d : *v) n += d.bytes;
  return n;
}

}  // namespace helio
