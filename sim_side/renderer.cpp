#include "sim_side/renderer.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "proto/composite_routing.hpp"
#include "proto/span_codec.hpp"
#include "proto/tile_crop.hpp"
#include "sim_side/config/cadence.hpp"
#include "sim_side/field/field_preparation.hpp"
#include "sim_side/field/global_range.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/field/halo_exchange.hpp"
#include "sim_side/field/timed_source.hpp"
#include "sim_side/fieldlines/frame_fieldlines.hpp"
#include "sim_side/frame/frame_order.hpp"
#include "sim_side/frame/auto_range.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/frame/startup_check.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/overlay/canvas_layout.hpp"
#include "sim_side/overlay/frame_overlay.hpp"
#include "sim_side/progress_notice.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/scene_renderer.hpp"
#include "sim_side/render/tile_builder.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/transport/frame_queue.hpp"
#include "sim_side/transport/refusal.hpp"
#include "sim_side/transport/zmq_sink.hpp"

namespace helio {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A duplicate of the caller's communicator, so heliograph's messages never meet theirs.
struct CommDup {
  MPI_Comm comm = MPI_COMM_NULL;
  explicit CommDup(MPI_Comm c) { MPI_Comm_dup(c, &comm); }
  ~CommDup() {
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  }
  CommDup(const CommDup&) = delete;
  CommDup& operator=(const CommDup&) = delete;
};

// Everything about one scene that does not change from frame to frame.
struct ScenePlan {
  SceneConfig config;
  const Colormap* map = nullptr;
  ValueNormalization norm;
  std::vector<Rgba> lut;  // slice: opaque; volume: at the reference step (corrected per frame)
  std::vector<proto::Rgba> colorbar;  // the colorbar's colours, built once
  proto::SceneInfo info;
  bool lines_only = false;  // field = "fieldlines": the lines alone, no scalar
};

struct Job {
  std::uint32_t scene = 0;
  std::uint64_t cycle = 0;
  double time = 0;
  std::shared_ptr<const FrameSetupResult> frame;  // resolved once per render() call, shared by its scenes
  std::vector<ScalarBlock> blocks;  // ghosts still to fill from `ghosts`
  HaloExchange::Received ghosts;    // what the other ranks sent for them
  std::shared_ptr<const FieldLineInputs> lines;  // shared by the frame's scenes; null: none
  ValueRange range;                              // what the scene's colours map this frame
  std::optional<SceneConfig> colorbar;           // what the colorbar shows, when not the scene
  std::optional<LinesColorbar> lines_colorbar;   // the lines drawn over the scene, when coloured
  bool no_colorbar = false;
  double capture_ms = 0;  // this scene's share of the time step: fields gathered, halos swapped
  bool probe = false;     // no frame: the worker only reads the compositor's answers and contact file
};

// Beside the refusal bits (transport/refusal.hpp) in render()'s one reduction:
constexpr std::uint32_t kNoRoom = 1;   // this rank's queue is full
constexpr std::uint32_t kBacklog = 2;  // its link has too much on the way (see kMaxBacklog)
// Messages on the way to one compositor rank beyond which every rank skips frames: well below
// the sink's ZeroMQ queue (256), which a frame's few messages per rank must never find full
// (a send refused there would cut the frame), with room for the frames already queued.
constexpr std::uint64_t kMaxBacklog = 96;

}  // namespace

struct Renderer::Impl {
  Config config;
  RendererOptions options;
  CommDup comm;
  int rank = 0, size = 1;
  FrameKind kind;
  MetricGeometry geometry;
  std::unique_ptr<HaloExchange> halo;
  bool first_frame_rendered = false;  // the worker's: its first render compiles the kernels
  CadenceClock clock{Cadence{}};
  std::vector<ScenePlan> scenes;
  std::vector<bool> scene_failed;  // scenes skipped for good (warned once)
  std::vector<AutoRangeState> scene_range;  // the step's: what each scene's range policy holds
  std::vector<std::uint64_t> scene_bytes;  // each scene's last queued job, bytes of field data
  std::set<std::string> setup_warned;      // the frame set-up's warnings already logged
  bool warned_skip = false;
  bool refusal_logged = false;             // rank 0: the refusal now in force has been said
  std::vector<bool> warned_non_finite;  // worker thread only
  // Field lines: built only when a planned scene draws them.
  bool lines_used = false, lines_strength = false, lines_failed = false, warned_lines_nan = false;
  std::uint64_t lines_cycle = 0;                 // worker thread only: the cycle lines_frame is for
  std::shared_ptr<const FieldLineFrame> lines_frame;
  AutoRangeState lines_range;                    // worker thread only: the lines' colour range policy
  std::set<std::string> lines_noted;             // one-time notes already logged
  std::unique_ptr<OpenClRuntime> cl;
  std::unique_ptr<SceneRenderer> scene_renderer;  // every scene of the run, chosen by the frame kind
  std::shared_ptr<MessageSink> sink;
  proto::SessionBegin session;
  bool session_announced = false;
  CanvasLayout layout;
  bool active = false;
  bool finished = false;

