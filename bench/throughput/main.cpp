// bench-throughput: the renderers' rates against the practical limit of this machine, plain
// OpenMP loops over the same data on the same cores (plain_loops.hpp), in one run:
//   march: samples/s of VolumeRenderer::render (upload, brick pass, march with LUT and
//          compositing, read-back, tile), skipping on and off, against a plain trilinear loop
//          over the same rays and the same lattice samples, a plain loop that also does the
//          LUT and compositing (what a straightforward CPU renderer of the same work reaches),
//          and the same work as a naive OpenCL kernel on heliograph's device (naive_opencl.hpp:
//          what PoCL makes of a simple march); on a dense field and on one three-quarters
//          transparent (the plain loops and the naive kernel skip nothing, so their work is
//          the same on both);
//   slice: pixels/s of render_slice against a plain bilinear + LUT loop;
//   camera: samples/s of the perspective camera and of the 3D dome on the same dense field
//           (the whole renderer's frame; lattice samples counted on the host), and of the
//           dome with skipping on and off on the three-quarters transparent field.
//   bench-throughput [--quick] [--frames N] [--device SPEC] [--csv PATH] [--only march|slice|camera]
//                    [--march N:SIZE]  (one march case only: an N^3 field, a SIZE^2 image)
//                    [--slice N:SIZE]  (one slice case only: an N^2 field, a SIZE^2 image)
//                    [--field dense|sparse|shell]  (one field only, to profile it; the shell
//                                                   only this way)
// Best of N rounds after a warm-up round, the methods taking turns in each round. The dense
// field is smooth structure everywhere with a faint transfer function, so no ray ends early
// and every lattice sample is taken; the sparse one ("N^3 1/4") keeps that structure in the
// quarter x, y < n/2 and is 0 (alpha 0) elsewhere.
#include <omp.h>
#include <numbers>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "bench/throughput/naive_opencl.hpp"
#include "bench/throughput/plain_loops.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/geometry/dome_camera.hpp"
#include "sim_side/geometry/dome_view.hpp"
#include "sim_side/render/dome_renderer.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/geometry/ray_box.hpp"
#include "sim_side/geometry/region.hpp"
#include "sim_side/render/slice_renderer.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/render/volume_renderer.hpp"

namespace {

using namespace helio;
using Clock = std::chrono::steady_clock;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double wall = 1e300;  // best wall time, s
  double cpu = 1e300;   // best CPU time of the process (all threads), s
};

// Best wall and CPU time of each method over `frames` rounds after one warm-up round. The
// methods take turns within a round, so a change in the machine's load (it is shared)
// reaches all of them alike; CPU time, summed over the threads, moves less with the load.
// Every other round runs them in reverse order, so no method always follows the same one
// (whose caches, threads and clocks it would inherit).
// HELIO_BENCH_METHOD=i[,j...] runs those methods only (to profile one of them, or to compare
// two without the others between them; the others are not reported).
std::vector<Timing> best_of(int frames, const std::vector<std::function<void()>>& methods) {
  std::vector<Timing> best(methods.size());
  std::vector<bool> run(methods.size(), true);
  if (const char* only = std::getenv("HELIO_BENCH_METHOD"); only && *only) {
    run.assign(methods.size(), false);
    for (const char* c = only; *c;) {
      char* end = nullptr;
      const long m = std::strtol(c, &end, 10);
      if (end == c) break;
      if (m >= 0 && m < static_cast<long>(methods.size())) run[static_cast<std::size_t>(m)] = true;
      c = *end == ',' ? end + 1 : end;
    }
  }
  for (int round = 0; round <= frames; ++round)
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const std::size_t m = round % 2 ? methods.size() - 1 - i : i;
      if (!run[m]) continue;
      const auto t0 = Clock::now();
      const double c0 = cpu_seconds();
      methods[m]();
      const double c = cpu_seconds() - c0;
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (round == 0) continue;
      best[m].wall = std::min(best[m].wall, s);
      best[m].cpu = std::min(best[m].cpu, c);
    }
  return best;
}

// The march case's fields: smooth structure everywhere; only in the quarter x, y < n/2; only
// in a spherical shell (0.7 to 0.85 of the half side from the centre), which a ray through
// the middle crosses twice with empty space between.
enum class MarchField { dense, quarter, shell };

