// bench-memory: what heliograph keeps in memory on one simulation rank. A Renderer over one
// local block of n^3 cells renders a 3D volume scene from an analytic field source that
// stores nothing, so the process's peak resident memory above its state before the Renderer
// existed is heliograph's own. Compared with the goal: one float32 copy of the block (ghost
// layer included) plus its tile. --bin adds monochrome field lines traced through the
// replicated coarse grid of that bin, whose size is set against coarse_field_memory().
//   bench-memory --cells N [--size S] [--wire rgba8|rgba16f] [--frames F] [--bin B] [--header]
// Prints one CSV row (the header first with --header). Run one process per measurement: a
// warm-up Renderer on a tiny grid loads the OpenCL platform and builds the kernels first, so
// that their one-time cost is not counted.
#include <malloc.h>
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include "bench/proc_memory.hpp"
#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/renderer.hpp"

namespace {

using namespace helio;

// Values computed per cell on request: the source itself holds no field.
struct AnalyticSource : FieldSource {
  double n = 1;
  bool moment(const FieldRequest&, const BlockView& out) override {
    fill(out, [&](double x, double y, double z) {
      return 0.5 + 0.3 * std::sin(6.3 * x / n) * std::cos(6.3 * y / n) + 0.2 * std::sin(12.6 * z / n);
    });
    return true;
  }
  bool vector_component(VectorField, int c, const BlockView& out) override {  // an ABC flow
    fill(out, [&](double x, double y, double z) {
      const double u = 6.3 * x / n, v = 6.3 * y / n, w = 6.3 * z / n;
      return c == 1 ? std::sin(w) + std::cos(v) : c == 2 ? std::sin(u) + std::cos(w) : std::sin(v) + std::cos(u);
    });
    return true;
  }
  template <class F>
  static void fill(const BlockView& out, F f) {
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i)
          out.at(i, j, k) = static_cast<float>(f(out.box.lo[0] + i + 0.5, out.box.lo[1] + j + 0.5, out.box.lo[2] + k + 0.5));
  }
};

// Counts what the Renderer sends and keeps none of it.
struct CountingSink : MessageSink {
  proto::SessionToken tok{};
  std::mutex m;
  std::size_t largest = 0;
  bool ready(bool* reconnected) override {
    if (reconnected) *reconnected = false;
    return true;
  }
  int compositor_ranks() const override { return 1; }
  const proto::SessionToken& token() const override { return tok; }
  bool send(int, std::vector<std::uint8_t> msg) override {
    const proto::PeekResult p = proto::peek_header(msg);
    std::lock_guard lock(m);
    if (p.ok && p.header.type == proto::MessageType::tile) largest = std::max(largest, msg.size());
    return true;
  }
};

struct Args {
  int cells = 64, size = 512, frames = 3, bin = 0;
  std::string wire = "rgba8";
  bool header = false;
};

std::string config_text(int cells, const Args& a) {
  const std::string n = std::to_string(cells);
  std::string t = "[simulation]\nname = \"memory\"\n[grid]\nresolution = [" + n + ", " + n + ", " + n +
                  "]\nextent = [[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]]\n[grid.metric]\nmetric = \"minkowski\"\n"
                  "[[particles.species]]\nlabel = \"e\"\nmass = 1.0\ncharge = -1.0\n"
                  "[render]\nenable = true\ninterval = 1\nwidth = " + std::to_string(a.size) + "\nheight = " +
                  std::to_string(a.size) + "\nwire = \"" + a.wire + "\"\n";
  if (a.bin > 0) t += "[render.fieldlines]\nbin = " + std::to_string(a.bin) + "\ncolor = [1.0, 1.0, 1.0]\n";
  t += "[[render.scene]]\nfield = \"N\"\nmin = 0.0\nmax = 1.0\nalpha = [[0.0, 0.0], [1.0, 0.3]]\n";
  if (a.bin > 0) t += "fieldlines = true\n";
  return t;
}