  mutable std::mutex stats_mutex;
  mutable std::mutex log_mutex;  // options.log is called one line at a time
  // Block buffers of frames already rendered, for the next render() call to build its blocks
  // on rather than allocate anew; all zeros (the worker zeroes what it gives back), at most
  // one call's worth.
  std::mutex spare_mutex;
  std::vector<std::vector<float>> spare;
  RendererStats stats;
  std::uint64_t last_cycle = 0, frames_sent = 0, undelivered = 0;
  struct {
    std::uint64_t sent = 0, dropped = 0;
  } session_start;  // frames_sent and the drops when the current session began (relayout)
  std::uint64_t sent_on_connection = 0;  // worker: frames sent since the sink last (re)connected
  std::atomic<std::uint32_t> refusal{0};  // this rank's sink's refusal bits, set by the worker
  std::atomic<bool> accepted_heard{false};  // its sink heard `accepted` on its connection
  std::atomic<bool> backlogged{false};      // its sink has more than kMaxBacklog messages on the way
  bool backlog_logged = false;              // rank 0: the backlog now in force has been said
  std::uint64_t backlog_skipped = 0;        // frames skipped in it

  FrameQueue<Job> queue;
  std::thread worker;

  Impl(const Config& c, std::vector<CellBox> boxes, MPI_Comm caller, RendererOptions o)
      : config(c), options(std::move(o)), comm(caller), queue(options.queue_frames, options.queue_bytes) {
    MPI_Comm_rank(comm.comm, &rank);
    MPI_Comm_size(comm.comm, &size);
    setup(std::move(boxes));
    if (active) worker = std::thread([this] { run_worker(); });
  }

  void log(Severity s, const std::string& msg) const {
    std::lock_guard lock(log_mutex);  // the step, the worker and a progress thread all log
    if (options.log) return options.log(s, msg);
    if (s == Severity::info && rank != 0) return;
    const char* tag = s == Severity::error ? "error: " : s == Severity::warning ? "warning: " : "";
    std::fprintf(stderr, "heliograph: %s%s\n", tag, msg.c_str());
  }

  // A notice of a long phase, said by rank 0 only (every rank goes through the same phases).
  std::optional<ProgressNotice> progress_on_root(std::string what, std::string why,
                                                 std::function<std::string()> status, std::chrono::milliseconds after,
                                                 std::chrono::milliseconds every) const {
    if (rank != 0) return std::nullopt;
    return std::optional<ProgressNotice>(std::in_place, [this](const std::string& m) { log(Severity::info, m); },
                                         std::move(what), std::move(why), std::move(status), after, every);
  }

  // For what every rank decides alike (a scene skipped, a mode unsupported): one line, not N.
  void log_collective(Severity s, const std::string& msg) const {
    if (rank == 0) log(s, msg);
  }

  void setup(std::vector<CellBox> boxes) {
    if (!config.render.enable) return;
    std::string fit_note;
    config = with_fitted_frame(std::move(config), &fit_note);
    // What keeps this run from drawing what its table asks for, said once by rank 0; on a
    // mistake the checker fails, rendering does not start (the simulation goes on).
    const std::vector<Diagnostic> problems = startup_problems(config);
    for (const Diagnostic& d : problems) log_collective(d.severity, d.key + ": " + d.message);
    if (refuses_to_start(problems)) {
      log_collective(Severity::error, "rendering is not started: the [render] table has the error(s) above "
                                      "(helio-config check FILE lists them with their lines); the simulation goes on");
      return;
    }
    if (!fit_note.empty()) log_collective(Severity::info, fit_note);
    kind = frame_kind(config);
    if (kind.mode == RenderMode::none) {
      log(Severity::info, "rendering is off for this grid: " + kind.inactive);
      return;
    }
    std::string warning;
    const Cadence cadence = resolve_cadence(config, &warning);
    if (!warning.empty()) log(Severity::warning, warning);
    if (!cadence.active()) return;
    clock = CadenceClock(cadence);
    const MetricBuild mb = make_metric_geometry(config.simulation.grid);
    if (mb.error) {
      log(Severity::error, mb.error->key + ": " + mb.error->message);
      return;
    }
    geometry = mb.geometry;
    const int dim = geometry.dim;
    halo = std::make_unique<HaloExchange>(std::move(boxes), global_cells(), dim, comm.comm);
    plan_scenes();
    if (scenes.empty()) {
      log(Severity::warning, "render.enable is true but no scene can be rendered");
      return;
    }
    if (!open_device()) return;
    if (!build_session()) return;
    sink = options.sink ? options.sink : make_sink();
    active = true;
  }

  // External when asked for or when an endpoint is configured anywhere; otherwise embedded,
  // when this program links it. Collective (the embedded start is).
  std::shared_ptr<MessageSink> make_sink() {
    const RenderConfig& r = config.render;
    const char* env = std::getenv("HELIO_COMPOSITOR");
    const std::string endpoint = env && *env ? env : r.compositor.endpoint;
    const bool external = (r.compositor.mode_set && r.compositor.mode == CompositorMode::external) || !endpoint.empty();
    if (!external) {
      if (options.embedded_factory) {
        std::string err;
        if (auto s = options.embedded_factory(config, comm.comm, &err)) {
          log(Severity::info, "compositor: embedded (a thread of simulation rank 0)");
          return s;
        }
        log(Severity::warning, "embedded compositor not started: " + err + "; looking for an external one");
      } else {
        log(Severity::info, "compositor: this program does not link the embedded mode; looking for ./compositor.contact");
      }
    }
    const bool url = endpoint.rfind("tcp://", 0) == 0 || endpoint.rfind("ipc://", 0) == 0;
    log(Severity::info, "compositor: external, contact file " + contact_path_for(endpoint));
    return std::make_shared<ZmqSink>(contact_path_for(endpoint), url ? endpoint : "",
                                     [this](Severity s, const std::string& m) { log(s, m); },
                                     CurveClientFiles{r.compositor.server_key, r.compositor.client_key});
  }

