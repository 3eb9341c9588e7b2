// The Renderer end to end on the simulation side, over real MPI ranks: a FieldSource, the
// cadence, the background thread and the messages it sends (decoded here), for a 2D and a
// 3D run. The tiles of all ranks, composited, equal the renderers' one-block image.
#include <gtest/gtest.h>

#include <atomic>
#include <mpi.h>

#include "tests/mpi/collecting_sink.hpp"
#include "tests/mpi/mpi_support.hpp"

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <functional>
#include <cmath>
#include <thread>

#include "compositor/png_writer.hpp"
#include "proto/messages.hpp"
#include "proto/routing.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/renderer.hpp"
#include "tests/mpi/tile_gather.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {
namespace {


// An analytic field in cell-centred code coordinates, the same function the test renders.
double analytic(double x, double y, double z) {
  return 0.5 + 0.35 * std::sin(0.21 * x + 0.4) * std::cos(0.17 * y) + 0.1 * std::cos(0.3 * z);
}

struct AnalyticSource : FieldSource {
  int asked = 0;
  bool poison = false;  // put a NaN into global cell (3, 2, 0)
  std::chrono::milliseconds delay{0};  // the simulation's own time filling the buffer
  bool moment(const FieldRequest& r, const BlockView& out) override {
    if (r.quantity != Quantity::N) return false;
    ++asked;
    std::this_thread::sleep_for(delay);
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i)
          out.at(i, j, k) = static_cast<float>(
              analytic(out.box.lo[0] + i + 0.5, out.box.lo[1] + j + 0.5, out.box.n[2] > 1 || out.box.lo[2] > 0 ? out.box.lo[2] + k + 0.5 : 0.0));
    if (poison && out.box.contains({3, 2, 0})) out.at(3 - out.box.lo[0], 2 - out.box.lo[1], 0) = std::nanf("");
    return true;
  }
  bool vector_component(VectorField, int, const BlockView&) override { return false; }
};

Config load(const std::string& text) {
  LoadResult r = load_config_string(text, "renderer_mpi");
  for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << format(d, "renderer_mpi");
  return r.config;
}

