// helio-demo's core loop over 2 and 4 real MPI ranks: every due frame yields one tile per
// rank, and the composite of the ranks' tiles equals a one-rank run of the same frame within
// 1 LSB, for the islands (2D, an uneven explicit decomposition) and turbulence (3D, the
// MPI_Dims_create layout) problems.
#include <gtest/gtest.h>
#include <mpi.h>

#include "tests/mpi/collecting_sink.hpp"
#include "tests/mpi/mpi_support.hpp"

#include <map>

#include "examples/demo_layout.hpp"
#include "examples/demo_options.hpp"
#include "examples/demo_run.hpp"
#include "proto/messages.hpp"
#include "tests/mpi/tile_gather.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {
namespace {


using FrameKey = std::pair<std::uint64_t, std::uint32_t>;  // cycle, scene

struct Run {
  demo::DemoResult result;
  std::map<FrameKey, std::vector<proto::Tile>> tiles;
  std::vector<std::string> problems;  // warnings and errors logged
};

Run run(const Config& cfg, const demo::DemoOptions& opt, MPI_Comm comm) {
  Run out;
  auto sink = std::make_shared<CollectingSink>(1, 5);
  RendererOptions ro;
  ro.sink = sink;
  ro.output_folder = "/tmp";
  ro.log = [&](Severity s, const std::string& m) {
    if (s != Severity::info) out.problems.push_back(m);
  };
  out.result = demo::run_demo(cfg, opt, comm, ro);
  for (const auto& [dest, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    EXPECT_FALSE(std::holds_alternative<proto::DecodeError>(d));
    if (auto* t = std::get_if<proto::Tile>(&d)) out.tiles[{t->cycle, t->scene_index}].push_back(*t);
  }
  return out;
}

void run_case(const std::string& toml, const std::string& name) {
  const LoadResult cfg = load_config_string(toml, name);
  for (const Diagnostic& d : cfg.diagnostics) ADD_FAILURE() << format(d, name);
  const demo::DemoLoad demo = demo::load_demo_string(toml, name, cfg.config.simulation);
  for (const Diagnostic& d : demo.diagnostics) ADD_FAILURE() << format(d, name);
  ASSERT_TRUE(cfg.ok() && demo.ok());
  const std::size_t scenes = cfg.config.render.scenes.size();

  Run split = run(cfg.config, demo.options, MPI_COMM_WORLD);
  ASSERT_FALSE(split.result.error) << split.result.error->message;
  EXPECT_TRUE(split.problems.empty()) << split.problems.front();
  const std::vector<std::uint64_t> due{0, 2, 4, 6};  // interval = 2 over steps 0..6
  EXPECT_EQ(split.result.due_steps, due);
  EXPECT_EQ(split.result.stats.frames_rendered, due.size() * scenes);
  EXPECT_EQ(split.result.stats.frames_dropped, 0u);
  // One tile per due frame on this rank, from this rank.
  ASSERT_EQ(split.tiles.size(), due.size() * scenes) << name;
  for (const auto& [key, tiles] : split.tiles) {
    ASSERT_EQ(tiles.size(), 1u) << name << " cycle " << key.first << " scene " << key.second;
    EXPECT_EQ(tiles[0].sim_rank, static_cast<std::uint32_t>(world_rank()));
  }

  // The composite of all ranks' tiles, against one rank running the whole grid.
  std::map<FrameKey, std::vector<proto::Tile>> all;
  for (const auto& [key, tiles] : split.tiles) {
    auto gathered = gather_tiles(tiles, MPI_COMM_WORLD);  // same keys, same order on every rank
    if (world_rank() == 0) all[key] = std::move(gathered);
  }
  if (world_rank() != 0) return;
  ASSERT_EQ(all.begin()->second.size(), static_cast<std::size_t>(world_size()));
  demo::DemoOptions one_rank = demo.options;
  one_rank.decomposition.clear();
  Run whole = run(cfg.config, one_rank, MPI_COMM_SELF);
  ASSERT_FALSE(whole.result.error);
  const RenderConfig& r = cfg.config.render;
  int worst = 0;
  for (const auto& [key, tiles] : all) {
    ASSERT_EQ(whole.tiles[key].size(), 1u);
    const Rgb8Image a = composite(tiles, static_cast<std::uint32_t>(r.width), static_cast<std::uint32_t>(r.height), {0, 0, 0});
    const Rgb8Image b = composite(whole.tiles[key], static_cast<std::uint32_t>(r.width), static_cast<std::uint32_t>(r.height), {0, 0, 0});
    const ImageDiff d = compare(a, b);
    worst = std::max(worst, d.max_lsb);
    EXPECT_LE(d.max_lsb, 1) << name << " cycle " << key.first << " scene " << key.second << ": " << d.summary();
    if (key.first == due.back()) {
      std::printf("[demo %d ranks] %s scene %u: %s\n", world_size(), name.c_str(), key.second, d.summary().c_str());
      save_artifact(a, "demo_" + name + "_scene" + std::to_string(key.second) + "_np" + std::to_string(world_size()));
    }
  }
}

TEST(DemoMpi, IslandsUnevenExplicitDecomposition) {
  const std::string parts = world_size() == 4 ? "[4, 1]" : "[1, 2]";
  run_case(R"([simulation]
name = "islands_mpi"
[grid]
resolution = [61, 47]
extent = [[-10.0, 10.0], [-8.0, 8.0]]
[[particles.species]]
[[particles.species]]
[demo]
problem = "islands"
steps = 6
dt = 2.0
decomposition = )" + parts + R"(
[render]
enable = true
interval = 2
width = 96
height = 80
[[render.scene]]
field = "N"
log = true
min = 0.1
max = 10.0
[[render.scene]]
field = "Jz"
min = -1.0
max = 1.0
colormap = "cool2warm"
)",
           "islands");
}

TEST(DemoMpi, TurbulenceVolumeDimsCreateLayout) {
  run_case(R"([simulation]
name = "turbulence_mpi"
[grid]
resolution = [24, 20, 18]
extent = [[0.0, 6.0], [0.0, 5.0], [0.0, 4.5]]
[[particles.species]]
[[particles.species]]
[demo]
problem = "turbulence"
steps = 6
dt = 0.5
seed = 3
[render]
enable = true
interval = 2
width = 64
height = 64
wire = "rgba16f"
[render.volume]
samples = 100
early_term_alpha = 1.0
[[render.scene]]
field = "N"
min = 0.0
max = 1.5
colormap = "cool2warm"
alpha = [[0.0, 0.0], [1.0, 0.4]]
[[render.scene]]
field = "Bmag"
min = 0.0
max = 4.0
alpha = [[0.0, 0.0], [1.0, 0.5]]
)",
           "turbulence");
}

TEST(DemoMpi, DimsCreateLayoutTilesTheGrid) {
  GridConfig g;
  g.resolution = {24, 20, 18};
  const demo::Layout l = demo::choose_layout(g, demo::DemoOptions{}, world_size());
  ASSERT_FALSE(l.error);
  EXPECT_EQ(l.parts[0] * l.parts[1] * l.parts[2], world_size());
  EXPECT_EQ(l.parts[0], 2);  // MPI_Dims_create: [2, 1, 1] for 2 ranks, [2, 2, 1] for 4
  EXPECT_EQ(l.parts[1], world_size() / 2);
  std::int64_t cells = 0;
  for (const CellBox& b : l.boxes) cells += b.cells();
  EXPECT_EQ(cells, 24 * 20 * 18);
  // Too many ranks for the grid: a clear error, not a crash.
  GridConfig thin;
  thin.resolution = {1, 1};
  const demo::Layout bad = demo::choose_layout(thin, demo::DemoOptions{}, world_size());
  ASSERT_TRUE(bad.error);
  EXPECT_NE(bad.error->message.find("set [demo] decomposition"), std::string::npos) << bad.error->message;
}

}  // namespace
}  // namespace helio::test
