// A stand-in simulation for the fault tests (tests/daemon/faults_e2e.cpp): real MPI ranks that
// render a small 2D run through the Renderer into the external compositor named by
// HELIO_COMPOSITOR (its contact file), one step every --pace-ms (or slower: a step also waits
// for its frame to leave the render thread), until the file STOP exists
// (rank 0 looks and tells the others) or --max-steps is reached. The test kills and restarts
// compositors, or kills one of these ranks, while it runs.
//
//   mpiexec -n 4 fault_sim OUT STOP [--pace-ms 40] [--max-steps 2000] [--die-rank R --die-at N]
//                          [--frame-timeout S] [--curve KEYDIR]
//
// --curve: connect with CURVE, the key files of `helio-compositor --keygen KEYDIR`.
//
// --frame-timeout: the session's own frame timeout (render.compositor.frame_timeout, 2 s
// unless given); a group started with --frame-timeout overrides it.
//
// --die-rank/--die-at: rank R SIGKILLs itself when its render thread goes to send the first
// message of step N (its sink is wrapped to do so), so that frame's tile from R never leaves
// while the other ranks send theirs: a rank that dies mid-frame, by construction rather than
// by a lucky moment (killing the process right after render() raced the render thread).
//
// Each rank writes its pid to OUT/rank<r>.pid on start. At the end every rank prints
// "fault_sim rank R: rendered=A dropped=B refused=C rejected=D" and rank 0 the sums as
// "fault_sim: steps=S rendered=A dropped=B refused=C rejected=D" (refused: messages its sink
// could not queue; rejected: frames the compositor answered with a refusal). Exit 0 unless the arguments are bad.
#include <mpi.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <fstream>
#include <string>
#include <thread>

#include "sim_side/field/decomposition.hpp"
#include "sim_side/renderer.hpp"
#include "sim_side/transport/zmq_sink.hpp"

namespace {

using namespace helio;

// The dying rank's sink: once armed, the next message its render thread sends kills the
// process instead.
class DyingSink final : public MessageSink {
 public:
  DyingSink(std::shared_ptr<MessageSink> inner, int rank) : inner_(std::move(inner)), rank_(rank) {}
  void arm(long step) {
    step_ = step;
    armed_ = true;
  }
  bool ready(bool* reconnected) override { return inner_->ready(reconnected); }
  int compositor_ranks() const override { return inner_->compositor_ranks(); }
  const proto::SessionToken& token() const override { return inner_->token(); }
  bool send(int compositor_rank, std::vector<std::uint8_t> message) override {
    if (armed_) {
      std::fprintf(stderr, "fault_sim rank %d: killing itself mid-frame at step %ld\n", rank_, step_.load());
      std::fflush(stderr);
      ::kill(::getpid(), SIGKILL);
    }
    return inner_->send(compositor_rank, std::move(message));
  }
  std::optional<proto::AnswerKind> refusal() const override { return inner_->refusal(); }
  bool accepted() const override { return inner_->accepted(); }
  void listen(std::chrono::milliseconds wait) override { inner_->listen(wait); }
  std::uint64_t backlog() const override { return inner_->backlog(); }
  std::string contact() const override { return inner_->contact(); }
  void close() override { inner_->close(); }

 private:
  std::shared_ptr<MessageSink> inner_;
  int rank_;
  std::atomic<bool> armed_{false};
  std::atomic<long> step_{-1};
};

struct Source : FieldSource {
  double phase = 0.0;
  bool moment(const FieldRequest& r, const BlockView& out) override {
    if (r.quantity != Quantity::N) return false;
    for (std::int64_t j = 0; j < out.box.n[1]; ++j)
      for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
        const double x = out.box.lo[0] + i + 0.5, y = out.box.lo[1] + j + 0.5;
        out.at(i, j, 0) = static_cast<float>(0.5 + 0.4 * std::sin(0.3 * x + phase) * std::cos(0.2 * y));
      }
    return true;
  }
  bool vector_component(VectorField, int, const BlockView&) override { return false; }
};