bool inside(MarchField where, std::int64_t n, std::int64_t x, std::int64_t y, std::int64_t z) {
  if (where == MarchField::quarter) return 2 * x < n && 2 * y < n;
  if (where == MarchField::shell) {
    const double c = 0.5 * static_cast<double>(n);
    const double r = std::hypot(static_cast<double>(x) + 0.5 - c, static_cast<double>(y) + 0.5 - c,
                                static_cast<double>(z) + 0.5 - c) / c;
    return r >= 0.7 && r <= 0.85;
  }
  return true;
}

// Smooth structure in every cell of `where`, values in [0.1, 0.9], exactly 0 elsewhere, ghosts
// filled.
ScalarBlock smooth_field(std::int64_t n, int dim, MarchField where = MarchField::dense) {
  CellBox box;
  for (int a = 0; a < dim; ++a) box.n[a] = n;
  ScalarBlock b(box, dim);
  BlockView v = b.active();
  const double k = 2 * std::numbers::pi / static_cast<double>(n);
  const std::int64_t nz = dim == 3 ? n : 1;
  for (std::int64_t z = 0; z < nz; ++z)
    for (std::int64_t y = 0; y < n; ++y)
      for (std::int64_t x = 0; x < n; ++x)
        v.at(x, y, z) = !inside(where, n, x, y, z)
                            ? 0.0f
                            : static_cast<float>(0.5 + 0.4 * std::sin(3 * k * x + 0.3) * std::cos(2 * k * y + 0.5) *
                                                           std::sin(2 * k * z + 1.0));
  HaloExchange halo({box}, box, dim, MPI_COMM_NULL);
  halo.fill({&b});
  return b;
}

bench::PlainField plain(const ScalarBlock& b, int dim) {
  bench::PlainField f;
  f.data = b.data.data();
  for (int a = 0; a < dim; ++a) f.n[a] = static_cast<int>(b.box.n[a]);
  return f;
}

bench::PlainLut plain_lut(const std::vector<Rgba>& lut, const ValueNormalization& norm, std::vector<float>& store) {
  store.clear();
  for (const Rgba& e : lut) store.insert(store.end(), {e.r, e.g, e.b, e.a});
  return {store.data(), static_cast<int>(lut.size()), static_cast<float>(norm.offset), static_cast<float>(norm.scale)};
}

struct Csv {
  std::FILE* f = nullptr;
  void row(const char* what, const std::string& data, const std::string& image, double work, const char* unit,
           const char* method, const Timing& t) {
    if (t.wall >= 1e299) return;  // not run (HELIO_BENCH_METHOD)
    const double rate = work / t.wall / 1e6, cpu_rate = work / t.cpu / 1e6;
    std::printf("%-6s %-9s %-8s %-40s %9.2f %9.1f %11.1f M%s/s\n", what, data.c_str(), image.c_str(), method,
                1e3 * t.wall, rate, cpu_rate, unit);
    if (f)
      std::fprintf(f, "%s,%s,%s,%s,%.0f,%s,%.4f,%.3f,%.4f,%.3f,%d\n", what, data.c_str(), image.c_str(), method, work,
                   unit, 1e3 * t.wall, rate, 1e3 * t.cpu, cpu_rate, omp_get_max_threads());
  }
};

// An n^3 minkowski grid on [-1, 1]^3, the march and camera cases' grid.
MetricGeometry cube_grid(std::int64_t n) {
  GridConfig gc;
  gc.resolution = {n, n, n};
  gc.extent = {{-1.0, 1.0}, {-1.0, 1.0}, {-1.0, 1.0}};
  return make_metric_geometry(gc).geometry;
}