// The frame one renderer draws of `global` as a single block, in this process only (the
// reference the ranks' composite must match).
Rgb8Image one_block_image(const Config& cfg, const CellBox& global, RendererOptions opt, std::uint64_t step, double time) {
  auto sink = std::make_shared<CollectingSink>(2, 7);
  opt.sink = sink;
  opt.log = nullptr;
  Renderer single(cfg, {global}, MPI_COMM_SELF, opt);
  AnalyticSource src;
  single.render(step, time, src);
  single.finish();
  std::vector<proto::Tile> whole;
  for (auto& [k, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    if (auto* t = std::get_if<proto::Tile>(&d)) whole.push_back(*t);
  }
  EXPECT_EQ(whole.size(), 1u);
  return composite(whole, cfg.render.width, cfg.render.height, {0, 0, 0});
}

// Runs three due steps and checks the messages; returns rank 0's composite of the last frame.
void run_case(const std::string& toml, const std::array<int, 3>& parts2, const std::array<int, 3>& parts4,
              const std::string& name) {
  const Config cfg = load(toml);
  const GridConfig& g = cfg.simulation.grid;
  CellBox global;
  for (int a = 0; a < g.dim(); ++a) global.n[a] = g.resolution[a];
  const auto boxes = split_even(global, world_size() == 4 ? parts4 : parts2);
  ASSERT_EQ(boxes.size(), static_cast<std::size_t>(world_size()));
  auto sink = std::make_shared<CollectingSink>(2, 7);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 8;  // the first frame compiles kernels: keep all three (drops are tested elsewhere)
  std::vector<std::string> errors;
  opt.log = [&](Severity s, const std::string& m) {
    if (s != Severity::info) errors.push_back(m);
  };
  Renderer r(cfg, {boxes[static_cast<std::size_t>(world_rank())]}, MPI_COMM_WORLD, opt);
  ASSERT_TRUE(r.active());
  AnalyticSource src;
  src.delay = std::chrono::milliseconds(20);
  int frames = 0;
  for (std::uint64_t step = 0; step < 6; ++step) {
    if (r.due(step, 0.5 * step)) {
      r.render(step, 0.5 * step, src);
      ++frames;
    }
  }
  r.finish();
  EXPECT_EQ(frames, 3);  // interval = 2
  EXPECT_EQ(src.asked, 3);
  EXPECT_TRUE(errors.empty()) << errors.front();
  const RendererStats st = r.stats();
  EXPECT_EQ(st.frames_rendered, 3u);
  EXPECT_EQ(st.frames_dropped, 0u);
  EXPECT_EQ(st.blocked_ms.size(), 3u);
  ASSERT_EQ(st.source_ms.size(), 3u);
  ASSERT_EQ(st.blocked_cpu_ms.size(), 3u);
  ASSERT_EQ(st.source_cpu_ms.size(), 3u);
  ASSERT_EQ(st.wait_cpu_ms.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    // The MPI waits are part of what render() computed, apart from the source's calls.
    EXPECT_GE(st.wait_cpu_ms[i], 0.0);
    EXPECT_LE(st.wait_cpu_ms[i] + st.source_cpu_ms[i], st.blocked_cpu_ms[i] + 0.1);
    EXPECT_GE(st.source_ms[i], 20.0);  // the source's sleep is counted as its own
    EXPECT_LE(st.source_ms[i], st.blocked_ms[i]);  // the source's time is part of what render() held
    // A sleep is wall time, not CPU time; a thread's CPU time cannot pass its wall time (a
    // clock tick of slack).
    EXPECT_LT(st.source_cpu_ms[i], 10.0);
    EXPECT_LE(st.source_cpu_ms[i], st.blocked_cpu_ms[i] + 0.1);
    EXPECT_LE(st.blocked_cpu_ms[i], st.blocked_ms[i] + 1.0);
  }

  // Decode what this rank sent; keep the last frame's tiles.
  std::vector<proto::Tile> last;
  int sessions = 0, overlays = 0, ends = 0;
  for (auto& [k, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    ASSERT_FALSE(std::holds_alternative<proto::DecodeError>(d)) << std::get<proto::DecodeError>(d).message;
    if (auto* t = std::get_if<proto::Tile>(&d)) {
      EXPECT_EQ(static_cast<std::uint32_t>(k), proto::compositor_rank_for(t->order_position, world_size(), 2));
      if (t->cycle == 4) last.push_back(*t);
    }
    if (auto* s = std::get_if<proto::SessionBegin>(&d)) {
      ++sessions;
      EXPECT_EQ(s->sim_ranks, static_cast<std::uint32_t>(world_size()));
      EXPECT_GT(s->canvas_width, s->region_width);  // the outside colorbar margin
      ASSERT_EQ(s->scenes.size(), 1u);
      EXPECT_FALSE(s->scenes[0].colormap.empty());
    }
    if (auto* o = std::get_if<proto::FrameOverlay>(&d)) {
      ++overlays;
      EXPECT_EQ(k, 0);
      EXPECT_GT(o->overlay.items.size(), 5u);  // gradient, frame, ticks, labels, title
    }
    ends += std::holds_alternative<proto::SessionEnd>(d);
  }
  EXPECT_EQ(sessions, world_rank() == 0 ? 2 : 0) << name;  // one per compositor rank
  EXPECT_EQ(overlays, world_rank() == 0 ? 3 : 0) << name;
  EXPECT_EQ(ends, world_rank() == 0 ? 2 : 0) << name;
  ASSERT_EQ(last.size(), 1u);

  const auto all = gather_tiles(last, MPI_COMM_WORLD);
  if (world_rank() != 0) return;
  const Rgb8Image split = composite(all, cfg.render.width, cfg.render.height, {0, 0, 0});

  // The same run on one block, in this process only.
  const Rgb8Image ref = one_block_image(cfg, global, opt, 4, 2.0);
  const ImageDiff d = compare(split, ref);
  std::printf("[renderer %d ranks] %s: %s\n", world_size(), name.c_str(), d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1) << name;
  save_artifact(split, "renderer_" + name + "_np" + std::to_string(world_size()));
}

TEST(RendererMpi, FlatSliceAcrossRanks) {
  run_case(R"(
[simulation]
name = "slice"
[grid]
resolution = [96, 64]
extent = [[-3.0, 3.0], [-2.0, 2.0]]
[render]
enable = true
interval = 2
width = 120
height = 80
[[render.scene]]
field = "N"
min = 0.0
max = 1.0
)",
           {2, 1, 1}, {2, 2, 1}, "flat");
}

// A 24 x 20 x 16 volume under the default camera, one scene.
const char* const kVolumeScene = R"(
[simulation]
name = "volume"
[grid]
resolution = [24, 20, 16]
extent = [[0.0, 3.0], [0.0, 2.5], [0.0, 2.0]]
[render]
enable = true
interval = 2
width = 96
height = 96
wire = "rgba16f"
[render.volume]
samples = 120
early_term_alpha = 1.0
[[render.scene]]
field = "N"
min = 0.2
max = 1.0
alpha = [[0.0, 0.0], [1.0, 0.4]]
colormap = "inferno"
)";

