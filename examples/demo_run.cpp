#include "examples/demo_run.hpp"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "examples/analytic_source.hpp"
#include "examples/demo_layout.hpp"
#include "examples/problem.hpp"
#include "examples/replay_source.hpp"
#include "sim_side/config/cadence.hpp"

namespace helio::demo {
namespace {

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Best of 5 copies between the same two buffers, both touched before timing.
double warm_copy_ms(std::size_t cells) {
  if (cells == 0) return 0.0;
  std::vector<float> from(cells, 1.0f), to(cells, 0.0f);
  double best = 1e300;
  for (std::size_t i = 0; i < 5; ++i) {
    const auto c0 = std::chrono::steady_clock::now();
    std::copy(from.begin(), from.end(), to.begin());
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count());
    from[i % cells] = to[cells - 1 - i % cells];  // keep the copies observable
  }
  return best;
}

// The median of 31 copies, each between slices of two rings of at least 128 MiB (and 4 of
// the L3 cache, where sysconf knows it), taken in turn: between two copies of one slice the
// others touch the rest of the rings, so neither side is in cache, as a simulation's field is
// not when render() reads it.
double cold_copy_ms(std::size_t cells) {
  if (cells == 0) return 0.0;
  const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);
  const std::size_t ring_bytes = std::max<std::size_t>(std::size_t{128} << 20, l3 > 0 ? 4 * static_cast<std::size_t>(l3) : 0);
  const std::size_t slots = std::max<std::size_t>(2, (ring_bytes / sizeof(float) + cells - 1) / cells);
  std::vector<float> from(slots * cells, 1.0f), to(slots * cells, 0.0f);
  std::vector<double> ms;
  for (std::size_t i = 0; i < 31; ++i) {
    const std::size_t at = (i % slots) * cells;
    const auto c0 = std::chrono::steady_clock::now();
    std::copy(from.begin() + static_cast<std::ptrdiff_t>(at), from.begin() + static_cast<std::ptrdiff_t>(at + cells),
              to.begin() + static_cast<std::ptrdiff_t>(at));
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count());
    from[at] = to[at + cells - 1];  // keep the copies observable
  }
  std::nth_element(ms.begin(), ms.begin() + 15, ms.end());
  return ms[15];
}

constexpr double kQueueBytes = 512.0 * 1024 * 1024;

// The demo's steps cost next to nothing, so unlike a real code it would outrun the background
// renderer and lose most frames. Let every frame of the run wait instead, as long as their
// staged fields fit in kQueueBytes per rank.
std::size_t whole_run_queue(const Config& config, const DemoOptions& options, std::uint64_t steps, const CellBox& block) {
  const Cadence c = resolve_cadence(config, nullptr);
  double times = 1.0;
  if (c.interval > 0)
    times = static_cast<double>(steps / c.interval + 1);
  else if (c.interval_time > 0)
    times = std::floor(static_cast<double>(steps) * options.dt / c.interval_time) + 2.0;
  const double frames = times * static_cast<double>(config.render.scenes.size());
  double bytes = 4.0;
  for (int a = 0; a < config.simulation.grid.dim(); ++a) bytes *= static_cast<double>(block.n[a] + 2);
  return static_cast<std::size_t>(std::max(1.0, std::min(frames, kQueueBytes / bytes)));
}

}  // namespace

