// Soak driver: real simulation ranks (this program under mpiexec, 8 ranks in the soak) render
// FRAMES frames of a small 2D run through the Renderer into an external compositor group
// (found through HELIO_COMPOSITOR), while watching for leaks: every rank's resident memory
// and open file descriptors, and those of the compositor ranks given by pid, sampled through
// the run. Run by tests/soak_e2e.sh (a short ctest) and bench/suite_soak.sh (2000 frames).
//
//   soak_driver FRAMES OUTPUT_DIR CSV|- [COMPOSITOR_PID...]
//
// The frames are paced so none is dropped: a rank renders the next one when its background
// thread has sent the last, and rank 0 keeps at most kWindow frames ahead of the PNGs on
// disk. Exit status 0 when every frame was written, none dropped, the descriptor counts
// after the warm-up equal those at the end, and no resident memory grew by more than
// kFlatKiB from the warm-up to the end; it prints what it measured either way.
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "sim_side/field/decomposition.hpp"
#include "sim_side/renderer.hpp"
#include "tests/daemon/proc_status.hpp"
#include "tests/memory_instrumentation.hpp"

namespace fs = std::filesystem;
using namespace helio;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kWindow = 8;          // frames rank 0 may run ahead of the files on disk
constexpr long kFlatKiB = 2048;     // resident growth after the warm-up still called flat
constexpr long kWriting = 2;        // compositor descriptors a sample may catch mid-write (its PNG
                                    // writers' temporaries); tests/soak_e2e.sh checks the exact count
constexpr auto kWait = std::chrono::seconds(30);

// A field that moves with time, so every frame differs.
struct Source : FieldSource {
  double t = 0;
  bool moment(const FieldRequest&, const BlockView& out) override {
    for (std::int64_t j = 0; j < out.box.n[1]; ++j)
      for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
        const double x = out.box.lo[0] + i + 0.5, y = out.box.lo[1] + j + 0.5;
        out.at(i, j, 0) = static_cast<float>(0.5 + 0.4 * std::sin(0.2 * x + t) * std::cos(0.3 * y - 0.5 * t));
      }
    return true;
  }
  bool vector_component(VectorField, int, const BlockView&) override { return false; }
};

fs::path frame_path(const fs::path& out, long cycle) {
  char name[32];
  std::snprintf(name, sizeof name, "N_%08ld.png", cycle);
  return out / "soak" / "renders" / name;
}

