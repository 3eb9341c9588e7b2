#pragma once
// The simulation-facing renderer. A simulation constructs one per run, asks `due` every step
// and, when it is, calls `render` with its FieldSource:
//
//   helio::Renderer r(config, local_boxes, sim_comm);
//   if (r.due(step, time)) r.render(step, time, source);
//   r.finish();
//
// `render` asks the source only for the fields the scenes need, fills their ghost layer over
// MPI, hands the blocks to a background thread and returns: the kernels, the read-back, the
// tile encoding and the sending all happen there, so the time step waits only for the field
// preparation. Rendering problems are logged and never stop the simulation: a bad scene is
// skipped, an unreachable compositor makes frames drop (counted), a device error disables
// the renderer.
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/field_source.hpp"
#include "sim_side/transport/message_sink.hpp"

namespace helio {

struct RendererOptions {
  // Where encoded messages go. Null: the external compositor named by [render.compositor]
  // endpoint / HELIO_COMPOSITOR / ./compositor.contact.
  std::shared_ptr<MessageSink> sink;
  // Receives every log line. Null: stderr ("heliograph: warning: ..."); info lines only from
  // rank 0, warnings and errors from every rank. Called from the simulation's thread, the
  // background render thread and a progress thread (long phases), one call at a time.
  std::function<void(Severity, const std::string&)> log;
  // Starts the embedded compositor (collective; see embedded/embedded_compositor.hpp, which
  // fills this in). Used when [render.compositor] asks for the embedded mode, the default
  // when no endpoint is configured. Null: the embedded mode is not linked into this program.
  std::function<std::shared_ptr<MessageSink>(const Config&, MPI_Comm, std::string* error)> embedded_factory;
  std::size_t queue_frames = 2;  // frames waiting for the background thread, always admitted
  // More may wait while their field data stays within this: a small run rides out a slow
  // spell of the renderer without dropping, a large one keeps to queue_frames.
  std::uint64_t queue_bytes = std::uint64_t{64} << 20;
  std::string output_folder;     // where the compositor writes; empty: this process's cwd
};

struct RendererStats {
  std::uint64_t frames_rendered = 0;  // scene frames rendered on this rank
  std::uint64_t frames_dropped = 0;   // skipped (some rank's queue was full: every rank skips it) or not deliverable
  std::uint64_t frames_rejected = 0;  // of those, refused by the compositor (its answer: a stale token, ...)
  std::uint64_t messages_dropped = 0; // tile / overlay messages the sink refused
  std::uint64_t non_finite = 0;       // NaN / Inf samples or cells met (drawn transparent)
  std::vector<double> render_ms;      // per scene frame: its capture in render() + the background work
  std::vector<double> blocked_ms;     // time each render() call held the caller
  std::vector<double> source_ms;      // the part of it spent in the FieldSource's own calls
  // The same two as CPU time of the calling thread: what render() had it compute, without
  // the time it waited (for the other ranks, or for cores the background render holds).
  std::vector<double> blocked_cpu_ms, source_cpu_ms;
  // Of blocked_cpu_ms, the part spent inside MPI waiting for the other ranks (the agreement,
  // the halo exchange): Open MPI polls while it waits, so waiting costs CPU time too.
  std::vector<double> wait_cpu_ms;
  std::uint64_t device_bytes = 0;     // OpenCL buffers kept between frames
};

class Renderer {
 public:
  // Collective over `comm`. `local_boxes`: this rank's blocks of the global grid (global cell
  // indices; usually one, several allowed).
  Renderer(const Config& config, std::vector<CellBox> local_boxes, MPI_Comm comm, RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  bool active() const;  // false when nothing will ever be drawn (disabled, no scene, no device)
  bool due(std::uint64_t step, double time);
  void render(std::uint64_t step, double time, FieldSource& source);  // collective
  // Collective: this rank's blocks after the code rebalanced (load balancing, a moving
  // window). Waits for the frames already captured, then rebuilds the halo exchange and the
  // block order; when the number of blocks changed, the compositor gets a new session. The
  // frames before and after are alike seamless. Scenes skipped because the source could not
  // provide their field are tried again. Refused (false on every rank, the old
  // layout kept, an error logged) when the blocks do not tile the grid. True and nothing
  // done on an inactive renderer.
  bool relayout(std::vector<CellBox> local_boxes);
  void finish();  // drains the background thread and ends the session; idempotent
  RendererStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace helio
