// bench-peers: heliograph's side of the comparison with VTK and yt (bench/suite_peers.sh).
//
//   bench-peers --dir DIR [--field blobs|constant] [--cells N] [--image W]
//               [--samples S1,S2,...] [--ref-samples S] [--frames K] [--device SPEC] [--no-skip]
//
// Writes into DIR what the peers read and what every image is judged against:
//   field.npy       the n^3 field, float32, shape (n, n, n) indexed [z, y, x] (cell-centred)
//   scene.json      grid, camera, colormap table, ramp, ds0, background (peer_scene.hpp)
//   reference.npy   the double-precision reference renderer at --ref-samples, uint8 (h, w, 3)
//   heliograph_<S>.npy   heliograph's frame at `samples` = S, uint8 (h, w, 3), row 0 on top
// and prints CSV rows tool,setting,samples_per_ray,ms: for heliograph the best of K warm
// frames, each frame uploading the field, marching, reading back the tile and finishing it
// over the background to 8 bits as the compositor does; for the reference its one run; and
// heliograph-fixed: the same frames at 8 x 8 pixels, i.e. what a frame costs whatever the
// image size (field upload, brick classification, launches, read-back), best of max(K, 10).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "bench/peers/npy_file.hpp"
#include "bench/peers/peer_scene.hpp"
#include "compositor/finalize.hpp"
#include "compositor/ordered_reduce.hpp"
#include "compositor/tile_decode.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/render/volume_renderer.hpp"
#include "tests/reference/volume_reference.hpp"

namespace {

using namespace helio;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Args {
  std::string dir, device = "auto";
  bench::PeerScene scene;
  std::vector<int> samples{400};
  int ref_samples = 4000;
  int frames = 3;
  bool skip_empty = true;  // --no-skip: heliograph without empty-space skipping (a diagnostic)
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--no-skip") {
      a.skip_empty = false;
      continue;
    }
    if (i + 1 >= argc) return false;
    const std::string v = argv[++i];
    if (k == "--dir") {
      a.dir = v;
    } else if (k == "--field" && (v == "blobs" || v == "constant")) {
      a.scene.kind = v == "blobs" ? bench::PeerFieldKind::blobs : bench::PeerFieldKind::constant;
    } else if (k == "--cells") {
      a.scene.cells = std::atoll(v.c_str());
    } else if (k == "--image") {
      a.scene.image = std::atoi(v.c_str());
    } else if (k == "--samples") {
      a.samples.clear();
      std::stringstream ss(v);
      for (std::string s; std::getline(ss, s, ',');) a.samples.push_back(std::atoi(s.c_str()));
    } else if (k == "--ref-samples") {
      a.ref_samples = std::atoi(v.c_str());
    } else if (k == "--frames") {
      a.frames = std::max(1, std::atoi(v.c_str()));
    } else if (k == "--device") {
      a.device = v;
    } else {
      return false;
    }
  }
  const bool samples_ok = !a.samples.empty() && std::all_of(a.samples.begin(), a.samples.end(), [](int s) { return s > 0; });
  return !a.dir.empty() && a.scene.cells >= 2 && a.scene.image >= 1 && samples_ok && a.ref_samples > 0;
}