DemoResult run_demo(const Config& config, const DemoOptions& options, MPI_Comm comm, RendererOptions renderer_options,
                    const DemoHooks& hooks) {
  DemoResult out;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const GridConfig& grid = config.simulation.grid;
  const Layout layout = choose_layout(grid, options, size);
  if (layout.error) {
    out.error = layout.error;
    return out;
  }
  const MetricBuild mb = make_metric_geometry(grid);
  if (mb.error) {
    out.error = mb.error;
    return out;
  }

  std::unique_ptr<Problem> problem;
  std::unique_ptr<AnalyticSource> analytic;
  std::unique_ptr<ReplaySource> replay;
  out.steps = static_cast<std::uint64_t>(options.steps);
  if (!options.replay.empty() || !options.replay_vector.empty()) {
    replay = ReplaySource::open(options, grid, &out.error);
    if (!replay) return out;
    const std::size_t files = replay->files_per_run();
    if (files > 1 && !options.steps_given) out.steps = files - 1;
    if (files > 1 && out.steps + 1 > files && hooks.note)
      hooks.note({Severity::warning, "demo.steps", 0,
                  "the replay has " + std::to_string(files) + " files per field but the run has " +
                      std::to_string(out.steps + 1) + " steps; the last file stands for the rest"});
  } else {
    ProblemSetup setup;
    setup.grid = mb.geometry;
    setup.species = options.species;
    setup.seed = static_cast<std::uint64_t>(options.seed);
    setup.front_speed = options.front_speed;
    problem = make_problem(options.problem, setup);
    analytic = std::make_unique<AnalyticSource>(*problem, mb.geometry, config.simulation.engine, options.species);
  }
  FieldSource& source = replay ? static_cast<FieldSource&>(*replay) : *analytic;

  const CellBox& block = layout.boxes[static_cast<std::size_t>(rank)];
  renderer_options.queue_frames =
      std::max(renderer_options.queue_frames, whole_run_queue(config, options, out.steps, block));
  const auto t_init = std::chrono::steady_clock::now();
  Renderer r(config, {block}, comm, std::move(renderer_options));
  out.renderer_active = r.active();
  const auto t_loop = std::chrono::steady_clock::now();
  const double cpu_loop = process_cpu_s();
  for (std::uint64_t step = 0; step <= out.steps; ++step) {
    const double t = static_cast<double>(step) * options.dt;
    if (options.compute_every_step && analytic) {
      analytic->set_time(t);
      analytic->compute_state(block);
    }
    if (!r.due(step, t)) continue;
    if (replay) replay->set_step(step);
    else analytic->set_time(t);
    r.render(step, t, source);
    out.due_steps.push_back(step);
    if (hooks.progress)
      hooks.progress({step, out.steps, t, static_cast<std::uint64_t>(out.due_steps.size()), r.stats().frames_rendered});
  }
  const auto t_finish = std::chrono::steady_clock::now();
  r.finish();
  const auto t_end = std::chrono::steady_clock::now();
  out.init_s = std::chrono::duration<double>(t_loop - t_init).count();
  out.loop_s = std::chrono::duration<double>(t_finish - t_loop).count();
  out.finish_s = std::chrono::duration<double>(t_end - t_finish).count();
  out.cpu_s = process_cpu_s() - cpu_loop;
  out.stats = r.stats();
  out.scenes = config.render.scenes.size();
  // Only for the benchmark's runs (the cold copy's rings take 256 MiB per rank for a moment).
  if (options.compute_every_step) {
    const std::size_t cells = static_cast<std::size_t>(block.cells());
    out.copy_ms = warm_copy_ms(cells);
    out.copy_cold_ms = cold_copy_ms(cells);
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double hi = v[mid];
  if (v.size() % 2) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

std::string summary_line(const RendererStats& stats, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  unsigned long long mine[2] = {stats.frames_dropped, stats.frames_rejected}, total[2] = {0, 0};
  MPI_Reduce(mine, total, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, comm);
  if (rank != 0) return "";
  // heliograph's own CPU time per call: what render() computed beyond the source's calls and
  // the MPI waits for the other ranks.
  std::vector<double> own;
  for (std::size_t i = 0; i < stats.blocked_cpu_ms.size(); ++i)
    own.push_back(stats.blocked_cpu_ms[i] - stats.source_cpu_ms[i] - stats.wait_cpu_ms[i]);
  char line[384];
  std::snprintf(line, sizeof line,
                "helio-demo: frames=%llu render_ms_median=%.2f blocked_ms_median=%.2f dropped=%llu rejected=%llu "
                "source_ms_median=%.2f blocked_cpu_ms_median=%.3f source_cpu_ms_median=%.3f wait_cpu_ms_median=%.3f "
                "own_cpu_ms_median=%.3f",
                static_cast<unsigned long long>(stats.frames_rendered), median(stats.render_ms), median(stats.blocked_ms),
                total[0], total[1], median(stats.source_ms), median(stats.blocked_cpu_ms), median(stats.source_cpu_ms),
                median(stats.wait_cpu_ms), median(own));
  return line;
}

std::string timing_line(const DemoResult& result, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  // The slowest rank sets the pace of a step.
  double mine[3] = {result.init_s, result.loop_s, result.finish_s}, most[3] = {0, 0, 0};
  MPI_Reduce(mine, most, 3, MPI_DOUBLE, MPI_MAX, 0, comm);
  double cpu = 0.0;  // CPU time adds up over the ranks' processes
  MPI_Reduce(&result.cpu_s, &cpu, 1, MPI_DOUBLE, MPI_SUM, 0, comm);
  if (rank != 0) return "";
  char line[256];
  std::snprintf(line, sizeof line,
                "helio-demo: steps=%llu init_s=%.3f loop_s=%.3f finish_s=%.3f cpu_s=%.3f copy_ms=%.3f copy_cold_ms=%.3f "
                "scenes=%zu",
                static_cast<unsigned long long>(result.steps), most[0], most[1], most[2], cpu, result.copy_ms,
                result.copy_cold_ms, result.scenes);
  return line;
}

}  // namespace helio::demo