int march(OpenClRuntime& rt, std::int64_t n, int size, MarchField where, int frames, Csv& csv) {
  const ScalarBlock block = smooth_field(n, 3, where);
  const bool sparse = where != MarchField::dense;
  const MetricGeometry grid = cube_grid(n);
  const Box domain = domain_box(grid);
  VolumeView view;
  view.camera = make_camera(CameraConfig{}, domain, size, size).camera;
  view.region = domain;
  view.domain = domain;
  view.samples = 400;
  view.early_term_alpha = 0.99;
  const Colormap* map = find_colormap("viridis");
  // Faint: a ray through the whole diagonal stays far below early_term_alpha. Sparse: the
  // zeros (and the LUT entries next to them) at alpha 0, every structured value above.
  const std::vector<AlphaPoint> ramp = sparse ? std::vector<AlphaPoint>{{0.0, 0.0}, {0.05, 0.0}, {1.0, 0.004}}
                                              : std::vector<AlphaPoint>{{0.0, 0.0}, {1.0, 0.004}};
  const std::vector<Rgba> lut = build_lut(*map, ramp, 256);
  const ValueNormalization norm = make_normalization(0.0, 1.0, false);
  const double ds = volume_step(view);

  // The same rays in code coordinates and the same lattice samples for the plain loops.
  std::vector<bench::PlainRay> rays;
  double nominal = 0.0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const Ray r = pixel_ray(view.camera, i, j);
      const SampleRange s = sample_range(intersect_ray_box(r, domain), ds);
      if (s.k_end <= s.k_begin) continue;
      bench::PlainRay p;
      for (int a = 0; a < 3; ++a) {
        const double inv_h = grid.cells[a] / (grid.hi[a] - grid.lo[a]);
        p.o[a] = static_cast<float>(code_from_physical(grid, a, r.origin[a]));
        p.d[a] = static_cast<float>(r.dir[a] * inv_h);
      }
      p.k0 = static_cast<int>(s.k_begin);
      p.k1 = static_cast<int>(s.k_end);
      nominal += static_cast<double>(s.k_end - s.k_begin);
      rays.push_back(p);
    }
  const std::string data = std::to_string(n) + (where == MarchField::quarter ? "^3 1/4" : where == MarchField::shell ? "^3 shell" : "^3"),
                    image = std::to_string(size) + "^2";

  VolumeRenderer renderer(rt);
  const ScalarBlock* ptr = &block;
  const std::uint32_t pos = 0;
  std::string error;
  const auto render = [&](bool skip, bool shade = false) {
    return [&, skip, shade] {
      VolumeView v = view;
      v.skip_empty = skip;
      v.shading = shade;  // [render.volume] shading: what the headlight costs
      const VolumeFrame fr = renderer.render(v, grid, {&ptr, 1}, lut, norm, WireFormat::rgba8, {&pos, 1});
      if (!fr.ok()) error = fr.error;
    };
  };
  std::vector<float> out;
  const bench::PlainField f = plain(block, 3);
  // The plain loop takes the LUT without the opacity correction: the same work per sample.
  std::vector<float> lut_store;
  const bench::PlainLut pl = plain_lut(lut, norm, lut_store);
  bench::NaiveOpenClMarch naive(rt, f, rays, pl);
  double taken = 0.0;
  const std::vector<Timing> s = best_of(
      frames, {render(true), render(false), [&] { bench::plain_trilinear(f, rays, static_cast<float>(ds), out); },
               [&] {
                 taken = bench::plain_march(f, rays, static_cast<float>(ds), pl,
                                            static_cast<float>(view.early_term_alpha), out);
               },
               [&] { naive.run(static_cast<float>(ds), out); }, render(true, true)});
  if (!error.empty()) {
    std::fprintf(stderr, "bench-throughput: volume render failed: %s\n", error.c_str());
    return 1;
  }
  csv.row("march", data, image, nominal, "samples", "heliograph (default: skip_empty on)", s[0]);
  csv.row("march", data, image, nominal, "samples", "heliograph (skip_empty off)", s[1]);
  csv.row("march", data, image, nominal, "samples", "plain OpenMP trilinear", s[2]);
  csv.row("march", data, image, taken, "samples", "plain OpenMP trilinear+LUT+over", s[3]);
  csv.row("march", data, image, nominal, "samples", "naive OpenCL trilinear+LUT+over (probe)", s[4]);
  csv.row("march", data, image, nominal, "samples", "heliograph (shading on)", s[5]);
  if (taken < 0.999 * nominal) std::printf("# note: rays ended early: %.0f of %.0f samples taken\n", taken, nominal);
  return 0;
}

