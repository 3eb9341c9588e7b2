#include "sim_side/dome_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "proto/abuffer_codec.hpp"
#include "sim_side/dome_footprint.hpp"
#include "sim_side/tile_builder.hpp"

namespace helio {
namespace {

// Mirrors DomeParams in kernels/dome.cl field by field (4-byte scalars only).
struct DomeParams {
  cl_float eye[3], zenith[3], right[3], up[3];
  cl_float inv_h[3];
  cl_float centre_code[3];
  cl_float march_lo[3], march_hi[3];
  cl_float half_fov;
  cl_float t_clip;
  cl_float ds;
  cl_float early_term;
  cl_int k_clip;
  cl_int width, height;
  cl_int fx0, fy0, fw, fh;
  cl_int block_lo[3], block_n[3];
};
static_assert(sizeof(DomeParams) == 41 * 4, "DomeParams must match kernels/dome.cl");

struct ClNormalization {
  cl_float offset, scale;
  cl_int log_scale, n_lut;
};

// Lattice indices are carried as float in the kernel: keep them exact.
constexpr double kMaxLatticeIndex = 16777216.0;  // 2^24

void put3(cl_float* dst, const Vec3& v) {
  for (int a = 0; a < 3; ++a) dst[a] = static_cast<cl_float>(v[a]);
}


// Farthest distance from the eye to the region (a corner), bounding every ray's reach.
double farthest_corner(const Vec3& eye, const Box& r) {
  double t = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{(c & 1) ? r.hi[0] : r.lo[0], (c & 2) ? r.hi[1] : r.lo[1], (c & 4) ? r.hi[2] : r.lo[2]};
    t = std::max(t, norm(p - eye));
  }
  return t;
}

}  // namespace

std::int64_t clip_steps(const DomeView& view, double ds) {
  const double r = view.camera.clip_radius;
  if (!(r > 0.0)) return std::numeric_limits<cl_int>::max();
  if (!(view.step_size > 0.0)) return view.samples;
  // First k with k * ds >= r, decided by the product itself.
  auto k = static_cast<std::int64_t>(std::ceil(r / ds));
  while (k > 0 && static_cast<double>(k - 1) * ds >= r) --k;
  while (static_cast<double>(k) * ds < r) ++k;
  return k;
}

DomeView make_dome_view(const RenderConfig& render, const DomeCamera& camera, const Box& region, const Box& domain) {
  DomeView v;
  v.camera = camera;
  v.region = region;
  v.domain = domain;
  v.samples = render.volume.samples;
  v.step_size = render.volume.step_size;
  v.early_term_alpha = render.volume.early_term_alpha;
  return v;
}

double dome_step(const DomeView& view) {
  if (view.step_size > 0.0) return view.step_size;
  if (view.samples <= 0) return 0.0;
  const double across = view.camera.clip_radius > 0.0 ? view.camera.clip_radius : box_diagonal(view.region);
  return across / view.samples;
}

proto::PixelEncoding fragment_encoding(WireFormat wire) {
  return wire == WireFormat::rgba16f ? proto::PixelEncoding::abuffer16f : proto::PixelEncoding::abuffer;
}

proto::Tile build_abuffer_tile(std::span<const float> rgba, std::span<const float> depth,
                               const proto::PixelBox& footprint, std::uint32_t canvas_width,
                               std::uint32_t canvas_height, proto::PixelEncoding encoding) {
  if (!proto::is_fragment_encoding(encoding))
    throw std::invalid_argument(std::string("build_abuffer_tile: ") + proto::to_string(encoding) +
                                " is not a fragment encoding");
  if (rgba.size() != 4 * footprint.area() || depth.size() != footprint.area())
    throw std::invalid_argument("build_abuffer_tile: " + std::to_string(rgba.size()) + " colour floats and " +
                                std::to_string(depth.size()) + " depths for a footprint of " +
                                std::to_string(footprint.area()) + " pixels");
  proto::Tile tile;
  tile.canvas_width = canvas_width;
  tile.canvas_height = canvas_height;
  tile.encoding = encoding;
  const proto::PixelBox box = tight_box(rgba, footprint);
  if (box.empty()) return tile;
  tile.box = box;
  std::vector<float> c(4 * static_cast<std::size_t>(box.area())), d(static_cast<std::size_t>(box.area()));
  for (std::uint32_t y = 0; y < box.height; ++y) {
    const std::size_t src = (std::size_t{box.y0 - footprint.y0} + y) * footprint.width + (box.x0 - footprint.x0);
    std::copy_n(rgba.data() + 4 * src, 4 * std::size_t{box.width}, c.data() + 4 * std::size_t{y} * box.width);
    std::copy_n(depth.data() + src, std::size_t{box.width}, d.data() + std::size_t{y} * box.width);
  }
  proto::encode_abuffer_pixels(c.data(), d.data(), box.area(), encoding, tile.pixels);
  return tile;
}