const char* kConfig = R"(
[simulation]
name = "faults"
[grid]
resolution = [32, 32]
extent = [[0.0, 1.0], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 64
height = 64
colorbar = false
[render.compositor]
frame_timeout = 2.0
[[render.scene]]
field = "N"
)";

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (argc < 3) {
    if (rank == 0) std::fprintf(stderr, "usage: fault_sim OUT STOP [--pace-ms N] [--max-steps N]\n");
    MPI_Finalize();
    return 2;
  }
  const std::string out = argv[1], stop = argv[2];
  long pace_ms = 40, max_steps = 2000, die_rank = -1, die_at = -1;
  std::string frame_timeout = "2.0", curve;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--pace-ms") pace_ms = std::atol(argv[i + 1]);
    else if (a == "--max-steps") max_steps = std::atol(argv[i + 1]);
    else if (a == "--die-rank") die_rank = std::atol(argv[i + 1]);
    else if (a == "--die-at") die_at = std::atol(argv[i + 1]);
    else if (a == "--frame-timeout") frame_timeout = argv[i + 1];
    else if (a == "--curve") curve = argv[i + 1];
  }
  std::filesystem::create_directories(out);
  std::ofstream(out + "/rank" + std::to_string(rank) + ".pid") << ::getpid() << "\n";

  std::string config = kConfig;
  config.replace(config.find("frame_timeout = 2.0"), std::string("frame_timeout = 2.0").size(),
                 "frame_timeout = " + frame_timeout);
  if (!curve.empty())  // the key files helio-compositor --keygen CURVE wrote
    config.replace(config.find("[render.compositor]"), std::string("[render.compositor]").size(),
                   "[render.compositor]\nclient_key = \"" + curve + "/client.key\"\nserver_key = \"" + curve +
                       "/server.pub\"");
  const LoadResult lr = load_config_string(config, "fault_sim");
  if (!lr.ok()) {
    if (rank == 0) std::fprintf(stderr, "fault_sim: bad built-in configuration\n");
    MPI_Finalize();
    return 2;
  }
  CellBox global;
  global.n = {32, 32, 1};
  const auto boxes = split_even(global, {size, 1, 1});
  RendererOptions opt;
  opt.output_folder = out;
  opt.queue_frames = 4;
  opt.log = [rank](Severity s, const std::string& m) {
    std::fprintf(stderr, "fault_sim rank %d: %s: %s\n", rank,
                 s == Severity::info ? "info" : s == Severity::error ? "error" : "warning", m.c_str());
  };
  std::shared_ptr<DyingSink> dying;
  if (rank == die_rank) {
    const char* env = std::getenv("HELIO_COMPOSITOR");
    dying = std::make_shared<DyingSink>(std::make_shared<ZmqSink>(contact_path_for(env ? env : ""), "", opt.log), rank);
    opt.sink = dying;
  }
  long steps = 0;
  {
    Renderer r(lr.config, {boxes[static_cast<std::size_t>(rank)]}, MPI_COMM_WORLD, opt);
    Source src;
    for (; steps < max_steps; ++steps) {
      const auto t0 = std::chrono::steady_clock::now();
      src.phase = 0.05 * static_cast<double>(steps);
      // Earlier frames have all left (each step waits for its frame, below), so the next
      // message the armed sink sees is this step's.
      if (dying && steps == die_at) dying->arm(steps);
      const RendererStats before = r.stats();
      const std::uint64_t dropped_before = before.frames_dropped, rendered_before = before.frames_rendered;
      r.render(static_cast<std::uint64_t>(steps), 0.01 * static_cast<double>(steps), src);
      // A frame every rank skipped (a compositor's refusal) is counted in render() itself.
      const bool skipped = r.stats().frames_dropped > dropped_before;
      // A step waits (bounded) until its frame is rendered and sent or dropped, as a simulation
      // slower than its renderer would: the queue never overflows, so frames drop only for want
      // of a compositor, on every rank alike, and a frame is never half-sent by back-pressure.
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (!skipped && r.stats().frames_rendered < rendered_before + 1 && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      int stop_now = rank == 0 && std::filesystem::exists(stop) ? 1 : 0;
      MPI_Bcast(&stop_now, 1, MPI_INT, 0, MPI_COMM_WORLD);
      if (stop_now) {
        ++steps;
        break;
      }
      std::this_thread::sleep_until(t0 + std::chrono::milliseconds(pace_ms));
    }
    r.finish();
    const RendererStats st = r.stats();
    unsigned long long mine[4] = {st.frames_rendered, st.frames_dropped, st.messages_dropped, st.frames_rejected}, sum[4] = {};
    std::fprintf(stderr, "fault_sim rank %d: rendered=%llu dropped=%llu refused=%llu rejected=%llu\n", rank, mine[0],
                 mine[1], mine[2], mine[3]);
    MPI_Reduce(mine, sum, 4, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
    if (rank == 0)
      std::printf("fault_sim: steps=%ld rendered=%llu dropped=%llu refused=%llu rejected=%llu\n", steps, sum[0], sum[1],
                  sum[2], sum[3]);
  }
  std::fflush(stdout);
  MPI_Finalize();
  return 0;
}