  CellBox global_cells() const {
    CellBox g;
    for (int a = 0; a < config.simulation.grid.dim(); ++a) g.n[a] = config.simulation.grid.resolution[a];
    return g;
  }

  void plan_scenes() {
    const RenderConfig& r = config.render;
    for (const SceneConfig& s : r.scenes) {
      ScenePlan p;
      p.config = s;
      p.lines_only = s.request.quantity == Quantity::FieldLines;
      if (p.lines_only) {
        // The colorbar and the session show |field| in the line colormap.
        p.config.colormap = r.fieldlines.colormap;
        p.config.min = r.fieldlines.min;
        p.config.max = r.fieldlines.max;
        p.config.log = r.fieldlines.log;
      }
      p.map = find_colormap(p.config.colormap);
      if (!p.map) {
        log_collective(Severity::warning, "scene \"" + s.field + "\": unknown colormap " + s.colormap + "; scene skipped");
        continue;
      }
      p.norm = make_normalization(p.config.min, p.config.max, p.config.log);
      p.lut = kind.mode == RenderMode::volume && !p.lines_only ? build_lut(*p.map, s.alpha, r.n_lut)
                                                               : build_slice_lut(*p.map, r.n_lut);
      p.colorbar = colorbar_colors(p.config, r.n_lut);
      p.info.prefix = s.prefix;
      p.info.label = s.label;
      p.info.field = s.field;
      p.info.min = p.config.min;
      p.info.max = p.config.max;
      p.info.log = p.config.log;
      p.info.colormap = p.config.colormap;
      scenes.push_back(std::move(p));
    }
    scene_failed.assign(scenes.size(), false);
    scene_range.assign(scenes.size(), {});
    scene_bytes.assign(scenes.size(), 0);
    warned_non_finite.assign(scenes.size(), false);
    for (const ScenePlan& p : scenes) {
      lines_used = lines_used || p.lines_only || p.config.fieldlines;
      lines_strength = lines_strength || p.lines_only || (p.config.fieldlines && !r.fieldlines.color);
    }
    if (r.fieldlines.enable && !lines_used)
      log(Severity::info, "render.fieldlines.enable is set but no scene draws field lines: none are built");
  }