std::vector<std::uint8_t> finish(const std::vector<proto::Tile>& tiles, const VolumeView& view, std::string& error) {
  std::vector<FloatTile> floats;
  for (const proto::Tile& t : tiles) {
    DecodedTile d = to_float_tile(t);
    if (d.error) {
      error = d.error.message;
      return {};
    }
    floats.push_back(std::move(d.tile));
  }
  const std::array<float, 3> bg{static_cast<float>(view.background[0]), static_cast<float>(view.background[1]),
                                static_cast<float>(view.background[2])};
  const auto w = static_cast<std::uint32_t>(view.camera.width), h = static_cast<std::uint32_t>(view.camera.height);
  return to_rgb8(apply_background(ordered_reduce(std::move(floats)), w, h, bg)).pixels;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    std::fprintf(stderr,
                 "usage: bench-peers --dir DIR [--field blobs|constant] [--cells N] [--image W] [--samples S1,S2,...] "
                 "[--ref-samples S] [--frames K] [--device SPEC] [--no-skip]\n");
    return 2;
  }
  const bench::PeerScene& sc = a.scene;
  const Colormap* map = find_colormap(sc.colormap);
  const std::int64_t n = sc.cells;
  const std::vector<float> values = bench::peer_field(sc);
  const auto [vmin, vmax] = std::minmax_element(values.begin(), values.end());
  std::fprintf(stderr, "bench-peers: %s field %lld^3, values %.4f..%.4f, image %d^2\n",
               sc.kind == bench::PeerFieldKind::blobs ? "blobs" : "constant", static_cast<long long>(n), *vmin, *vmax,
               sc.image);
  const std::vector<std::int64_t> image_shape{sc.image, sc.image, 3};
  if (!bench::write_npy(a.dir + "/field.npy", {n, n, n}, values) || !write_scene_json(sc, *map, a.dir + "/scene.json"))
    return 1;

  GridConfig gc;
  gc.resolution = {n, n, n};
  gc.extent = {{sc.lo[0], sc.hi[0]}, {sc.lo[1], sc.hi[1]}, {sc.lo[2], sc.hi[2]}};
  const MetricGeometry grid = make_metric_geometry(gc).geometry;
  const Box domain = domain_box(grid);
  CameraConfig cc;
  cc.position = sc.eye;
  cc.look_at = sc.look_at;
  cc.up = sc.up;
  cc.ortho_height = sc.ortho_height;
  const CameraBuild cb = make_camera(cc, domain, sc.image, sc.image);
  if (cb.error) {
    std::fprintf(stderr, "bench-peers: camera: %s\n", cb.error->message.c_str());
    return 1;
  }
  VolumeView view;
  view.camera = cb.camera;
  view.region = domain;
  view.domain = domain;
  view.background = sc.background;
  view.skip_empty = a.skip_empty;
  std::printf("tool,setting,samples_per_ray,ms\n");

  // The truth: double precision, exact transfer function, dense lattice.
  {
    reference::VolumeRefCamera rc;
    rc.eye = view.camera.eye;
    rc.forward = view.camera.forward;
    rc.right = view.camera.right;
    rc.up = view.camera.up;
    rc.ortho_height = view.camera.ortho_height;
    rc.width = rc.height = sc.image;
    reference::VolumeRefScene rs;
    rs.values = values;
    rs.cells = {n, n, n};
    rs.domain = rs.region = domain;
    rs.samples = a.ref_samples;
    rs.colormap = map;
    rs.ramp = sc.ramp;
    rs.min = sc.min;
    rs.max = sc.max;
    rs.background = sc.background;
    const auto t0 = Clock::now();
    const reference::VolumeRefImage ref = reference::render_volume_reference(rc, rs);
    const double ms = ms_since(t0);
    if (!bench::write_npy(a.dir + "/reference.npy", image_shape, ref.rgb8)) return 1;
    std::printf("reference,%d,%.1f,%.1f\n", a.ref_samples,
                (sc.hi[2] - sc.lo[2]) / (norm(domain.hi - domain.lo) / a.ref_samples), ms);
  }

  try {
    auto rt = open_opencl(a.device);
    std::fprintf(stderr, "bench-peers: device %s\n", rt->description.c_str());
    ScalarBlock block(CellBox{{0, 0, 0}, {n, n, n}}, 3);
    BlockView active = block.active();
    for (std::int64_t k = 0; k < n; ++k)
      for (std::int64_t j = 0; j < n; ++j)
        for (std::int64_t i = 0; i < n; ++i) active.at(i, j, k) = values[static_cast<std::size_t>(i + n * (j + n * k))];
    HaloExchange halo({block.box}, block.box, 3, MPI_COMM_NULL);
    halo.fill({&block});
    VolumeRenderer renderer(*rt);
    const std::vector<Rgba> lut = build_lut(*map, sc.ramp, 256);
    const ValueNormalization norm_v = make_normalization(sc.min, sc.max, false);
    const ScalarBlock* ptr = &block;
    const std::uint32_t pos = 0;
    // Best of K warm frames of `v`; false on a render or tile error (reported).
    auto time_frames = [&](const VolumeView& v, double& best, std::vector<std::uint8_t>& image, int frames) {
      best = 1e300;
      for (int f = 0; f < frames + 1; ++f) {  // the first frame warms up (kernel build, allocations)
        const auto t0 = Clock::now();
        const VolumeFrame fr = renderer.render(v, grid, {&ptr, 1}, lut, norm_v, WireFormat::rgba8, {&pos, 1});
        if (!fr.ok()) {
          std::fprintf(stderr, "bench-peers: render failed: %s\n", fr.error.c_str());
          return false;
        }
        std::string err;
        image = finish(fr.tiles, v, err);
        const double ms = ms_since(t0);
        if (!err.empty()) {
          std::fprintf(stderr, "bench-peers: tile: %s\n", err.c_str());
          return false;
        }
        if (f > 0) best = std::min(best, ms);
      }
      return true;
    };
    const double depth = sc.hi[2] - sc.lo[2];
    for (int s : a.samples) {
      view.samples = s;
      double best = 0.0;
      std::vector<std::uint8_t> image;
      if (!time_frames(view, best, image, a.frames)) return 1;
      if (!bench::write_npy(a.dir + "/heliograph_" + std::to_string(s) + ".npy", image_shape, image)) return 1;
      std::printf("heliograph,%d,%.1f,%.2f\n", s, depth / volume_step(view), best);
      std::fflush(stdout);
    }
    // The fixed cost is a few milliseconds, where the machine's noise weighs most, and cheap
    // to repeat: the best of at least 10 frames.
    VolumeView tiny = view;
    tiny.camera = make_camera(cc, domain, 8, 8).camera;
    for (int s : a.samples) {
      tiny.samples = s;
      double fixed = 0.0;
      std::vector<std::uint8_t> unused;
      if (!time_frames(tiny, fixed, unused, std::max(a.frames, 10))) return 1;
      std::printf("heliograph-fixed,%d,%.1f,%.2f\n", s, depth / volume_step(tiny), fixed);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench-peers: %s\n", e.what());
    return 1;
  }
  return 0;
}