DomeRenderer::DomeRenderer(OpenClRuntime& runtime) : rt_(&runtime) {
  const cl::Program& prog = rt_->program("dome", exact_division_options(rt_->device));
  march_ = cl::Kernel(prog, "dome");
}

cl::Buffer& DomeRenderer::buffer(DeviceBuffer& b, std::size_t bytes, cl_mem_flags flags) {
  bytes = std::max<std::size_t>(bytes, 16);
  if (b.bytes < bytes) {
    b.buffer = cl::Buffer(rt_->context, flags, bytes);
    b.bytes = bytes;
  }
  return b.buffer;
}

DomeFrame DomeRenderer::render(const DomeView& view, const MetricGeometry& grid,
                               std::span<const ScalarBlock* const> blocks, std::span<const Rgba> reference_lut,
                               const ValueNormalization& normalization, WireFormat wire) {
  DomeFrame frame;
  const DomeCamera& cam = view.camera;
  if (grid.dim != 3 || grid.metric != Metric::minkowski) {
    frame.error = std::string("grid.metric: the dome needs a 3D minkowski grid, got ") + std::to_string(grid.dim) +
                  "D " + metric_name(grid.metric);
    return frame;
  }
  if (cam.width <= 0 || cam.width != cam.height || cam.width > static_cast<int>(proto::kMaxCanvasSide)) {
    frame.error = "render.width/height: the dome needs a square image of at most 65536 pixels a side";
    return frame;
  }
  if (reference_lut.size() < 2) {
    frame.error = "render.n_lut: the LUT needs at least 2 entries";
    return frame;
  }
  for (int a = 0; a < 3; ++a)
    if (!(view.region.hi[a] > view.region.lo[a])) {
      frame.error = "render.extent.x" + std::to_string(a + 1) + ": the region is empty";
      return frame;
    }
  const double ds = dome_step(view);
  const char* step_key = view.step_size > 0.0 ? "render.volume.step_size" : "render.volume.samples";
  if (!(ds > 0.0) || !std::isfinite(ds)) {
    frame.error = std::string(step_key) + ": the ray step must be finite and > 0";
    return frame;
  }
  const double reach = cam.clip_radius > 0.0 ? std::min(cam.clip_radius, farthest_corner(cam.eye, view.region))
                                             : farthest_corner(cam.eye, view.region);
  if (reach / ds >= kMaxLatticeIndex) {
    frame.error = std::string(step_key) + ": the ray step is too fine (" + std::to_string(reach / ds) +
                  " steps along a ray; at most 2^24)";
    return frame;
  }
  const double ds0 = reference_step(box_diagonal(view.domain));
  const std::vector<Rgba> lut =
      correct_opacity(std::vector<Rgba>(reference_lut.begin(), reference_lut.end()), ds / ds0);

  DomeParams p{};
  const Vec3 centre = box_center(view.region);
  put3(p.eye, cam.eye - centre);
  put3(p.zenith, cam.zenith);
  put3(p.right, cam.right);
  put3(p.up, cam.up);
  std::array<double, 3> region_lo_code{}, region_hi_code{};
  for (int a = 0; a < 3; ++a) {
    p.inv_h[a] = static_cast<cl_float>(grid.cells[a] / (grid.hi[a] - grid.lo[a]));
    p.centre_code[a] = static_cast<cl_float>(code_from_physical(grid, a, centre[a]));
    region_lo_code[a] = std::max(0.0, code_from_physical(grid, a, view.region.lo[a]));
    region_hi_code[a] = std::min(grid.cells[a], code_from_physical(grid, a, view.region.hi[a]));
  }
  p.half_fov = static_cast<cl_float>(cam.half_fov);
  p.t_clip = cam.clip_radius > 0.0 ? static_cast<cl_float>(cam.clip_radius) : std::numeric_limits<cl_float>::infinity();
  p.ds = static_cast<cl_float>(ds);
  p.k_clip = static_cast<cl_int>(clip_steps(view, ds));
  p.early_term = static_cast<cl_float>(view.early_term_alpha);
  p.width = cam.width;
  p.height = cam.height;

  const ClNormalization norm{static_cast<cl_float>(normalization.offset), static_cast<cl_float>(normalization.scale),
                             normalization.log ? 1 : 0, static_cast<cl_int>(lut.size())};
  cl::Buffer& lut_buf = buffer(lut_, lut.size() * sizeof(Rgba), CL_MEM_READ_ONLY);
  rt_->queue.enqueueWriteBuffer(lut_buf, CL_TRUE, 0, lut.size() * sizeof(Rgba), lut.data());

  std::vector<float> rgba, depth;
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const ScalarBlock& block = *blocks[bi];
    proto::Tile empty;
    empty.canvas_width = static_cast<std::uint32_t>(cam.width);
    empty.canvas_height = static_cast<std::uint32_t>(cam.height);
    empty.encoding = fragment_encoding(wire);
    const auto extent = block.extent();
    if (block.dim != 3 || block.data.size() != static_cast<std::size_t>(extent[0] * extent[1] * extent[2]) ||
        block.data.size() > static_cast<std::size_t>(std::numeric_limits<cl_int>::max())) {
      frame.error = "dome renderer: block " + std::to_string(bi) +
                    " is not a 3D block with its ghost layer (or holds 2^31 values or more)";
      frame.tiles.clear();
      return frame;
    }
    frame.non_finite_cells += count_non_finite(block);

    // Block box ∩ region in code coordinates, as floats every block derives the same way.
    bool inside = true;
    Box march_world;
    for (int a = 0; a < 3; ++a) {
      const float blo = static_cast<float>(block.box.lo[a]);
      const float bhi = static_cast<float>(block.box.lo[a] + block.box.n[a]);
      p.march_lo[a] = std::max(blo, static_cast<cl_float>(region_lo_code[a]));
      p.march_hi[a] = std::min(bhi, static_cast<cl_float>(region_hi_code[a]));
      inside = inside && p.march_lo[a] < p.march_hi[a];
      march_world.lo[a] = physical_from_code(grid, a, std::max<double>(block.box.lo[a], region_lo_code[a]));
      march_world.hi[a] =
          physical_from_code(grid, a, std::min<double>(block.box.lo[a] + block.box.n[a], region_hi_code[a]));
      p.block_lo[a] = static_cast<cl_int>(block.box.lo[a]);
      p.block_n[a] = static_cast<cl_int>(block.box.n[a]);
    }
    const proto::PixelBox fp = inside ? dome_footprint(cam, march_world) : proto::PixelBox{};
    if (fp.empty()) {
      frame.tiles.push_back(std::move(empty));
      continue;
    }
    p.fx0 = static_cast<cl_int>(fp.x0);
    p.fy0 = static_cast<cl_int>(fp.y0);
    p.fw = static_cast<cl_int>(fp.width);
    p.fh = static_cast<cl_int>(fp.height);

    const std::size_t field_bytes = block.data.size() * sizeof(float);
    cl::Buffer& field_buf = buffer(field_, field_bytes, CL_MEM_READ_ONLY);
    rt_->queue.enqueueWriteBuffer(field_buf, CL_TRUE, 0, field_bytes, block.data.data());
    const std::size_t n = static_cast<std::size_t>(fp.area());
    cl::Buffer& out_buf = buffer(out_, n * 4 * sizeof(float), CL_MEM_WRITE_ONLY);
    cl::Buffer& depth_buf = buffer(depth_, n * sizeof(float), CL_MEM_WRITE_ONLY);
    march_.setArg(0, sizeof(p), &p);
    march_.setArg(1, sizeof(norm), &norm);
    march_.setArg(2, field_buf);
    march_.setArg(3, lut_buf);
    march_.setArg(4, out_buf);
    march_.setArg(5, depth_buf);
    const std::size_t gw = (fp.width + 7) / 8 * 8, gh = (fp.height + 7) / 8 * 8;
    rt_->queue.enqueueNDRangeKernel(march_, cl::NullRange, cl::NDRange(gw, gh), cl::NDRange(8, 8));
    rgba.resize(4 * n);
    depth.resize(n);
    rt_->queue.enqueueReadBuffer(out_buf, CL_TRUE, 0, n * 4 * sizeof(float), rgba.data());
    rt_->queue.enqueueReadBuffer(depth_buf, CL_TRUE, 0, n * sizeof(float), depth.data());
    frame.tiles.push_back(build_abuffer_tile(rgba, depth, fp, empty.canvas_width, empty.canvas_height, empty.encoding));
  }
  return frame;
}

}  // namespace helio