  bool open_device() {
    MPI_Comm node;
    MPI_Comm_split_type(comm.comm, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
    int node_rank = 0;
    MPI_Comm_rank(node, &node_rank);
    MPI_Comm_free(&node);
    std::string err;
    try {
      cl = open_opencl(config.render.device, node_rank, config.render.device_threads);
      if (!cl->note.empty()) log(Severity::warning, cl->note);
      {
        // Building the programs: fast on PoCL, not on every driver.
        const auto notice = progress_on_root("building the OpenCL programs", "", nullptr, std::chrono::milliseconds(1500),
                                             std::chrono::milliseconds(10000));
        scene_renderer = make_scene_renderer(kind, *cl);
      }
    } catch (const std::exception& e) {
      err = e.what();
    }
    const bool ok = halo->all(err.empty());
    if (!err.empty()) log(Severity::error, "rendering disabled: " + err);
    else if (!ok) log(Severity::error, "rendering disabled: another rank could not open its OpenCL device");
    else log(Severity::info, "OpenCL device: " + cl->description);
    return ok;
  }

  bool build_session() {
    const RenderConfig& r = config.render;
    layout = frame_canvas_layout(config);
    if (const std::string note = dropped_colorbar_note(layout); !note.empty()) log_collective(Severity::warning, note);
    new_session_id();
    session.simulation_name = config.simulation.name;
    session.output_folder = options.output_folder.empty() ? std::filesystem::current_path().string() : options.output_folder;
    session.sim_ranks = static_cast<std::uint32_t>(halo->boxes().size());
    session.composite_mode = kind.composite;
    session.wire_encoding =
        kind.composite == proto::CompositeMode::abuffer ? fragment_encoding(r.wire) : wire_encoding(r.wire);
    session.region_width = static_cast<std::uint32_t>(r.width);
    session.region_height = static_cast<std::uint32_t>(r.height);
    session.canvas_width = static_cast<std::uint32_t>(layout.width);
    session.canvas_height = static_cast<std::uint32_t>(layout.height);
    session.region_x = static_cast<std::uint32_t>(layout.region.x);
    session.region_y = static_cast<std::uint32_t>(layout.region.y);
    session.background = {static_cast<float>(r.background[0]), static_cast<float>(r.background[1]),
                          static_cast<float>(r.background[2])};
    session.frame_timeout_s = r.compositor.frame_timeout;
    for (const ScenePlan& p : scenes) session.scenes.push_back(p.info);
    return true;
  }

  // --- the time-step side ---------------------------------------------------------------

  // Where a render() call started, for its stats.
  struct CallStart {
    Clock::time_point wall;
    double cpu_ms, wait_cpu_ms;
  };
  // One render() call's stats (stats_mutex held).
  void record_call(const CallStart& start, double source_ms, double source_cpu_ms) {
    stats.blocked_ms.push_back(ms_since(start.wall));
    stats.source_ms.push_back(source_ms);
    stats.blocked_cpu_ms.push_back(thread_cpu_ms() - start.cpu_ms);
    stats.source_cpu_ms.push_back(source_cpu_ms);
    stats.wait_cpu_ms.push_back(halo->wait_cpu_ms() - start.wait_cpu_ms);
  }

  void render(std::uint64_t step, double time, FieldSource& simulation) {
    if (!active || finished) return;
    const CallStart start{Clock::now(), thread_cpu_ms(), halo->wait_cpu_ms()};
    // A frame is queued on every rank or on none: were each rank to drop from its own full
    // queue, the compositor would get frames some ranks never send (cut, or held until they
    // time out). So the ranks agree first, before anything is captured; a frame none can take
    // costs the step only this one small reduction (the halo exchange below would wait for the
    // slowest rank anyway).
    std::size_t due = 0;
    std::uint64_t due_bytes = 0;
    for (std::uint32_t s = 0; s < scenes.size(); ++s)
      if (!scene_failed[s]) {
        ++due;
        due_bytes += scene_bytes[s];
      }
    if (due > 0) {
      const std::uint32_t mine =
          (queue.has_room(due, due_bytes) ? 0 : kNoRoom) | (backlogged.load() ? kBacklog : 0) | refusal.load();
      const std::uint32_t agreed = halo->any_bits(mine);
      if (agreed & kRefusalBits) return refused(agreed, due, start);
      if (refusal_logged && accepted_heard.load()) {  // not before: a retry may be refused again
        refusal_logged = false;
        log_collective(Severity::info, "frames are sent to the compositor again: its refusal no longer holds");
      }
      if (agreed & kBacklog) return backlog(due, step, start);
      if (backlog_logged) {
        backlog_logged = false;
        log_collective(Severity::info, "the link to the compositor has caught up: frames are sent again (" +
                                           std::to_string(backlog_skipped) + " skipped on every rank meanwhile)");
        backlog_skipped = 0;
      }
      if (agreed & kNoRoom) {
        if (!warned_skip)
          log_collective(Severity::warning, "frame skipped at step " + std::to_string(step) +
                                                ": the renderer of some rank is still busy with earlier frames (every "
                                                "rank skips it, so no frame is sent in part; counted as dropped; "
                                                "warned once)");
        warned_skip = true;
        return count_skipped(due, false, start);
      }
    }
    TimedSource source(simulation);
    const auto frame = std::make_shared<const FrameSetupResult>(resolve_frame_setup(config, time));
    // Keys the frame's mode ignores: said once per run, by rank 0 (every rank resolves alike).
    for (const Diagnostic& d : frame->setup.warnings)
      if (setup_warned.insert(d.key + ": " + d.message).second) log_collective(Severity::warning, d.key + ": " + d.message);
    std::shared_ptr<const FieldLineInputs> lines = prepare_lines(source);
    std::vector<std::vector<float>> spare_now = take_spare();
    auto scene_t0 = start.wall;  // the lines' preparation counts towards the first scene
    std::vector<std::pair<Job, std::uint64_t>> jobs;  // queued once their ranges are known
    for (std::uint32_t s = 0; s < scenes.size(); ++s) {
      if (scene_failed[s]) continue;
      Job job;
      job.scene = s;
      job.cycle = step;
      job.time = time;
      job.frame = frame;
      std::string err;
      if (scenes[s].lines_only || scenes[s].config.fieldlines) job.lines = lines;
      if (scenes[s].lines_only) {
        if (!lines) {
          scene_failed[s] = true;
          log(Severity::warning, "scene \"" + scenes[s].config.field + "\" skipped: no field lines");
          continue;
        }
      } else if (!prepare_scalar(scenes[s].config.request, source, *halo, geometry.dim, job.blocks, &err,
                                 &spare_now, &job.ghosts)) {
        scene_failed[s] = true;
        log_collective(Severity::warning, "scene \"" + scenes[s].config.field + "\" skipped: " + err);
        continue;
      }
      job.capture_ms = std::chrono::duration<double, std::milli>(Clock::now() - scene_t0).count();
      // Its field data plus 1 MiB for what else it holds (the lines' share, the tiles it
      // becomes), so that the byte budget bounds the count of waiting jobs too.
      std::uint64_t bytes = std::uint64_t{1} << 20;
      for (const ScalarBlock& blk : job.blocks) bytes += blk.data.size() * sizeof(float);
      scene_bytes[s] = bytes;  // the next frame's estimate for has_room()
      jobs.emplace_back(std::move(job), bytes);
      scene_t0 = Clock::now();
    }
    resolve_ranges(jobs);
    for (auto& [job, bytes] : jobs)
      queue.push(std::move(job), bytes);  // has_room() said yes; stats() adds queue.dropped() all the same
    give_spare(std::move(spare_now));  // what this frame did not use
    std::lock_guard lock(stats_mutex);
    record_call(start, source.ms(), source.cpu_ms());
  }

  // Each job's colour range: fixed, or from its data over every rank (one reduction for all the
  // frame's automatic scenes, a second for percentiles; every rank has the same jobs, as every
  // rank skips alike) and its scene's policy. Its share goes to the scene's capture time.
  void resolve_ranges(std::vector<std::pair<Job, std::uint64_t>>& jobs) {
    const auto t0 = Clock::now();
    std::vector<RangeRequest> requests;
    std::vector<std::size_t> asked;  // the job of each request
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const Job& job = jobs[i].first;
      const ScenePlan& plan = scenes[job.scene];
      if (plan.lines_only || range_need(plan.config, scene_range[job.scene]) == RangeNeed::none) continue;
      requests.push_back({&job.blocks, plan.config.log, plan.config.range_percentiles});
      asked.push_back(i);
    }
    const std::vector<std::optional<ValueRange>> data =
        requests.empty() ? std::vector<std::optional<ValueRange>>{} : global_ranges(requests, *halo);
    std::size_t next = 0;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      Job& job = jobs[i].first;
      const std::optional<ValueRange> mine = next < asked.size() && asked[next] == i ? data[next++] : std::nullopt;
      job.range = resolve_range(scenes[job.scene].config, mine, scene_range[job.scene]);
    }
    if (!requests.empty()) jobs[asked[0]].first.capture_ms += ms_since(t0);
  }

  // Some rank's compositor refused its frames: every rank skips this one (counted as dropped
  // and rejected), rank 0 says why once, and each worker gets a probe, which reads the answers
  // and the contact file, so a compositor with the right token is found before the next frame.
  void refused(std::uint32_t agreed, std::size_t due, const CallStart& start) {
    if (!refusal_logged) log_collective(Severity::error, explain_refusals(agreed, sink->contact()));
    refusal_logged = true;
    push_probe();
    count_skipped(due, true, start);
  }

  // A frame every rank skips: its scenes count as dropped (and as rejected, for a refusal);
  // the step paid only the agreement.
  void count_skipped(std::size_t due, bool rejected, const CallStart& start) {
    std::lock_guard lock(stats_mutex);
    stats.frames_dropped += due;
    if (rejected) stats.frames_rejected += due;
    record_call(start, 0.0, 0.0);
  }

  // While every rank skips frames for a refusal or a backlog, the worker would sit idle and
  // never hear the answers that end it: a probe job has it read them (one at a time).
  void push_probe() {
    if (!queue.has_room(1, 0)) return;
    Job probe;
    probe.probe = true;
    queue.push(std::move(probe), 0);
  }

  // Some rank's link has more than kMaxBacklog messages on the way (a slow or broken link):
  // every rank skips this frame rather than let a send find ZeroMQ's queue full and cut it.
  // A probe keeps the worker reading the compositor's progress, so sending resumes when the
  // link catches up.
  void backlog(std::size_t due, std::uint64_t step, const CallStart& start) {
    if (!backlog_logged)
      log_collective(Severity::warning, "frames skipped from step " + std::to_string(step) +
                                            ": the compositor has not yet received more than " +
                                            std::to_string(kMaxBacklog) + " messages of some rank (a slow or broken "
                                            "link?); every rank skips until it catches up, counted as dropped");
    backlog_logged = true;
    backlog_skipped += due;
    push_probe();
    count_skipped(due, false, start);
  }

  // The frame's coarse field (and fine strength) when some scene draws lines. Collective; on
  // failure (a source without the components) every rank warns once and draws no lines.
  std::shared_ptr<const FieldLineInputs> prepare_lines(FieldSource& source) {
    if (!lines_used || lines_failed) return nullptr;
    auto in = std::make_shared<FieldLineInputs>();
    std::string err;
    if (!prepare_fieldline_inputs(config.render.fieldlines, source, *halo, geometry, comm.comm, lines_strength, *in,
                                  &err)) {
      lines_failed = true;
      log(Severity::warning, "field lines disabled: " + err);
      return nullptr;
    }
    if (in->coarse->non_finite_cells > 0 && !warned_lines_nan) {
      warned_lines_nan = true;
      log(Severity::warning, "field lines: " + std::to_string(in->coarse->non_finite_cells) +
                                 " cell(s) with NaN/Inf field components left out of the coarse field (warned once)");
    }
    return in;
  }

  // The frame's line geometry, built once per cycle (the scenes of a frame share it).
  template <class Build>
  const FieldLineFrame& line_frame(const Job& job, Build build) {
    if (!lines_frame || lines_cycle != job.cycle) {
      FieldLineFrame f = build();
      // An automatic colour range follows its policy: the same on every rank, as every rank
      // traces the same lines from the replicated coarse field.
      const FieldLinesConfig& fl = config.render.fieldlines;
      if (!(fl.min < fl.max) && !fl.color && f.error.empty()) {
        // The strengths' own span, not the stand-in an empty or uniform set gets: a frame
        // without lines must not widen a grown range, nor fix a first one.
        std::optional<ValueRange> data;
        if (f.data_min <= f.data_max)
          data = ValueRange{fl.log ? std::max<double>(f.data_min, 1e-6 * f.data_max) : f.data_min, f.data_max};
        const ValueRange r = resolve_range(line_range_scene(fl), data, lines_range);
        if (r.lo != f.color_min || r.hi != f.color_max) recolor_fieldlines(f, fl, r.lo, r.hi, config.render.n_lut);
      }
      lines_frame = std::make_shared<const FieldLineFrame>(std::move(f));
      lines_cycle = job.cycle;
      for (const std::string& n : lines_frame->notes)
        if (lines_noted.insert(n).second) log(Severity::info, n + " (logged once)");
      if (!lines_frame->error.empty()) log(Severity::warning, lines_frame->error);
    }
    return *lines_frame;
  }

  std::vector<const ScalarBlock*> strength_blocks(const Job& job) const {
    std::vector<const ScalarBlock*> out;
    if (job.lines)
      for (const ScalarBlock& b : job.lines->strength) out.push_back(&b);
    return out;
  }

  std::vector<std::vector<float>> take_spare() {
    std::lock_guard lock(spare_mutex);
    return std::exchange(spare, {});
  }
  // Keeps up to one render() call's worth: every scene's blocks and a magnitude's scratch,
  // each all zeros, as prepare_scalar() takes them.
  void give_spare(std::vector<std::vector<float>>&& zeroed) {
    const std::size_t most = (scenes.size() + 1) * halo->local_indices().size();
    std::lock_guard lock(spare_mutex);
    for (std::vector<float>& b : zeroed)
      if (spare.size() < most && !b.empty()) spare.push_back(std::move(b));
  }
  // A job's blocks, once rendered: zeroed here, on the background thread, so that the step
  // does not zero them when it takes them again.
  void give_spare(std::vector<ScalarBlock>& blocks) {
    std::vector<std::vector<float>> buffers;
    for (ScalarBlock& b : blocks) {
      std::fill(b.data.begin(), b.data.end(), 0.0f);
      buffers.push_back(std::move(b.data));
    }
    give_spare(std::move(buffers));
  }

  // --- the background side ----------------------------------------------------------------

  void run_worker() {
    while (auto job = queue.pop()) {
      try {
        process(*job);
      } catch (const std::exception& e) {
        log(Severity::error, std::string("frame not rendered: ") + e.what());
        std::lock_guard lock(stats_mutex);
        ++stats.frames_dropped;
      }
      give_spare(job->blocks);
      queue.done();
    }
  }

  // This rank's blocks' places in the frame's visibility order.
  std::vector<std::uint32_t> order_positions(const FrameSetup& frame) const {
    const FrameOrder order = frame_order(frame, halo->boxes());
    if (!order.error.empty()) throw std::runtime_error("visibility order: " + order.error);
    std::vector<std::uint32_t> mine;
    for (int idx : halo->local_indices()) mine.push_back(order.position[static_cast<std::size_t>(idx)]);
    return mine;
  }

  // After the sink was asked (ready, listen: the answers read): publishes its refusal and its
  // backlog to render()'s agreement. The backlog is taken before a frame's own messages go
  // out, so a frame that alone puts many messages on one link does not hold back the next.
  // Frames sent on a connection that refuses before it ever accepted anything were refused
  // too, so they move from sent to rejected when the refusal is first heard.
  void note_sink() {
    const std::uint32_t bits = refusal_bit(sink->refusal());
    if (bits && !refusal.load() && !sink->accepted()) {
      std::lock_guard lock(stats_mutex);
      frames_sent -= sent_on_connection;
      stats.frames_dropped += sent_on_connection;
      stats.frames_rejected += sent_on_connection;
      sent_on_connection = 0;
    }
    refusal.store(bits);
    accepted_heard.store(sink->accepted());
    backlogged.store(sink->backlog() > kMaxBacklog);
  }

  // Asks the sink (a probe job, or the end of the run) for answers and a new compositor.
  void ask_sink() {
    bool reconnected = false;
    sink->ready(&reconnected);
    if (reconnected) {
      session_announced = false;
      sent_on_connection = 0;
    }
    note_sink();
  }

  void process(Job& job) {
    if (job.probe) return ask_sink();
    const auto t0 = Clock::now();
    const RenderConfig& r = config.render;
    const ScenePlan& plan = scenes[job.scene];
    if (job.frame->error) throw std::runtime_error(job.frame->error->key + ": " + job.frame->error->message);
    const FrameSetup& frame = job.frame->setup;
    if (!job.blocks.empty()) halo->apply(job.blocks, job.ghosts);  // the ghosts, here rather than on the time step
    std::vector<const ScalarBlock*> blocks;
    for (const ScalarBlock& b : job.blocks) blocks.push_back(&b);
    if (plan.lines_only) blocks = strength_blocks(job);  // the lines' strength stands in for the scalar
    const FieldLinesConfig& fl = r.fieldlines;
    const std::vector<std::uint32_t> order = order_positions(frame);
    const FieldLineFrame* lf = nullptr;
    if (job.lines && scene_renderer->draws_lines())
      lf = &line_frame(job, [&] { return scene_renderer->build_lines(frame, *job.lines->coarse, fl, r.n_lut); });
    const std::vector<const ScalarBlock*> strength = strength_blocks(job);
    // PoCL compiles a kernel at its first launch (seconds on a CPU, cached for later runs):
    // the first frame says so when it takes long.
    std::optional<ProgressNotice> first =
        first_frame_rendered ? std::nullopt
                             : progress_on_root("first frame: compiling the OpenCL kernels",
                                                "the driver compiles each at its first use and caches it for later runs",
                                                nullptr, std::chrono::milliseconds(1500), std::chrono::milliseconds(10000));
    const ValueNormalization norm =
        plan.lines_only ? plan.norm : make_normalization(job.range.lo, job.range.hi, plan.config.log);
    SceneOutput f = scene_renderer->render(
        {frame, blocks, plan.lut, norm, r.wire, order, lf, strength, plan.lines_only, fl.tube_px});
    first.reset();
    first_frame_rendered = true;
    if (plan.lines_only && lf) {
      job.colorbar = fieldline_colorbar_scene(plan.config, fl, lf->color_min, lf->color_max);
      job.no_colorbar = !job.colorbar;
    } else if (lf && lf->error.empty()) {
      job.lines_colorbar = lines_colorbar(plan.config, fl, lf->color_min, lf->color_max, r.n_lut);
    }
    const std::uint64_t non_finite = f.non_finite;
    if (non_finite && !warned_non_finite[job.scene]) {
      warned_non_finite[job.scene] = true;  // once per scene: a broken field would flood the log
      log(Severity::warning, "scene \"" + plan.config.field + "\": " + std::to_string(non_finite) +
                                 " NaN/Inf value(s) in the field at cycle " + std::to_string(job.cycle) +
                                 " are drawn transparent (counted in the stats; warned once)");
    }
    send(job, f.tiles);
    std::lock_guard lock(stats_mutex);
    ++stats.frames_rendered;
    stats.non_finite += non_finite;
    stats.render_ms.push_back(job.capture_ms + ms_since(t0));
    stats.device_bytes = scene_renderer->device_bytes();
    last_cycle = job.cycle;
  }

  // Counts an undeliverable frame; warns on the first and then every kDropWarnEvery-th, so a
  // compositor that never comes is visible without flooding the log.
  static constexpr std::uint64_t kDropWarnEvery = 50;
  void note_drop(const std::string& why) {
    std::uint64_t n = 0;
    {
      std::lock_guard lock(stats_mutex);
      n = ++undelivered;
      ++stats.frames_dropped;
    }
    if (n == 1 || n % kDropWarnEvery == 0)
      log(Severity::warning, std::to_string(n) + " frame(s) not delivered so far: " + why);
  }

  void send(const Job& job, std::vector<proto::Tile>& tiles) {
    bool reconnected = false;
    const bool ready = sink->ready(&reconnected);
    if (reconnected) sent_on_connection = 0;
    note_sink();
    if (sink->refusal()) {  // render() skips frames from now on; this one was already rendered
      std::lock_guard lock(stats_mutex);
      ++stats.frames_dropped;
      ++stats.frames_rejected;
      return;
    }
    if (!ready) {
      note_drop("no compositor reachable (is helio-compositor running? see render.compositor.endpoint)");
      return;
    }
    const int k = sink->compositor_ranks();
    std::uint64_t refused = 0;
    if (rank == 0 && (reconnected || !session_announced)) {
      const proto::EncodeResult e = proto::encode(session, sink->token());
      if (!e.ok()) throw std::runtime_error("session message: " + e.error);
      for (int c = 0; c < k; ++c) refused += !sink->send(c, e.bytes);
      session_announced = true;
    }
    const auto& local = halo->local_indices();
    const proto::RoutingShape routing{session.composite_mode, session.sim_ranks, static_cast<std::uint32_t>(k),
                                      session.region_height};
    for (std::size_t i = 0; i < tiles.size(); ++i) {
      proto::Tile& t = tiles[i];
      t.session_id = session.session_id;
      t.cycle = job.cycle;
      t.scene_index = job.scene;
      t.sim_time = job.time;
      t.sim_rank = static_cast<std::uint32_t>(local[i]);
      // The session's composite mode says which compositor ranks get the tile and which rows
      // (proto/composite_routing.hpp, the rule the compositor ranks read too).
      for (const proto::TileDestination& d : proto::tile_destinations(routing, t.order_position)) {
        if (!d.whole_tile) {
          const proto::EncodeResult e = proto::encode(proto::crop_rows(t, d.rows.y0, d.rows.y1), sink->token());
          if (!e.ok()) throw std::runtime_error("tile message: " + e.error);
          refused += !sink->send(static_cast<int>(d.rank), e.bytes);
          continue;
        }
        proto::compact(t);  // row spans when the box holds enough transparent pixels to pay for them
        proto::EncodeResult e = proto::encode(t, sink->token());
        if (!e.ok()) throw std::runtime_error("tile message: " + e.error);
        std::vector<std::uint8_t>().swap(t.pixels);  // the message holds them now (its only destination)
        refused += !sink->send(static_cast<int>(d.rank), std::move(e.bytes));
      }
    }
    if (rank == 0) {
      proto::FrameOverlay o;
      o.session_id = session.session_id;
      o.cycle = job.cycle;
      o.scene_index = job.scene;
      o.sim_time = job.time;
      o.expected_tiles = session.sim_ranks;
      const SceneConfig shown = colorbar_scene(job);
      o.range_min = shown.min;
      o.range_max = shown.max;
      o.overlay = overlay(job, shown);
      const proto::EncodeResult e = proto::encode(o, sink->token());
      if (!e.ok()) throw std::runtime_error("overlay message: " + e.error);
      refused += !sink->send(0, e.bytes);
    }
    if (refused) {
      {
        std::lock_guard lock(stats_mutex);
        stats.messages_dropped += refused;
      }
      note_drop(std::to_string(refused) + " message(s) refused by the compositor connection");
      return;
    }
    std::lock_guard lock(stats_mutex);
    ++frames_sent;
    ++sent_on_connection;
  }

  // The scene as this frame's colorbar and PNG show it: the lines' own when they stand for the
  // scalar, else the scene with the range its colours map this frame.
  SceneConfig colorbar_scene(const Job& job) const {
    if (job.colorbar) return *job.colorbar;
    const ScenePlan& plan = scenes[job.scene];
    return plan.lines_only ? plan.config : with_range(plan.config, job.range);
  }

  proto::DisplayList overlay(const Job& job, const SceneConfig& shown) const {
    CanvasLayout l = layout;
    l.colorbar = l.colorbar && !job.no_colorbar;  // monochrome lines alone have no scale
    const ScenePlan& plan = scenes[job.scene];
    FrameOverlayBuild o = build_frame_overlay(job.frame->setup, config.render, l, shown, plan.colorbar,
                                              job.lines_colorbar ? &*job.lines_colorbar : nullptr);
    if (!o.warning.empty()) log(Severity::warning, o.warning);
    return std::move(o.list);
  }

  // Rank 0 tells the compositor the session is over (its frames and drops since it began).
  void end_session() {
    if (rank != 0 || !sink || !session_announced) return;
    proto::SessionEnd end;
    end.session_id = session.session_id;
    end.last_cycle = last_cycle;
    end.frames_sent = frames_sent - session_start.sent;
    end.frames_dropped = stats.frames_dropped + queue.dropped() - session_start.dropped;
    const proto::EncodeResult e = proto::encode(end, sink->token());
    if (e.ok())
      for (int c = 0; c < sink->compositor_ranks(); ++c) sink->send(c, e.bytes);
  }

  // A new session id, the same on every rank (collective).
  void new_session_id() {
    std::uint64_t id = 0;
    if (rank == 0) id = std::random_device{}() * 0x100000001ull ^ static_cast<std::uint64_t>(::getpid());
    MPI_Bcast(&id, 1, MPI_UINT64_T, 0, comm.comm);
    session.session_id = id;
  }

  bool relayout(std::vector<CellBox> boxes) {
    if (finished) {
      log(Severity::warning, "relayout after finish(): ignored");
      return false;
    }
    if (!active) return true;
    queue.wait_idle();  // the frames captured on the old layout use its halo and block order
    auto next = std::make_unique<HaloExchange>(std::move(boxes), global_cells(), geometry.dim, comm.comm);
    // Every rank holds the same list of blocks, so every rank decides alike.
    if (const std::string why = decomposition_error(next->boxes(), global_cells()); !why.empty()) {
      log_collective(Severity::error, "relayout refused: " + why + "; the blocks stay as they were");
      return false;
    }
    const std::size_t before = halo->boxes().size();
    halo = std::move(next);
    // Scenes skipped because some rank's source could not provide their field get another
    // try: with new blocks the source may well (its arrays were for the old ones).
    scene_failed.assign(scenes.size(), false);
    const std::size_t after = halo->boxes().size();
    if (after != before) {
      // The compositor counts a frame's tiles by its session: end this one once every rank
      // has sent what it captured (the halo's construction above was the meeting point) and
      // begin another with the new count on the next frame.
      end_session();
      new_session_id();
      session.sim_ranks = static_cast<std::uint32_t>(after);
      session_announced = false;
      session_start = {frames_sent, stats.frames_dropped + queue.dropped()};
    }
    log_collective(Severity::info, "relayout: " + std::to_string(after) + " block(s) over " + std::to_string(size) +
                                       " rank(s)" + (after != before ? " (was " + std::to_string(before) +
                                                                           "; a new compositor session)" : ""));
    return true;
  }

  void finish() {
    if (finished) return;
    finished = true;
    if (!active) return;
    queue.close();
    {
      const auto notice = progress_on_root(  // the frames still queued may take a while
          "finishing: rendering the frames still queued", "",
          [this] { return std::to_string(queue.pending()) + " scene frame(s) left on rank 0"; },
          std::chrono::milliseconds(3000), std::chrono::milliseconds(5000));
      if (worker.joinable()) worker.join();
    }
    // The last frames may have been refused after they were sent. Rank 0's session begin is
    // always answered, so rank 0 waits briefly for that answer if none came; the others read
    // what came (their tiles may have preceded the begin and be answered by nothing).
    if (sink) {
      sink->listen(rank == 0 && sent_on_connection > 0 ? std::chrono::milliseconds(1000) : std::chrono::milliseconds(0));
      note_sink();
    }
    // Every rank's frames are sent before rank 0 ends the session, so the end does not
    // overtake the last tiles of a slower rank (the compositor also takes stragglers briefly).
    // The same reduction pools what the ranks heard.
    const std::uint32_t heard = halo->any_bits(refusal.load());
    if ((heard & kRefusalBits) && !refusal_logged) log_collective(Severity::error, explain_refusals(heard, sink->contact()));
    // Ended even when refused: a compositor rank that did take the session frees its place.
    end_session();
    if (sink) sink->close();  // collective: an embedded compositor writes what is in flight
    const std::uint64_t dropped = stats.frames_dropped + queue.dropped();
    if (dropped) log(Severity::warning, std::to_string(dropped) + " frame(s) dropped on this rank");
  }
};

Renderer::Renderer(const Config& config, std::vector<CellBox> local_boxes, MPI_Comm comm, RendererOptions options)
    : impl_(std::make_unique<Impl>(config, std::move(local_boxes), comm, std::move(options))) {}

Renderer::~Renderer() {
  if (impl_) impl_->finish();
}

bool Renderer::active() const { return impl_->active; }

bool Renderer::due(std::uint64_t step, double time) { return impl_->active && impl_->clock.due(step, time); }

void Renderer::render(std::uint64_t step, double time, FieldSource& source) { impl_->render(step, time, source); }

bool Renderer::relayout(std::vector<CellBox> local_boxes) { return impl_->relayout(std::move(local_boxes)); }

void Renderer::finish() { impl_->finish(); }

RendererStats Renderer::stats() const {
  std::lock_guard lock(impl_->stats_mutex);
  RendererStats s = impl_->stats;
  s.frames_dropped += impl_->queue.dropped();
  return s;
}

}  // namespace helio
