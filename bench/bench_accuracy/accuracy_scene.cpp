#include "bench/bench_accuracy/accuracy_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "compositor/finalize.hpp"
#include "compositor/ordered_reduce.hpp"
#include "compositor/tile_decode.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/geometry/visibility_order.hpp"

namespace helio::bench {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

const Colormap& colormap_of(const TransferFunction& tf) {
  const Colormap* map = find_colormap(tf.colormap);
  if (!map) throw std::runtime_error("unknown colormap " + tf.colormap);
  return *map;
}

Camera resolved_camera(const AccuracyScene& sc, const Box& region) {
  CameraBuild b = make_camera(sc.camera, region, sc.size, sc.size);
  if (b.error) throw std::runtime_error("camera: " + b.error->message);
  return b.camera;
}

std::vector<std::uint32_t> order_of(const AccuracyScene& sc, const std::vector<CellBox>& boxes, const Camera& cam) {
  const MetricGeometry g = sc.grid();
  std::vector<Box> world;
  for (const CellBox& b : boxes) world.push_back(world_box(g, b, 3));
  VisibilityOrder order = visibility_order(world, Eye::orthographic(cam.forward));
  if (!order.error.empty()) throw std::runtime_error("visibility order: " + order.error);
  return order.position;
}

FloatTile decoded(const proto::Tile& t) {
  DecodedTile d = to_float_tile(t);
  if (d.error) throw std::runtime_error("tile decode: " + d.error.message);
  return std::move(d.tile);
}

}  // namespace

TransferFunction faint_tf() { return {"faint", "viridis", {{0.0, 0.0}, {0.1, 0.0}, {1.0, 0.004}}}; }
TransferFunction medium_tf() { return {"medium", "viridis", {{0.0, 0.0}, {0.1, 0.0}, {1.0, 0.04}}}; }
TransferFunction dense_tf() { return {"dense", "viridis", {{0.0, 0.0}, {0.1, 0.0}, {0.5, 0.15}, {1.0, 0.4}}}; }
TransferFunction steep_tf() {
  // Corners on LUT entries (k / 255): the 256-entry LUT holds the ramp exactly.
  return {"steep", "inferno", {{0.0, 0.0}, {77 / 255.0, 0.004}, {153 / 255.0, 0.004}, {161 / 255.0, 0.5}, {169 / 255.0, 0.004}, {1.0, 0.05}}};
}

MetricGeometry AccuracyScene::grid() const {
  GridConfig g;
  g.resolution = {field->cells[0], field->cells[1], cells_z > 0 ? cells_z : field->cells[2]};
  g.extent = {{field->world.lo[0], field->world.hi[0]}, {field->world.lo[1], field->world.hi[1]},
              {field->world.lo[2], field->world.hi[2]}};
  MetricBuild b = make_metric_geometry(g);
  if (b.error) throw std::runtime_error("grid: " + b.error->message);
  return b.geometry;
}

VolumeView AccuracyScene::view() const {
  VolumeView v;
  v.domain = domain_box(grid());
  v.region = v.domain;
  v.camera = resolved_camera(*this, v.region);
  v.samples = samples;
  v.step_size = step_size;
  v.early_term_alpha = early_term_alpha;
  v.skip_empty = skip_empty;
  v.preintegrate = preintegrate;
  return v;
}

CameraConfig view_down_z(double ds, double lattice_offset) {
  CameraConfig c;
  const double z = 3.0 + lattice_offset * ds;
  c.position = std::array<double, 3>{0.0, 0.0, z};
  c.look_at = std::array<double, 3>{0.0, 0.0, 0.0};
  c.up = std::array<double, 3>{0.0, 1.0, 0.0};
  c.ortho_height = 2.0;
  return c;
}

KernelResult KernelRunner::render(const AccuracyScene& sc, const std::vector<CellBox>& boxes, int min_frames,
                                  double min_seconds) {
  const MetricGeometry grid = sc.grid();
  const VolumeView view = sc.view();
  const std::int64_t cz = static_cast<std::int64_t>(grid.cells[2]);
  std::vector<ScalarBlock> blocks;
  for (const CellBox& b : boxes) blocks.push_back(block_of(*sc.field, b, cz));
  std::vector<const ScalarBlock*> ptrs;
  for (const ScalarBlock& b : blocks) ptrs.push_back(&b);
  const std::vector<Rgba> lut = build_lut(colormap_of(sc.tf), sc.tf.ramp, sc.n_lut);
  const ValueNormalization norm = make_normalization(0.0, 1.0, false);
  const std::vector<std::uint32_t> order = order_of(sc, boxes, view.camera);

  KernelResult out;
  out.render_ms = 1e300;
  VolumeFrame frame;
  double total = 0;
  for (int f = 0; f < std::max(1, min_frames) || (f < 5 && total < 1e3 * min_seconds); ++f) {
    const auto t0 = Clock::now();
    frame = renderer_.render(view, grid, ptrs, lut, norm, sc.wire, order);
    const double ms = ms_since(t0);
    if (!frame.ok()) throw std::runtime_error("render: " + frame.error);
    out.render_ms = std::min(out.render_ms, ms);
    total += ms;
  }
  const auto t0 = Clock::now();
  std::vector<const proto::Tile*> sorted;
  for (const proto::Tile& t : frame.tiles) {
    sorted.push_back(&t);
    out.wire_bytes += t.pixels.size();
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const proto::Tile* a, const proto::Tile* b) { return a->order_position < b->order_position; });
  std::vector<FloatTile> floats;
  for (const proto::Tile* t : sorted) floats.push_back(decoded(*t));
  out.image = finish(ordered_reduce(std::move(floats)), sc.size, &out.mean_alpha);
  out.composite_ms = ms_since(t0);
  return out;
}

