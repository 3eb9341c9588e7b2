// bench-raymarch: frame time and sample rate of the volume renderer, with and without
// empty-space skipping, on a field whose upper half in x is empty (alpha 0).
//
//   bench-raymarch [--frames N] [--device SPEC]
//
// For 128^3 and 256^3 fields and 256^2 and 512^2 images (default orthographic view, 400
// samples, early_term_alpha 0.99) it prints the milliseconds per frame (best of N: upload,
// brick classification, march, read-back and quantization of one block) and the nominal
// sample rate: lattice samples inside the region over all pixels, divided by the frame time.
// Skipped samples count as nominal, so the two columns compare like for like.
#include <algorithm>
#include <numbers>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/geometry/ray_box.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/render/volume_renderer.hpp"

namespace {

using namespace helio;

// Smooth structure in x < n/2 with values in [0.25, 1]; exactly 0 beyond.
ScalarBlock half_empty_field(std::int64_t n) {
  const CellBox box{{0, 0, 0}, {n, n, n}};
  ScalarBlock b(box, 3);
  BlockView v = b.active();
  const double k = 2 * std::numbers::pi / static_cast<double>(n);
  for (std::int64_t z = 0; z < n; ++z)
    for (std::int64_t y = 0; y < n; ++y)
      for (std::int64_t x = 0; x < n; ++x) {
        double val = 0.0;
        if (x < n / 2)
          val = 0.625 + 0.375 * std::sin(3 * k * x) * std::cos(2 * k * y + 0.5) * std::sin(2 * k * z + 1.0);
        v.at(x, y, z) = static_cast<float>(val);
      }
  HaloExchange halo({box}, box, 3, MPI_COMM_NULL);
  halo.fill({&b});
  return b;
}

// Lattice samples inside the region summed over all pixels (the work without any skipping).
double nominal_samples(const VolumeView& view) {
  const double ds = volume_step(view);
  double total = 0.0;
  for (int j = 0; j < view.camera.height; ++j)
    for (int i = 0; i < view.camera.width; ++i) {
      const SampleRange r = sample_range(intersect_ray_box(pixel_ray(view.camera, i, j), view.region), ds);
      total += static_cast<double>(r.k_end - r.k_begin);
    }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 3;
  std::string device = "auto";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
      frames = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--device") && i + 1 < argc) {
      device = argv[++i];
    } else {
      std::fprintf(stderr, "usage: bench-raymarch [--frames N] [--device SPEC]\n");
      return 2;
    }
  }
  try {
    auto rt = open_opencl(device);
    std::printf("device: %s\n", rt->description.c_str());
    std::printf("field: x < n/2 structured (values 0.25..1), x >= n/2 zero; ramp alpha 0 below t = 0.1\n");
    std::printf("%-8s %-8s %8s | %12s %12s | %12s %12s | %7s\n", "field", "image", "Msamp", "skip ms", "skip Ms/s",
                "noskip ms", "noskip Ms/s", "speedup");
    VolumeRenderer renderer(*rt);
    const Colormap* map = find_colormap("viridis");
    const std::vector<AlphaPoint> ramp{{0.0, 0.0}, {0.1, 0.0}, {1.0, 0.02}};
    const std::vector<Rgba> lut = build_lut(*map, ramp, 256);
    const ValueNormalization norm = make_normalization(0.0, 1.0, false);
    for (std::int64_t n : {128, 256}) {
      const ScalarBlock block = half_empty_field(n);
      GridConfig gc;
      gc.resolution = {n, n, n};
      gc.extent = {{-1.0, 1.0}, {-1.0, 1.0}, {-1.0, 1.0}};
      const MetricGeometry grid = make_metric_geometry(gc).geometry;
      const Box domain = domain_box(grid);
      for (int size : {256, 512}) {
        VolumeView view;
        view.camera = make_camera(CameraConfig{}, domain, size, size).camera;
        view.region = domain;
        view.domain = domain;
        const double nominal = nominal_samples(view);
        double best[2] = {1e300, 1e300};
        for (int skip = 0; skip < 2; ++skip) {
          view.skip_empty = skip == 1;
          const ScalarBlock* ptr = &block;
          const std::uint32_t pos = 0;
          for (int f = 0; f < frames + 1; ++f) {  // the first frame warms up (allocations)
            const auto t0 = std::chrono::steady_clock::now();
            const VolumeFrame fr = renderer.render(view, grid, {&ptr, 1}, lut, norm, WireFormat::rgba8, {&pos, 1});
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            if (!fr.ok()) {
              std::fprintf(stderr, "render failed: %s\n", fr.error.c_str());
              return 1;
            }
            if (f > 0) best[skip] = std::min(best[skip], ms);
          }
        }
        const double msamp = nominal / 1e6;
        std::printf("%-8s %-8s %8.1f | %12.1f %12.1f | %12.1f %12.1f | %6.2fx\n",
                    (std::to_string(n) + "^3").c_str(), (std::to_string(size) + "^2").c_str(), msamp, best[1],
                    msamp / (best[1] / 1e3), best[0], msamp / (best[0] / 1e3), best[0] / best[1]);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench-raymarch: %s\n", e.what());
    return 1;
  }
  return 0;
}
