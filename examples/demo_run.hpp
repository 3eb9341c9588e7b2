#pragma once
// The demo's main loop, callable from the executable and from tests: split the grid over the
// ranks of `comm`, build the field source (an analytic problem or a replay), and drive
// heliograph exactly as a simulation would:
//   for step = 0 (the initial state), 1, ..., steps:  t = step * dt;
//     if (r.due(step, t)) r.render(step, t, source);
//   r.finish();
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "examples/demo_options.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/renderer.hpp"

namespace helio::demo {

struct DemoProgress {
  std::uint64_t step = 0, steps = 0;
  double time = 0.0;
  std::uint64_t render_calls = 0;     // render() calls so far (frame times queued)
  std::uint64_t frames_rendered = 0;  // scene frames this rank has finished so far
};

struct DemoResult {
  std::optional<Diagnostic> error;  // the run could not start (same on every rank)
  RendererStats stats;              // this rank's
  std::vector<std::uint64_t> due_steps;
  std::uint64_t steps = 0;  // steps run after the initial state
  bool renderer_active = false;
  // Wall time on this rank: the Renderer's construction, the step loop (state updates and
  // render() calls), and finish() (the background work still queued, the session end).
  double init_s = 0.0, loop_s = 0.0, finish_s = 0.0;
  // CPU time of this rank's process over the loop and finish(), every thread: the steps, and
  // the background render with the OpenCL runtime's threads (on a CPU device, the cores the
  // render takes from the simulation; a run with rendering off gives the steps' own share).
  double cpu_s = 0.0;
  // With compute_every_step (the benchmark's runs; 0 otherwise), one copy of this rank's
  // block as float32 (its active cells), after the run: the yardstick
  // for what render() holds the step beyond the source's own time. Warm: best of 5, the same
  // buffers each time (in cache when the block fits). Cold: the median over copies that each
  // read and write memory not touched since more than the last-level cache was, as in situ, where
  // the simulation has streamed through its whole state since the block was last read.
  double copy_ms = 0.0, copy_cold_ms = 0.0;
  std::size_t scenes = 0;  // scenes per render() call
};

struct DemoHooks {
  std::function<void(const DemoProgress&)> progress;  // after each render() call, every rank
  std::function<void(const Diagnostic&)> note;        // a warning about the run, before it starts
};

// Collective over `comm`. renderer_options.queue_frames is raised so that the whole run's
// frames can wait for the background thread (bounded by 512 MiB of staged fields per rank).
DemoResult run_demo(const Config& config, const DemoOptions& options, MPI_Comm comm, RendererOptions renderer_options,
                    const DemoHooks& hooks = {});

double median(std::vector<double> values);  // 0 for none

// Collective: "helio-demo: frames=N render_ms_median=X blocked_ms_median=Y dropped=Z rejected=R"
// from rank 0's stats, dropped and rejected (by the compositor's answer; part of dropped)
// summed over all ranks; the line on rank 0, empty elsewhere.
std::string summary_line(const RendererStats& stats, MPI_Comm comm);

// Collective: "helio-demo: steps=N init_s=A loop_s=B finish_s=C cpu_s=D", A-C the largest over the
// ranks; the line on rank 0, empty elsewhere.
std::string timing_line(const DemoResult& result, MPI_Comm comm);

}  // namespace helio::demo