TEST(RendererMpi, VolumeAcrossRanks) {
  run_case(kVolumeScene,
           {2, 1, 1}, {2, 1, 2}, "volume");
}

// This rank's slab of a 2D grid of nx x ny cells, the grid split along x over the ranks.
CellBox my_slab(std::int64_t nx, std::int64_t ny) {
  CellBox global;
  global.n = {nx, ny, 1};
  return split_even(global, {world_size(), 1, 1})[static_cast<std::size_t>(world_rank())];
}

// A renderer log that keeps the warnings in `into`.
std::function<void(Severity, const std::string&)> keep_warnings(std::vector<std::string>& into) {
  return [&into](Severity s, const std::string& m) {
    if (s == Severity::warning) into.push_back(m);
  };
}

// A source that adds into its buffer (as one summing a moment over species does) sees zeros
// on every frame: the blocks the renderer reuses from earlier frames come back zeroed. The
// field does not change with time, so every frame's tiles are the first frame's, bit for bit,
// for a plain moment and for a magnitude (whose scratch buffer is reused too).
TEST(RendererMpi, ASourceThatAddsIntoItsBufferSeesZerosOnEveryFrame) {
  struct Adding : AnalyticSource {
    bool moment(const FieldRequest& r, const BlockView& out) override {
      if (r.quantity != Quantity::N) return false;
      for (std::int64_t k = 0; k < out.box.n[2]; ++k)
        for (std::int64_t j = 0; j < out.box.n[1]; ++j)
          for (std::int64_t i = 0; i < out.box.n[0]; ++i)
            out.at(i, j, k) += static_cast<float>(analytic(out.box.lo[0] + i + 0.5, out.box.lo[1] + j + 0.5, 0.0));
      return true;
    }
    bool vector_component(VectorField f, int c, const BlockView& out) override {
      if (f != VectorField::B) return false;
      for (std::int64_t k = 0; k < out.box.n[2]; ++k)
        for (std::int64_t j = 0; j < out.box.n[1]; ++j)
          for (std::int64_t i = 0; i < out.box.n[0]; ++i)
            out.at(i, j, k) += static_cast<float>(c * analytic(out.box.lo[0] + i + 0.5, out.box.lo[1] + j + 0.5, 0.0));
      return true;
    }
  };
  const Config cfg = load(R"(
[simulation]
name = "adding"
[grid]
resolution = [48, 32]
extent = [[-3.0, 3.0], [-2.0, 2.0]]
[render]
enable = true
interval = 1
width = 96
height = 64
colorbar = false
[[render.scene]]
field = "N"
min = 0.0
max = 1.0
[[render.scene]]
field = "Bmag"
min = 0.0
max = 3.0
)");
  auto sink = std::make_shared<CollectingSink>(1, 7);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 8;
  std::vector<std::string> warnings;
  opt.log = keep_warnings(warnings);
  {
    Renderer r(cfg, {my_slab(48, 32)}, MPI_COMM_WORLD, opt);
    ASSERT_TRUE(r.active());
    Adding src;
    // One frame at a time, so that each takes the buffers the one before gave back (the
    // worker gives them back right after it counts the frame rendered).
    for (std::uint64_t step = 0; step < 4; ++step) {
      r.render(step, 0.0, src);
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
      while (r.stats().frames_rendered < 2 * (step + 1) && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    r.finish();
    EXPECT_EQ(r.stats().frames_rendered, 8u);
  }
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  std::map<std::pair<std::uint64_t, std::uint32_t>, std::vector<proto::Tile>> tiles;  // (cycle, scene)
  for (auto& [k, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    if (auto* t = std::get_if<proto::Tile>(&d)) tiles[{t->cycle, t->scene_index}].push_back(*t);
  }
  for (std::uint32_t scene : {0u, 1u}) {
    const auto& a = tiles[std::make_pair(std::uint64_t{0}, scene)];
    ASSERT_FALSE(a.empty()) << scene;
    for (std::uint64_t cycle = 1; cycle < 4; ++cycle) {
      const auto& b = tiles[std::make_pair(cycle, scene)];
      ASSERT_EQ(a.size(), b.size()) << scene << " " << cycle;
      for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_EQ(a[i].pixels, b[i].pixels) << "scene " << scene << " cycle " << cycle << ": not the first frame's";
    }
  }
}

TEST(RendererMpi, NonFiniteCellsAreCountedAndWarnedOncePerScene) {
  LoadResult lr = load_config_string(R"(
[grid]
resolution = [32, 24]
extent = [[0.0, 1.0], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 64
height = 48
[[render.scene]]
field = "N"
)", "nan");
  ASSERT_TRUE(lr.ok());
  const CellBox mine = my_slab(32, 24);
  RendererOptions opt;
  opt.sink = std::make_shared<CollectingSink>(2, 7);
  opt.queue_frames = 8;
  std::vector<std::string> warnings;
  opt.log = keep_warnings(warnings);
  Renderer r(lr.config, {mine}, MPI_COMM_WORLD, opt);
  AnalyticSource src;
  src.poison = true;
  for (std::uint64_t step = 0; step < 3; ++step) r.render(step, 0.1 * step, src);
  r.finish();
  const bool owner = mine.contains({3, 2, 0});
  const RendererStats st = r.stats();
  EXPECT_EQ(st.frames_rendered, 3u);
  if (owner) {
    ASSERT_EQ(warnings.size(), 1u);  // three frames, one warning
    EXPECT_NE(warnings[0].find("NaN/Inf"), std::string::npos) << warnings[0];
    EXPECT_GT(st.non_finite, 0u);
  } else {
    EXPECT_TRUE(warnings.empty());
  }
}

// A sink that takes its time on one rank: that rank's renderer falls behind.
struct SlowSink : CollectingSink {
  SlowSink(int compositors, std::uint8_t token, bool slow) : CollectingSink(compositors, token), slow(slow) {}
  bool send(int k, std::vector<std::uint8_t> msg) override {
    if (slow) std::this_thread::sleep_for(std::chrono::milliseconds(15));
    return CollectingSink::send(k, std::move(msg));
  }
  bool slow;
};

// One scene of a 32x24 2D grid, a frame every step.
const char* kOneScene32x24 = R"(
[grid]
resolution = [32, 24]
extent = [[0.0, 1.0], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 32
height = 24
[[render.scene]]
field = "N"
)";

// A sink whose link lags: while `lagging`, it reports more messages on the way than the
// renderer lets a link hold.
struct LaggingSink : CollectingSink {
  using CollectingSink::CollectingSink;
  std::uint64_t backlog() const override { return lagging.load() ? 1000 : 0; }
  std::atomic<bool> lagging{false};
};

// The cycles of the tiles `sink` got, as 0/1 over `steps`, gathered from every rank; fails
// where two ranks disagree. Returns this rank's.
std::vector<int> sent_cycles_agree(CollectingSink& sink, int steps) {
  std::vector<int> sent(static_cast<std::size_t>(steps), 0);
  for (auto& [k, bytes] : sink.sent) {
    proto::DecodeResult d = proto::decode(bytes, sink.tok);
    if (auto* t = std::get_if<proto::Tile>(&d)) sent[static_cast<std::size_t>(t->cycle)] = 1;
  }
  std::vector<int> all(static_cast<std::size_t>(steps * world_size()));
  MPI_Allgather(sent.data(), steps, MPI_INT, all.data(), steps, MPI_INT, MPI_COMM_WORLD);
  for (int c = 0; c < steps; ++c)
    for (int q = 0; q < world_size(); ++q)
      EXPECT_EQ(all[static_cast<std::size_t>(q * steps + c)], sent[static_cast<std::size_t>(c)])
          << "cycle " << c << ": rank " << q << " and rank " << world_rank() << " disagree";
  return sent;
}

// One rank's link lags (a slow or broken link to the compositor): every rank skips the same
// frames until it catches up, so no frame is sent in part, and sending resumes after.
TEST(RendererMpi, ALaggingLinkOnOneRankSkipsFramesOnEveryRankAndSendingResumes) {
  LoadResult lr = load_config_string(kOneScene32x24, "lagging_link");
  ASSERT_TRUE(lr.ok());
  {
    // One frame first, so the kernels are compiled (PoCL's cache) before the steps are timed:
    // with a cold cache the first frames take seconds, the background falls behind, and it
    // sees the lag only after frames of the lagging window were let in.
    RendererOptions warm;
    warm.sink = std::make_shared<CollectingSink>(1, 7);
    warm.output_folder = "/tmp";
    Renderer w(lr.config, {my_slab(32, 24)}, MPI_COMM_WORLD, warm);
    AnalyticSource src;
    w.render(0, 0.0, src);
    w.finish();
  }
  auto sink = std::make_shared<LaggingSink>(1, 7);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  std::vector<std::string> warnings;
  opt.log = keep_warnings(warnings);
  Renderer r(lr.config, {my_slab(32, 24)}, MPI_COMM_WORLD, opt);
  ASSERT_TRUE(r.active());
  AnalyticSource src;
  constexpr int kSteps = 40;
  for (std::uint64_t step = 0; step < kSteps; ++step) {
    if (world_rank() == world_size() - 1) sink->lagging = step >= 10 && step < 20;
    r.render(step, 0.1 * step, src);
    // Each step waits for its frame to leave, as in a simulation slower than its renderer.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.finish();
  const std::vector<int> sent = sent_cycles_agree(*sink, kSteps);
  int before = 0, lagged = 0, after = 0;
  for (int c = 0; c < kSteps; ++c) (c < 10 ? before : c < 21 ? lagged : after) += sent[static_cast<std::size_t>(c)];
  EXPECT_EQ(before, 10);
  EXPECT_LE(lagged, 2) << "the frames while the link lags are skipped (one may leave before the lag is seen)";
  EXPECT_GE(after, 18) << "sending resumes once the link has caught up";
  EXPECT_EQ(r.stats().frames_dropped, static_cast<std::uint64_t>(kSteps - before - lagged - after));
  int said = 0;
  for (const std::string& w : warnings) said += w.find("has not yet received more than 96 messages") != std::string::npos;
  EXPECT_EQ(said, world_rank() == 0 ? 1 : 0);
}

// Frames are queued on every rank or on none: with one rank's renderer slow and a queue of
// one frame, frames are skipped, and every rank skips the same ones, so each frame sent is
// sent by every rank (were each rank to drop from its own queue, the compositor would get
// frames some ranks never send).
TEST(RendererMpi, FramesAreSkippedByEveryRankOrByNone) {
  LoadResult lr = load_config_string(kOneScene32x24, "collective_drops");
  ASSERT_TRUE(lr.ok());
  const CellBox mine = my_slab(32, 24);
  auto sink = std::make_shared<SlowSink>(1, 7, world_rank() == 1);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 1;
  opt.queue_bytes = 0;
  std::vector<std::string> warnings;
  opt.log = keep_warnings(warnings);
  Renderer r(lr.config, {mine}, MPI_COMM_WORLD, opt);
  ASSERT_TRUE(r.active());
  AnalyticSource src;
  constexpr int kSteps = 40;
  for (std::uint64_t step = 0; step < kSteps; ++step) {
    r.render(step, 0.1 * step, src);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  r.finish();
  const RendererStats st = r.stats();
  const std::vector<int> sent = sent_cycles_agree(*sink, kSteps);
  int frames = 0;
  for (int c = 0; c < kSteps; ++c) frames += sent[static_cast<std::size_t>(c)];
  std::uint64_t dropped = st.frames_dropped, max_dropped = 0, min_dropped = 0;
  MPI_Allreduce(&dropped, &max_dropped, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&dropped, &min_dropped, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
  if (world_rank() == 0)
    std::printf("[renderer %d ranks] one slow rank, queue of 1: %d of %d frames sent by every rank, %llu skipped\n",
                world_size(), frames, kSteps, static_cast<unsigned long long>(dropped));
  EXPECT_EQ(min_dropped, max_dropped);
  EXPECT_EQ(static_cast<std::uint64_t>(frames) + dropped, static_cast<std::uint64_t>(kSteps));
  if (world_size() > 1) {
    EXPECT_GT(dropped, 0u) << "the slow rank should have made the ranks skip frames";
    EXPECT_GT(frames, 0);
    if (world_rank() == 0) {
      ASSERT_FALSE(warnings.empty());
      EXPECT_NE(warnings[0].find("frame skipped"), std::string::npos) << warnings[0];
    }
  }
}

// A key the frame's mode ignores is said once per run, by rank 0, not dropped nor repeated
// per frame (before, only helio-preview printed these).
TEST(RendererMpi, FrameSetUpWarningsAreLoggedOncePerRun) {
  LoadResult lr = load_config_string(R"(
[grid]
resolution = [16, 12]
extent = [[0.0, 1.0], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 16
height = 12
[render.extent]
x3 = [0.0, 0.5]
[[render.scene]]
field = "N"
)", "setup_warnings");
  ASSERT_TRUE(lr.ok());
  const CellBox mine = my_slab(16, 12);
  RendererOptions opt;
  opt.sink = std::make_shared<CollectingSink>(1, 7);
  opt.output_folder = "/tmp";
  opt.queue_frames = 8;
  std::vector<std::string> warnings;
  opt.log = keep_warnings(warnings);
  Renderer r(lr.config, {mine}, MPI_COMM_WORLD, opt);
  ASSERT_TRUE(r.active());
  AnalyticSource src;
  for (std::uint64_t step = 0; step < 3; ++step) r.render(step, 0.1 * step, src);
  r.finish();
  int said = 0;
  for (const std::string& w : warnings) said += w.find("render.extent.x3: ignored: the grid is 2D") != std::string::npos;
  EXPECT_EQ(said, world_rank() == 0 ? 1 : 0) << (warnings.empty() ? "" : warnings.front());
}

// What helio-config check fails, the renderer refuses at its start, with the checker's lines
// (rank 0 says them once); the simulation's calls go on as no-ops. The spec's own rule (an
// unknown species skips its scene) only warns, and the other scenes render.
TEST(RendererMpi, ATableTheCheckerFailsIsNotStartedAndTheSpecsSkipOnlyWarns) {
  const std::string base = R"(
[grid]
resolution = [16, 12]
extent = [[0.0, 1.0], [0.0, 1.0]]
[[particles.species]]
label = "e-"
[render]
enable = true
interval = 1
width = 16
height = 12
[[render.scene]]
field = "N"
)";
  const CellBox mine = my_slab(16, 12);
  struct Said {
    std::vector<std::pair<Severity, std::string>> lines;
    int count(Severity s, const std::string& what) const {
      int n = 0;
      for (const auto& [sev, m] : lines) n += sev == s && m.find(what) != std::string::npos;
      return n;
    }
  };
  const auto run = [&](const std::string& tail, Said& said) {
    LoadResult lr = load_config_string(base + tail, "refused");
    EXPECT_TRUE(lr.ok());
    RendererOptions opt;
    opt.sink = std::make_shared<CollectingSink>(1, 7);
    opt.output_folder = "/tmp";
    opt.log = [&said](Severity s, const std::string& m) { said.lines.emplace_back(s, m); };
    Renderer r(lr.config, {mine}, MPI_COMM_WORLD, opt);
    AnalyticSource src;
    for (std::uint64_t step = 0; step < 2; ++step) r.render(step, 0.1 * step, src);
    r.finish();
    return r.active() ? r.stats().frames_rendered : std::uint64_t{0};
  };
  const int me = world_rank() == 0 ? 1 : 0;
  Said typo;
  EXPECT_EQ(run("[render.volume]\nsampels = 10\n[render.camra]\nmode = \"dome\"\n", typo), 0u);
  EXPECT_EQ(typo.count(Severity::error, "render.camra: unknown table; did you mean `camera`?"), me);
  EXPECT_EQ(typo.count(Severity::error, "render.volume.sampels: unknown key; did you mean `samples`?"), me);
  EXPECT_EQ(typo.count(Severity::error, "rendering is not started"), me);
  Said twice;
  run("[[render.scene]]\nfield = \"N\"\n", twice);
  EXPECT_EQ(twice.count(Severity::error, "render.scene[1].prefix: writes the same files as render.scene[0]"), me);
  Said species;
  EXPECT_EQ(run("[[render.scene]]\nfield = \"N_2\"\n", species), 2u) << "the other scene renders";
  EXPECT_EQ(species.count(Severity::warning, "render.scene[1].field: scene skipped: species 2 does not exist"), me);
  EXPECT_EQ(species.count(Severity::error, "rendering is not started"), 0);
}

TEST(RendererMpi, WithoutACompositorTheRunGoesOnAndDropsAreCounted) {
  LoadResult lr = load_config_string(R"(
[grid]
resolution = [16, 12]
extent = [[0.0, 1.0], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 32
height = 24
[render.compositor]
endpoint = "/nonexistent/compositor.contact"
[[render.scene]]
field = "N"
)", "nocompositor");
  ASSERT_TRUE(lr.ok());
  const CellBox mine = my_slab(16, 12);
  RendererOptions opt;  // no sink given: the real ZeroMQ path, with nothing at the other end
  opt.queue_frames = 128;
  std::vector<std::string> warnings;
  opt.log = keep_warnings(warnings);
  const auto t0 = std::chrono::steady_clock::now();
  Renderer r(lr.config, {mine}, MPI_COMM_WORLD, opt);
  ASSERT_TRUE(r.active());
  AnalyticSource src;
  for (std::uint64_t step = 0; step < 100; ++step) r.render(step, 0.1 * step, src);
  r.finish();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RendererStats st = r.stats();
  EXPECT_EQ(st.frames_rendered, 100u);
  EXPECT_EQ(st.frames_dropped, 100u);
  // The first drop and every 50th warn, then finish() reports the total: 4 lines, not 100.
  ASSERT_EQ(warnings.size(), 4u);
  EXPECT_NE(warnings[0].find("not delivered"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("50 frame(s)"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[3].find("100 frame(s) dropped"), std::string::npos) << warnings[3];
  EXPECT_LT(s, 60.0);  // never a hang
}

// A code that rebalances between frames: first its blocks move between ranks (the same
// blocks, each on another rank), then their number changes (P + 1 blocks in the other
// direction, two of them on rank 0). Every frame equals the one-block image within 1 LSB;
// the compositor keeps the session while the count holds and gets a new one with the new
// count; blocks that do not tile the grid are refused on every rank, the layout kept.
TEST(RendererMpi, RelayoutMovesBlocksBetweenRanksAndFramesStaySeamless) {
  const Config cfg = load(kVolumeScene);
  const int p = world_size(), me = world_rank();
  CellBox global;
  global.n = {24, 20, 16};
  const auto slabs = split_even(global, {p, 1, 1});
  const auto bars = split_even(global, {1, p + 1, 1});
  auto sink = std::make_shared<CollectingSink>(2, 7);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 8;
  std::vector<std::string> errors;
  opt.log = [&](Severity s, const std::string& m) {
    if (s != Severity::info) errors.push_back(m);
  };
  Renderer r(cfg, {slabs[static_cast<std::size_t>(me)]}, MPI_COMM_WORLD, opt);
  ASSERT_TRUE(r.active());
  struct Asked : AnalyticSource {  // which blocks the renderer asks this rank for
    std::vector<CellBox> boxes;
    bool moment(const FieldRequest& q, const BlockView& out) override {
      boxes.push_back(out.box);
      return AnalyticSource::moment(q, out);
    }
  } src;
  r.render(0, 0.0, src);
  ASSERT_TRUE(r.relayout({slabs[static_cast<std::size_t>((me + 1) % p)]}));  // moved, same count
  r.render(2, 1.0, src);
  std::vector<CellBox> mine{bars[static_cast<std::size_t>(me + 1)]};
  if (me == 0) mine.push_back(bars[0]);
  ASSERT_TRUE(r.relayout(mine));  // P + 1 blocks
  // A gap: rank 0 forgets its second block. Refused everywhere; the P + 1 blocks stay.
  std::vector<CellBox> gap{bars[static_cast<std::size_t>(me + 1)]};
  EXPECT_FALSE(r.relayout(gap));
  r.render(4, 2.0, src);
  r.finish();
  std::vector<CellBox> expected{slabs[static_cast<std::size_t>(me)], slabs[static_cast<std::size_t>((me + 1) % p)]};
  expected.insert(expected.end(), mine.begin(), mine.end());
  EXPECT_EQ(src.boxes, expected);
  if (me == 0) {
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("relayout refused: the " + std::to_string(p) + " blocks hold"), std::string::npos) << errors[0];
  } else {
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
  EXPECT_EQ(r.stats().frames_rendered, 3u);

  std::map<std::uint64_t, std::vector<proto::Tile>> by_cycle;
  std::vector<std::uint32_t> session_ranks;
  std::set<std::uint64_t> session_ids;
  int ends = 0;
  for (auto& [k, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    ASSERT_FALSE(std::holds_alternative<proto::DecodeError>(d));
    if (auto* t = std::get_if<proto::Tile>(&d)) {
      by_cycle[t->cycle].push_back(*t);
      session_ids.insert(t->session_id);
    }
    if (auto* b = std::get_if<proto::SessionBegin>(&d))
      if (k == 0) session_ranks.push_back(b->sim_ranks);
    ends += std::holds_alternative<proto::SessionEnd>(d);
  }
  ASSERT_EQ(by_cycle.size(), 3u);
  EXPECT_EQ(by_cycle[0].size(), 1u);
  EXPECT_EQ(by_cycle[2].size(), 1u);
  EXPECT_EQ(by_cycle[4].size(), me == 0 ? 2u : 1u);
  EXPECT_EQ(session_ids.size(), 2u);  // the count changed once
  if (me == 0) {
    EXPECT_EQ(session_ranks, (std::vector<std::uint32_t>{static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(p + 1)}));
    EXPECT_EQ(ends, 4);  // each session ended on both compositor ranks
  }

  // The one-block image, in this process only, against each frame.
  std::optional<Rgb8Image> ref;
  if (me == 0) ref = one_block_image(cfg, global, opt, 0, 0.0);
  for (std::uint64_t cycle : {0, 2, 4}) {
    const auto all = gather_tiles(by_cycle[cycle], MPI_COMM_WORLD);
    if (me != 0) continue;
    const ImageDiff d = compare(composite(all, 96, 96, {0, 0, 0}), *ref);
    std::printf("[relayout %d ranks] cycle %llu: %s\n", p, static_cast<unsigned long long>(cycle), d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << "cycle " << cycle;
  }
}

}  // namespace
}  // namespace helio::test