// Goal 4's cameras: the same dense field (faint, so no ray ends early) through the perspective
// camera from outside the box and through the 3D dome from its centre (180 degrees, clipped at
// half the box side, `samples` steps across that radius), each the whole renderer's frame.
// The work is the lattice samples the rays take (from the host's ray and box code), so the
// rates compare the cost per sample; the dome takes more per ray by design.
int cameras(OpenClRuntime& rt, std::int64_t n, int size, int frames, Csv& csv) {
  const ScalarBlock block = smooth_field(n, 3);
  const MetricGeometry grid = cube_grid(n);
  const Box domain = domain_box(grid);
  const std::vector<AlphaPoint> ramp{{0.0, 0.0}, {1.0, 0.004}};
  const std::vector<Rgba> lut = build_lut(*find_colormap("viridis"), ramp, 256);
  const ValueNormalization norm = make_normalization(0.0, 1.0, false);
  const ScalarBlock* ptr = &block;
  const std::uint32_t pos = 0;

  CameraConfig persp;
  persp.mode = CameraMode::perspective;
  VolumeView view;
  view.camera = make_camera(persp, domain, size, size).camera;
  view.region = domain;
  view.domain = domain;
  view.samples = 400;
  const double ds = volume_step(view);
  double persp_samples = 0.0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const SampleRange r = sample_range(intersect_ray_box(pixel_ray(view.camera, i, j), domain), ds);
      persp_samples += static_cast<double>(std::max<std::int64_t>(0, r.k_end - r.k_begin));
    }

  CameraConfig dome_cfg;
  dome_cfg.mode = CameraMode::dome;
  const DomeCameraBuild cam = make_dome_camera(dome_cfg, domain, size, size);
  if (cam.error) {
    std::fprintf(stderr, "bench-throughput: dome camera: %s\n", cam.error->message.c_str());
    return 1;
  }
  DomeView dome;
  dome.camera = cam.camera;
  dome.region = domain;
  dome.domain = domain;
  dome.samples = 400;
  const double dome_ds = dome_step(dome);
  const std::int64_t clip = clip_steps(dome, dome_ds);
  double dome_samples = 0.0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      if (const std::optional<Ray> ray = dome_pixel_ray(dome.camera, i, j)) {
        const SampleRange r = sample_range(intersect_ray_box(*ray, domain), dome_ds);
        dome_samples += static_cast<double>(std::max<std::int64_t>(0, std::min(r.k_end, clip) - r.k_begin));
      }

  VolumeRenderer volume(rt);
  DomeRenderer dome_renderer(rt);
  std::string error;
  // The dome also on the three-quarters transparent field, skipping on and off: the same
  // lattice samples, of which the visible quarter's lie over a quarter of the disk.
  // (The march case's sparse ramp: the zeros and the LUT entries next to them at alpha 0.)
  const ScalarBlock sparse = smooth_field(n, 3, MarchField::quarter);
  const ScalarBlock* sparse_ptr = &sparse;
  const std::vector<Rgba> sparse_lut =
      build_lut(*find_colormap("viridis"), std::vector<AlphaPoint>{{0.0, 0.0}, {0.05, 0.0}, {1.0, 0.004}}, 256);
  // A renderer of its own: a renderer remembers per block whether its last range allowed a
  // transparent brick (which passes the next frame takes), and the two fields taking turns
  // would flip that every frame.
  DomeRenderer sparse_renderer(rt);
  const auto dome_frame = [&](const ScalarBlock* const* b, bool skip) {
    return [&, b, skip] {
      DomeView v = dome;
      v.skip_empty = skip;
      const bool on_sparse = b == &sparse_ptr;
      const DomeFrame fr =
          (on_sparse ? sparse_renderer : dome_renderer).render(v, grid, {b, 1}, on_sparse ? sparse_lut : lut, norm);
      if (!fr.ok()) error = fr.error;
    };
  };
  const std::vector<Timing> t = best_of(
      frames, {[&] {
                 const VolumeFrame fr = volume.render(view, grid, {&ptr, 1}, lut, norm, WireFormat::rgba8, {&pos, 1});
                 if (!fr.ok()) error = fr.error;
               },
               dome_frame(&ptr, true), dome_frame(&sparse_ptr, true), dome_frame(&sparse_ptr, false)});
  if (!error.empty()) {
    std::fprintf(stderr, "bench-throughput: camera render failed: %s\n", error.c_str());
    return 1;
  }
  const std::string data = std::to_string(n) + "^3", image = std::to_string(size) + "^2";
  csv.row("camera", data, image, persp_samples, "samples", "heliograph perspective", t[0]);
  csv.row("camera", data, image, dome_samples, "samples", "heliograph dome", t[1]);
  csv.row("camera", data + " 1/4", image, dome_samples, "samples", "heliograph dome (default: skip_empty on)", t[2]);
  csv.row("camera", data + " 1/4", image, dome_samples, "samples", "heliograph dome (skip_empty off)", t[3]);
  return 0;
}