KernelRunner::OneTile KernelRunner::render_tile(const AccuracyScene& sc, const CellBox& box) {
  const MetricGeometry grid = sc.grid();
  const VolumeView view = sc.view();
  const ScalarBlock block = block_of(*sc.field, box, static_cast<std::int64_t>(grid.cells[2]));
  const ScalarBlock* ptr = &block;
  const std::vector<Rgba> lut = build_lut(colormap_of(sc.tf), sc.tf.ramp, sc.n_lut);
  const std::uint32_t pos = 0;
  const auto t0 = Clock::now();
  VolumeFrame frame = renderer_.render(view, grid, {&ptr, 1}, lut, make_normalization(0.0, 1.0, false), sc.wire,
                                       {&pos, 1});
  OneTile out;
  out.render_ms = ms_since(t0);
  if (!frame.ok()) throw std::runtime_error("render: " + frame.error);
  out.wire_bytes = frame.tiles.at(0).pixels.size();
  out.tile = decoded(frame.tiles.at(0));
  return out;
}

Rgb8Image finish(FloatTile composite, int size, double* mean_alpha) {
  if (mean_alpha) {
    double sum = 0;
    std::size_t covered = 0;
    for (std::size_t p = 3; p < composite.rgba.size(); p += 4)
      if (composite.rgba[p] >= 1.0f / 255.0f) {
        sum += composite.rgba[p];
        ++covered;
      }
    *mean_alpha = covered ? sum / double(covered) : 0.0;
  }
  const auto s = static_cast<std::uint32_t>(size);
  return to_rgb8(apply_background(composite, s, s, {0.0f, 0.0f, 0.0f}));
}

const ReferenceCache::Entry& ReferenceCache::get(const AccuracyScene& sc, int samples, int stride,
                                                 bool preintegrated) {
  const VolumeView view = sc.view();
  const Camera& cam = view.camera;
  char key[512];
  // The renderer's grid is not part of the key: the reference only sees the field's own cells.
  std::snprintf(key, sizeof key, "%s|%s|%s|%.17g,%.17g,%.17g|%d|%d|%.17g|%d", sc.field->name.c_str(),
                sc.tf.name.c_str(), sc.tf.colormap.c_str(), cam.eye[0],
                cam.eye[1], cam.eye[2], sc.size, samples, sc.step_size, stride);
  std::string ramp_key;
  for (const AlphaPoint& p : sc.tf.ramp) ramp_key += std::to_string(p.position) + ":" + std::to_string(p.alpha) + ",";
  const std::string k = std::string(key) + "|" + ramp_key + (preintegrated ? "|pi" : "");
  if (auto it = cache_.find(k); it != cache_.end()) return it->second;

  // Reference pixel i' sits on image pixel stride * i' + stride / 2: the same ortho_height on a
  // 1/stride-size image, the eye moved in the image plane by what separates the two centres
  // (which leaves the lattice along each ray where it was).
  const int o = stride / 2;
  const double shift_px = o + 0.5 - 0.5 * stride;
  reference::VolumeRefCamera rc;
  rc.perspective = false;
  rc.forward = cam.forward;
  rc.right = cam.right;
  rc.up = cam.up;
  rc.ortho_height = cam.ortho_height;
  rc.eye = cam.eye + (shift_px / sc.size * cam.ortho_height) * cam.right - (shift_px / sc.size * cam.ortho_height) * cam.up;
  rc.width = rc.height = sc.size / stride;
  reference::VolumeRefScene rs;
  rs.preintegrate = preintegrated;
  rs.values = sc.field->values;
  rs.cells = sc.field->cells;
  rs.domain = view.domain;
  rs.region = view.region;
  rs.samples = samples;
  rs.step_size = sc.step_size;
  rs.early_term_alpha = 1.0 - 1e-6;
  rs.colormap = &colormap_of(sc.tf);
  rs.ramp = sc.tf.ramp;
  rs.min = 0.0;
  rs.max = 1.0;
  Entry e;
  e.stride = stride;
  e.samples = samples;
  const auto t0 = Clock::now();
  e.image = reference::render_volume_reference(rc, rs);
  e.seconds = ms_since(t0) / 1e3;
  std::fprintf(stderr, "  reference %s: %dx%d px, %lld samples, %.1f s\n", k.c_str(), rc.width, rc.height,
               static_cast<long long>(e.image.samples_taken), e.seconds);
  return cache_.emplace(k, std::move(e)).first->second;
}

}  // namespace helio::bench