template <class Pred>
bool wait_for(Pred pred) {
  const auto until = Clock::now() + kWait;
  while (!pred()) {
    if (Clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

// One sample: this rank's RSS and descriptors, gathered at rank 0 with the compositor's.
struct Sample {
  long frame = 0;
  std::vector<long> sim_rss, sim_fds, comp_rss, comp_fds;
};

Sample take_sample(long frame, const std::vector<pid_t>& compositors, int rank, int size) {
  const long mine[2] = {testing::status_kib("self", "VmRSS").value_or(-1), testing::fd_count("self")};
  std::vector<long> all(2 * static_cast<std::size_t>(size));
  MPI_Gather(mine, 2, MPI_LONG, all.data(), 2, MPI_LONG, 0, MPI_COMM_WORLD);
  Sample s;
  s.frame = frame;
  if (rank != 0) return s;
  for (int r = 0; r < size; ++r) {
    s.sim_rss.push_back(all[2 * r]);
    s.sim_fds.push_back(all[2 * r + 1]);
  }
  for (pid_t p : compositors) {
    s.comp_rss.push_back(testing::status_kib(p, "VmRSS").value_or(-1));
    s.comp_fds.push_back(testing::fd_count(p));
  }
  return s;
}

long max_of(const std::vector<long>& v) {
  long m = v.empty() ? 0 : v.front();
  for (long x : v) m = std::max(m, x);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (argc < 4 || size % 2 != 0) {
    if (rank == 0) std::fprintf(stderr, "usage: mpiexec -n <even> soak_driver FRAMES OUTPUT_DIR CSV|- [COMPOSITOR_PID...]\n");
    MPI_Finalize();
    return 2;
  }
  const long frames = std::atol(argv[1]);
  const fs::path out = fs::absolute(argv[2]);
  const std::string csv_path = argv[3];
  std::vector<pid_t> compositors;
  for (int i = 4; i < argc; ++i) compositors.push_back(static_cast<pid_t>(std::atol(argv[i])));

  const LoadResult cfg = load_config_string(
      "[simulation]\nname = \"soak\"\n[grid]\nresolution = [64, 32]\nextent = [[0.0, 2.0], [0.0, 1.0]]\n"
      "[render]\nenable = true\ninterval = 1\nwidth = 64\nheight = 32\n[render.compositor]\nmode = \"external\"\n"
      "frame_timeout = 20.0\n[[render.scene]]\nfield = \"N\"\nmin = 0.0\nmax = 1.0\n",
      "soak");
  if (!cfg.ok()) {
    if (rank == 0)
      for (const Diagnostic& d : cfg.diagnostics) std::printf("%s\n", format(d, "soak").c_str());
    MPI_Finalize();
    return 2;
  }
  CellBox global;
  global.n[0] = 64;
  global.n[1] = 32;
  const auto boxes = split_even(global, {size / 2, 2, 1});
  RendererOptions opt;
  opt.output_folder = out.string();
  opt.queue_frames = 4;
  opt.log = [rank](Severity s, const std::string& m) {
    if (s != Severity::info || rank == 0) std::printf("soak: rank %d: %s\n", rank, m.c_str());
  };

  const long warm = std::max(20L, frames / 10), every = std::max(10L, frames / 40);
  std::vector<Sample> samples;
  int failed = 0;
  const Sample before = take_sample(-1, compositors, rank, size);
  const auto t0 = Clock::now();
  {
    Renderer r(cfg.config, {boxes[static_cast<std::size_t>(rank)]}, MPI_COMM_WORLD, opt);
    Source src;
    for (long f = 0; f < frames && !failed; ++f) {
      src.t = 0.05 * static_cast<double>(f);
      r.render(static_cast<std::uint64_t>(f), src.t, src);
      if (!wait_for([&] { return r.stats().frames_rendered >= static_cast<std::uint64_t>(f + 1); })) failed = 1;
      if (rank == 0 && f >= kWindow && !wait_for([&] { return fs::exists(frame_path(out, f - kWindow)); })) {
        std::printf("soak: frame %ld not written after %lld s\n", f - kWindow, static_cast<long long>(kWait.count()));
        failed = 1;
      }
      MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
      if (f == warm || f % every == 0 || f == frames - 1) samples.push_back(take_sample(f, compositors, rank, size));
    }
    r.finish();
    unsigned long long dropped = r.stats().frames_dropped;
    MPI_Allreduce(MPI_IN_PLACE, &dropped, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    if (rank == 0 && dropped) {
      std::printf("soak: %llu frame(s) dropped on the simulation side\n", dropped);
      failed = 1;
    }
  }
  const Sample after = take_sample(frames, compositors, rank, size);  // the renderer is gone
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  if (rank == 0) {
    long written = 0;
    for (long f = 0; f < frames; ++f) {
      if (f >= frames - kWindow) wait_for([&] { return fs::exists(frame_path(out, f)); });
      written += fs::exists(frame_path(out, f));
    }
    if (std::FILE* csv = csv_path == "-" ? nullptr : std::fopen(csv_path.c_str(), "w")) {
      std::fprintf(csv, "frame,sim_rss_max_kib,sim_fds_max");
      for (std::size_t c = 0; c < compositors.size(); ++c) std::fprintf(csv, ",comp%zu_rss_kib,comp%zu_fds", c, c);
      std::fprintf(csv, "\n");
      for (const Sample& s : samples) {
        std::fprintf(csv, "%ld,%ld,%ld", s.frame, max_of(s.sim_rss), max_of(s.sim_fds));
        for (std::size_t c = 0; c < s.comp_rss.size(); ++c) std::fprintf(csv, ",%ld,%ld", s.comp_rss[c], s.comp_fds[c]);
        std::fprintf(csv, "\n");
      }
      std::fclose(csv);
    }
    const Sample* w = nullptr;
    for (const Sample& s : samples)
      if (s.frame == warm) w = &s;
    const Sample& end = samples.back();
    if (!w) w = &samples.front();
    long sim_growth = 0;
    for (int r = 0; r < size; ++r) sim_growth = std::max(sim_growth, end.sim_rss[r] - w->sim_rss[r]);
    std::printf("soak: %ld frames from %d simulation ranks into %zu compositor rank(s) in %.1f s; %ld of %ld written\n",
                frames, size, compositors.size(), seconds, written, frames);
    std::printf("soak: simulation RSS (largest rank) %ld KiB at frame %ld, %ld KiB at the end: largest growth of a rank %ld KiB\n",
                max_of(w->sim_rss), w->frame, max_of(end.sim_rss), sim_growth);
    std::printf("soak: simulation descriptors (largest rank) %ld before the renderer, %ld at frame %ld, %ld at the end, "
                "%ld after the renderer\n",
                max_of(before.sim_fds), max_of(w->sim_fds), w->frame, max_of(end.sim_fds), max_of(after.sim_fds));
    for (std::size_t c = 0; c < compositors.size(); ++c)
      std::printf("soak: compositor rank %zu (pid %d): RSS %ld KiB at frame %ld, %ld KiB at the end; descriptors %ld, %ld\n", c,
                  static_cast<int>(compositors[c]), w->comp_rss[c], w->frame, end.comp_rss[c], w->comp_fds[c], end.comp_fds[c]);
    failed |= written != frames;
    const char* tool = testing::memory_instrumentation();  // RSS growth then measures the tool
    failed |= !tool && sim_growth > kFlatKiB;
    for (int r = 0; r < size; ++r) failed |= end.sim_fds[r] != w->sim_fds[r];
    for (std::size_t c = 0; c < compositors.size(); ++c) {
      long most = 0;  // the compositor's largest count after the warm-up: no creeping growth
      for (const Sample& s : samples)
        if (s.frame >= warm) most = std::max(most, s.comp_fds[c]);
      failed |= (!tool && end.comp_rss[c] - w->comp_rss[c] > kFlatKiB) || most > w->comp_fds[c] + kWriting;
    }
    if (tool)
      std::printf("soak: RSS growth NOT asserted in this %s build; descriptors and frames are\n", tool);
    std::printf("soak: %s (flat: growth <= %ld KiB after frame %ld, descriptors unchanged)\n", failed ? "FAILED" : "ok",
                kFlatKiB, warm);
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return failed ? 1 : 0;
}