int slice(OpenClRuntime& rt, std::int64_t n, int size, int frames, Csv& csv) {
  const std::string toml = "[simulation]\nname = \"bench\"\n[grid]\nresolution = [" + std::to_string(n) + ", " +
                           std::to_string(n) + "]\nextent = [[-1.0, 1.0], [-1.0, 1.0]]\n[grid.metric]\n"
                           "metric = \"minkowski\"\n[render]\nwidth = " + std::to_string(size) +
                           "\nheight = " + std::to_string(size) + "\n[[render.scene]]\nfield = \"N\"\n";
  const LoadResult cfg = load_config_string(toml, "bench-throughput");
  for (const Diagnostic& d : cfg.diagnostics)
    if (d.severity == Severity::error) {
      std::fprintf(stderr, "bench-throughput: slice config: %s\n", format(d, "bench").c_str());
      return 1;
    }
  const MetricGeometry grid = make_metric_geometry(cfg.config.simulation.grid).geometry;
  const SliceViewResult v = resolve_slice_view(cfg.config.render, grid, 0.0);
  if (v.error) {
    std::fprintf(stderr, "bench-throughput: slice view: %s\n", v.error->message.c_str());
    return 1;
  }
  const ScalarBlock block = smooth_field(n, 2);
  const ScalarBlock* ptr = &block;
  const std::uint32_t pos = 0;
  const std::vector<Rgba> lut = build_slice_lut(*find_colormap("viridis"), 256);
  const ValueNormalization norm = make_normalization(0.0, 1.0, false);
  const double px = static_cast<double>(size) * size;
  const std::string data = std::to_string(n) + "^2", image = std::to_string(size) + "^2";
  // The same affine pixel -> code map as slice_view.hpp's flat case.
  const Window& w = v.view.window;
  float c[2], s[2];
  for (int a = 0; a < 2; ++a) {
    const double inv_h = grid.cells[a] / (grid.hi[a] - grid.lo[a]);
    c[a] = static_cast<float>(code_from_physical(grid, a, 0.5 * (w.lo[a] + w.hi[a])));
    s[a] = static_cast<float>((w.hi[a] - w.lo[a]) / size * inv_h);
  }
  std::vector<float> lut_store, out;
  const bench::PlainLut pl = plain_lut(lut, norm, lut_store);
  const bench::PlainField f = plain(block, 2);
  SliceBuffers kept;  // as the renderer keeps them between frames
  const std::vector<Timing> t = best_of(
      frames, {[&] { render_slice(rt, v.view, grid, {&ptr, 1}, lut, norm, WireFormat::rgba8, {&pos, 1}, nullptr, &kept); },
               [&] { bench::plain_slice(f, size, size, c, s, pl, out); }});
  csv.row("slice", data, image, px, "px", "heliograph", t[0]);
  csv.row("slice", data, image, px, "px", "plain OpenMP bilinear+LUT", t[1]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // libgomp's threads spin for a while after each parallel region by default; with the
  // methods taking turns on the same cores, that spinning ran beside heliograph's frames and
  // was charged to them (17% of a slice run's CPU samples). Passive waiting is read when
  // libgomp loads, so the process starts again with it set.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv);
    std::fprintf(stderr, "bench-throughput: could not restart with OMP_WAIT_POLICY=passive (%s); going on\n",
                 std::strerror(errno));
  }
  int frames = 4;
  bool quick = false;
  std::string device = "auto", csv_path, only, field_kind;
  long march_n = 0, slice_n = 0;
  int march_size = 0, slice_size = 0;
  for (int i = 1; i < argc; ++i) {
    const bool more = i + 1 < argc;
    if (!std::strcmp(argv[i], "--frames") && more) frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--device") && more) device = argv[++i];
    else if (!std::strcmp(argv[i], "--csv") && more) csv_path = argv[++i];
    else if (!std::strcmp(argv[i], "--only") && more) only = argv[++i];
    else if (!std::strcmp(argv[i], "--field") && more) field_kind = argv[++i];
    else if (!std::strcmp(argv[i], "--march") && more &&
             std::sscanf(argv[++i], "%ld:%d", &march_n, &march_size) == 2 && march_n > 0 && march_size > 0) {
    } else if (!std::strcmp(argv[i], "--slice") && more &&
               std::sscanf(argv[++i], "%ld:%d", &slice_n, &slice_size) == 2 && slice_n > 0 && slice_size > 0) {
    } else if (!std::strcmp(argv[i], "--quick")) quick = true;
    else {
      std::fprintf(stderr, "usage: bench-throughput [--quick] [--frames N] [--device SPEC] [--csv PATH] [--only march|slice|camera] [--march N:SIZE] [--slice N:SIZE] [--field dense|sparse|shell]\n");
      return 2;
    }
  }
  if (!only.empty() && only != "march" && only != "slice" && only != "camera") {
    std::fprintf(stderr, "bench-throughput: --only takes march, slice or camera, not \"%s\"\n", only.c_str());
    return 2;
  }
  Csv csv;
  if (!csv_path.empty()) {
    csv.f = std::fopen(csv_path.c_str(), "w");
    if (!csv.f) {
      std::fprintf(stderr, "bench-throughput: cannot write %s: %s\n", csv_path.c_str(), std::strerror(errno));
      return 1;
    }
    std::fprintf(csv.f, "kind,data,image,method,work,unit,ms,rate_millions_per_s,cpu_ms,rate_per_cpu_s,omp_threads\n");
  }
  int rc = 0;
  try {
    auto rt = open_opencl(device);
    std::printf("device: %s; OpenMP threads: %d\n", rt->description.c_str(), omp_get_max_threads());
    std::printf("%-6s %-9s %-8s %-40s %9s %9s %11s (millions per s)\n", "kind", "data", "image", "method", "ms",
                "rate", "per CPU-s");
    const std::vector<std::pair<std::int64_t, int>> volumes =
        march_n ? std::vector<std::pair<std::int64_t, int>>{{march_n, march_size}}
        : quick ? std::vector<std::pair<std::int64_t, int>>{{128, 256}}
                : std::vector<std::pair<std::int64_t, int>>{{128, 512}, {256, 512}};
    // The sparse case first: the charts' headline takes the last case, the dense largest one.
    // The shell only when asked for (--field shell): the case where the depth tiles' stretches
    // hold gaps, beside the suite's two.
    const std::vector<std::pair<MarchField, const char*>> fields =
        field_kind == "shell" ? std::vector<std::pair<MarchField, const char*>>{{MarchField::shell, "shell"}}
                              : std::vector<std::pair<MarchField, const char*>>{{MarchField::quarter, "sparse"},
                                                                                {MarchField::dense, "dense"}};
    for (const auto& [n, size] : volumes)
      for (const auto& [where, name] : fields)
        if (rc == 0 && (only.empty() || only == "march") && (field_kind.empty() || field_kind == name))
          rc = march(*rt, n, size, where, frames, csv);
    const std::vector<std::pair<std::int64_t, int>> slices =
        slice_n ? std::vector<std::pair<std::int64_t, int>>{{slice_n, slice_size}}
        : quick ? std::vector<std::pair<std::int64_t, int>>{{512, 512}}
                : std::vector<std::pair<std::int64_t, int>>{{512, 1024}, {2048, 1024}};
    for (const auto& [n, size] : slices)
      if (rc == 0 && (only.empty() || only == "slice") && (rc = slice(*rt, n, size, frames, csv)) != 0) break;
    const std::vector<std::pair<std::int64_t, int>> camera_cases =
        quick ? std::vector<std::pair<std::int64_t, int>>{{64, 128}}
              : std::vector<std::pair<std::int64_t, int>>{{128, 512}};
    for (const auto& [n, size] : camera_cases)
      if (rc == 0 && (only.empty() || only == "camera") && (rc = cameras(*rt, n, size, frames, csv)) != 0) break;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench-throughput: %s\n", e.what());
    rc = 1;
  }
  if (csv.f) std::fclose(csv.f);
  return rc;
}