// Waits until `n` frames are done, and a moment more: the worker counts a frame before it lets
// go of the frame's blocks.
bool wait_for_frames(const Renderer& r, std::uint64_t n) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(600);
  while (std::chrono::steady_clock::now() < until) {
    const RendererStats s = r.stats();
    if (s.frames_rendered + s.frames_dropped >= n) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

int run(const Args& a) {
  const auto load = [&](int cells) {
    LoadResult r = load_config_string(config_text(cells, a), "bench-memory");
    for (const Diagnostic& d : r.diagnostics)
      if (d.severity == Severity::error) std::fprintf(stderr, "%s\n", format(d, "bench-memory").c_str());
    return r.config;
  };
  RendererOptions opt;
  auto sink = std::make_shared<CountingSink>();
  opt.sink = sink;
  opt.log = [](Severity s, const std::string& m) {
    if (s != Severity::info) std::fprintf(stderr, "bench-memory: %s\n", m.c_str());
  };
  AnalyticSource source;
  {  // warm-up: OpenCL platform, kernels, threads
    const Config warm = load(16);
    source.n = 16;
    Renderer r(warm, {CellBox{{0, 0, 0}, {16, 16, 16}}}, MPI_COMM_SELF, opt);
    if (!r.active()) return 1;
    r.render(0, 0.0, source);
    r.finish();
  }
  malloc_trim(0);
  const Config cfg = load(a.cells);
  source.n = a.cells;
  const std::int64_t c = a.cells;
  bench::reset_peak();
  const bench::ProcMemory base = bench::proc_memory();
  Renderer r(cfg, {CellBox{{0, 0, 0}, {c, c, c}}}, MPI_COMM_SELF, opt);
  std::uint64_t step = 0;
  for (int f = 0; f < a.frames; ++f) {  // one frame at a time: the simulation outpaced by nothing
    if (r.due(step, static_cast<double>(step))) r.render(step, static_cast<double>(step), source);
    ++step;
    if (!wait_for_frames(r, step)) return 1;
  }
  const bench::ProcMemory one = bench::proc_memory();
  malloc_trim(0);
  bench::reset_peak();
  const bench::ProcMemory base2 = bench::proc_memory();
  const std::uint64_t burst = 3;  // back to back: the frame queue holds what the worker has not taken
  for (std::uint64_t f = 0; f < burst; ++f, ++step)
    if (r.due(step, static_cast<double>(step))) r.render(step, static_cast<double>(step), source);
  if (!wait_for_frames(r, step)) return 1;
  const bench::ProcMemory queued = bench::proc_memory();
  const RendererStats s = r.stats();
  r.finish();
  const std::int64_t block_bytes = (c + 2) * (c + 2) * (c + 2) * 4;
  const CoarseFieldMemory coarse = a.bin > 0 ? coarse_field_memory({c, c, c}, 3, a.bin) : CoarseFieldMemory{};
  if (a.header)
    std::printf("cells_per_axis,local_cells,size,wire,bin,frames,block_bytes,tile_bytes,device_bytes,base_kib,"
                "peak_kib,queued_peak_kib,coarse_field_bytes,coarse_peak_bytes,dropped\n");
  std::printf("%d,%lld,%d,%s,%d,%d,%lld,%zu,%llu,%lld,%lld,%lld,%lld,%lld,%llu\n", a.cells,
              static_cast<long long>(c * c * c), a.size, a.wire.c_str(), a.bin, a.frames,
              static_cast<long long>(block_bytes), sink->largest, static_cast<unsigned long long>(s.device_bytes),
              static_cast<long long>(base.rss_kib), static_cast<long long>(one.peak_kib - base.rss_kib),
              static_cast<long long>(queued.peak_kib - base2.rss_kib), static_cast<long long>(coarse.field_bytes),
              static_cast<long long>(coarse.peak_bytes()), static_cast<unsigned long long>(s.frames_dropped));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--header") {
      a.header = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench-memory: %s needs a value\n", s.c_str());
      return 2;
    }
    const std::string v = argv[++i];
    const int n = std::atoi(v.c_str());
    if (s == "--wire" && (v == "rgba8" || v == "rgba16f")) a.wire = v;
    else if (s == "--cells" && n >= 8) a.cells = n;
    else if (s == "--size" && n >= 8) a.size = n;
    else if (s == "--frames" && n >= 1) a.frames = n;
    else if (s == "--bin" && n >= 0 && n <= 16) a.bin = n;
    else {
      std::fprintf(stderr, "bench-memory: bad option %s %s\n", s.c_str(), v.c_str());
      return 2;
    }
  }
  MPI_Init(&argc, &argv);
  const int rc = run(a);
  MPI_Finalize();
  return rc;
}
