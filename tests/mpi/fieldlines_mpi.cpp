// Field lines through the Renderer over real MPI ranks: the coarse field summed by the one
// MPI_Allreduce, every rank tracing the same lines, each drawing its own part. For 2D flat
// contours, 2D meridional streamlines and 3D tubes, alone and over a scene, the composite of
// all ranks' tiles equals the one-rank Renderer's frame within 1 LSB. Also: lines are built
// only when a scene draws them, and a source without the vector field disables them cleanly.
#include <gtest/gtest.h>
#include <mpi.h>

#include "tests/mpi/collecting_sink.hpp"
#include "tests/mpi/mpi_support.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "proto/messages.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/renderer.hpp"
#include "tests/mpi/tile_gather.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {
namespace {



// Moments and a physical-basis B from analytic functions of the physical coordinates.
struct Source : FieldSource {
  MetricGeometry grid;
  std::function<Vec3(const Vec3&)> b;
  bool has_vectors = true;
  int vector_calls = 0;
  bool moment(const FieldRequest& r, const BlockView& out) override {
    if (r.quantity != Quantity::N) return false;
    fill(out, [&](const Vec3& p) { return 0.5 + 0.3 * std::sin(1.3 * p[0]) * std::cos(0.9 * p[1] + 0.2 * p[2]); });
    return true;
  }
  bool vector_component(VectorField, int c, const BlockView& out) override {
    ++vector_calls;
    if (!has_vectors) return false;
    fill(out, [&](const Vec3& p) { return b(p)[c - 1]; });
    return true;
  }
  template <class F>
  void fill(const BlockView& out, F f) {
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
          Vec3 code{out.box.lo[0] + i + 0.5, out.box.lo[1] + j + 0.5, out.box.lo[2] + k + 0.5};
          for (int a = grid.dim; a < 3; ++a) code[a] = 0.0;
          out.at(i, j, k) = static_cast<float>(f(physical_from_code(grid, code)));
        }
  }
};

Config load(const std::string& text) {
  LoadResult r = load_config_string(text, "fieldlines_mpi");
  for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << format(d, "fieldlines_mpi");
  return r.config;
}

struct RunResult {
  std::map<std::uint32_t, std::vector<proto::Tile>> tiles;  // by scene, of the last cycle
  std::vector<proto::FrameOverlay> overlays;
  std::vector<proto::SessionBegin> sessions;
  std::vector<std::string> warnings, infos;
  int vector_calls = 0;
  RendererStats stats;
};

RunResult run(const Config& cfg, const std::vector<CellBox>& mine, MPI_Comm comm, std::function<Vec3(const Vec3&)> b,
        bool has_vectors = true) {
  RunResult out;
  auto sink = std::make_shared<CollectingSink>(1, 3);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 8;
  opt.log = [&](Severity s, const std::string& m) { (s == Severity::info ? out.infos : out.warnings).push_back(m); };
  Source src;
  src.grid = make_metric_geometry(cfg.simulation.grid).geometry;
  src.b = std::move(b);
  src.has_vectors = has_vectors;
  {
    Renderer r(cfg, mine, comm, opt);
    EXPECT_TRUE(r.active());
    for (std::uint64_t step = 0; step < 2; ++step) r.render(step, 0.1 * step, src);
    r.finish();
    out.stats = r.stats();
  }
  out.vector_calls = src.vector_calls;
  for (auto& [dest, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    EXPECT_FALSE(std::holds_alternative<proto::DecodeError>(d));
    if (auto* t = std::get_if<proto::Tile>(&d); t && t->cycle == 1) out.tiles[t->scene_index].push_back(*t);
    if (auto* o = std::get_if<proto::FrameOverlay>(&d)) out.overlays.push_back(*o);
    if (auto* s = std::get_if<proto::SessionBegin>(&d)) out.sessions.push_back(*s);
  }
  return out;
}

// Every rank renders its block; rank 0 composites and compares with its own one-block run.
void expect_seamless(const std::string& toml, const std::array<int, 3>& parts2, const std::array<int, 3>& parts4,
                     std::function<Vec3(const Vec3&)> b, const std::string& name) {
  const Config cfg = load(toml);
  const GridConfig& g = cfg.simulation.grid;
  CellBox global;
  for (int a = 0; a < g.dim(); ++a) global.n[a] = g.resolution[a];
  const auto boxes = split_even(global, world_size() == 4 ? parts4 : parts2);
  ASSERT_EQ(boxes.size(), static_cast<std::size_t>(world_size()));
  const RunResult split = run(cfg, {boxes[static_cast<std::size_t>(world_rank())]}, MPI_COMM_WORLD, b);
  for (const std::string& w : split.warnings) ADD_FAILURE() << name << ": " << w;
  EXPECT_EQ(split.stats.frames_dropped, 0u);
  // Coarse field and strength from one pass: three components per frame (two frames).
  EXPECT_EQ(split.vector_calls, 6) << name;
  std::map<std::uint32_t, std::vector<proto::Tile>> all;
  for (std::uint32_t s = 0; s < cfg.render.scenes.size(); ++s) {
    ASSERT_EQ(split.tiles.count(s), 1u) << name << " scene " << s;
    all[s] = gather_tiles(split.tiles.at(s), MPI_COMM_WORLD);
  }
  if (world_rank() != 0) return;
  const RunResult one = run(cfg, {global}, MPI_COMM_SELF, b);
  for (std::uint32_t s = 0; s < cfg.render.scenes.size(); ++s) {
    const Rgb8Image a = composite(all[s], cfg.render.width, cfg.render.height, {0, 0, 0});
    const Rgb8Image r = composite(one.tiles.at(s), cfg.render.width, cfg.render.height, {0, 0, 0});
    const ImageDiff d = compare(a, r);
    std::int64_t lit = 0;
    for (std::uint8_t v : r.pixels) lit += v > 0;
    std::printf("[fieldlines mpi %d ranks] %-12s scene %u (%s): %s, %lld lit channels\n", world_size(), name.c_str(), s,
                cfg.render.scenes[s].field.c_str(), d.summary().c_str(), static_cast<long long>(lit));
    EXPECT_LE(d.max_lsb, 1) << name << " scene " << s;
    EXPECT_GT(lit, 500) << name << " scene " << s << " draws something";
    save_artifact(a, "fieldlines_mpi_" + name + "_scene" + std::to_string(s) + "_np" + std::to_string(world_size()));
  }
  // The lines-alone scene's colorbar shows |B| in the line colormap.
  ASSERT_FALSE(one.sessions.empty());
  const proto::SessionBegin& sb = one.sessions.front();
  for (std::uint32_t s = 0; s < cfg.render.scenes.size(); ++s)
    if (cfg.render.scenes[s].field == "fieldlines") {
      EXPECT_EQ(sb.scenes[s].colormap, cfg.render.fieldlines.colormap);
    }
}

Vec3 fadeev(const Vec3& p) {
  const double d = std::cosh(p[1]) + 0.5 * std::cos(p[0]);
  return {std::sinh(p[1]) / d, 0.5 * std::sin(p[0]) / d, 0.0};
}
Vec3 dipole(const Vec3& p) {
  const double r = p[0], th = p[1];
  return {2.0 * std::cos(th) / (r * r * r), std::sin(th) / (r * r * r), 0.0};
}
Vec3 twisted(const Vec3& p) { return {-(p[1] - 1.0) + 0.3, p[0] - 1.2, 0.5 + 0.2 * p[2]}; }

TEST(FieldLinesMpi, FlatContoursAcrossRanks) {
  expect_seamless(R"(
[simulation]
name = "contours"
[grid]
resolution = [96, 48]
extent = [[0.0, 12.566370614359172], [-3.14159, 3.14159]]
[render]
enable = true
interval = 1
width = 192
height = 96
[render.fieldlines]
bin = 2
levels = 12
tube_px = 1.5
[[render.scene]]
field = "N"
fieldlines = true
[[render.scene]]
field = "fieldlines"
)",
                  {2, 1, 1}, {2, 2, 1}, fadeev, "contours");
}

TEST(FieldLinesMpi, MeridionalStreamlinesAcrossRanks) {
  expect_seamless(R"(
[simulation]
name = "meridional"
[grid]
resolution = [64, 48]
extent = [[1.0, 8.0], [0.0, 3.141592653589793]]
[grid.metric]
metric = "qspherical"
qsph_h = 0.2
[render]
enable = true
interval = 1
width = 160
height = 160
[render.fieldlines]
bin = 2
seed_px = 14
log = true
[[render.scene]]
field = "fieldlines"
[[render.scene]]
field = "N"
fieldlines = true
)",
                  {1, 2, 1}, {2, 2, 1}, dipole, "meridional");
}

TEST(FieldLinesMpi, VolumeTubesAcrossRanks) {
  expect_seamless(R"(
[simulation]
name = "tubes"
[grid]
resolution = [24, 24, 20]
extent = [[0.0, 2.4], [0.0, 2.4], [0.0, 2.0]]
[render]
enable = true
interval = 1
width = 96
height = 96
wire = "rgba16f"
[render.volume]
samples = 150
early_term_alpha = 1.0
[render.fieldlines]
bin = 2
seed_px = 12
tube_px = 1.5
[[render.scene]]
field = "N"
min = 0.2
max = 1.0
alpha = [[0.0, 0.0], [1.0, 0.2]]
fieldlines = true
[[render.scene]]
field = "fieldlines"
)",
                  {2, 1, 1}, {2, 1, 2}, twisted, "tubes");
}

TEST(FieldLinesMpi, NothingBuiltWithoutALineScene) {
  const Config cfg = load(R"(
[grid]
resolution = [32, 24]
extent = [[0.0, 1.0], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 64
height = 48
[render.fieldlines]
enable = true
[[render.scene]]
field = "N"
)");
  CellBox global;
  global.n = {32, 24, 1};
  const auto boxes = split_even(global, {world_size(), 1, 1});
  const RunResult r = run(cfg, {boxes[static_cast<std::size_t>(world_rank())]}, MPI_COMM_WORLD, fadeev);
  EXPECT_EQ(r.vector_calls, 0);  // no coarse field, no strength
  EXPECT_TRUE(r.warnings.empty());
  if (world_rank() == 0) {
    bool said = false;
    for (const std::string& m : r.infos) said = said || m.find("no scene draws field lines") != std::string::npos;
    EXPECT_TRUE(said);
  }
}

TEST(FieldLinesMpi, SourceWithoutTheVectorFieldDisablesLines) {
  const Config cfg = load(R"(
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
fieldlines = true
[[render.scene]]
field = "fieldlines"
)");
  CellBox global;
  global.n = {32, 24, 1};
  const auto boxes = split_even(global, {world_size(), 1, 1});
  const RunResult r = run(cfg, {boxes[static_cast<std::size_t>(world_rank())]}, MPI_COMM_WORLD, fadeev, false);
  // The N scene still renders both frames, without lines; the lines-alone scene is skipped.
  EXPECT_EQ(r.stats.frames_rendered, 2u);
  ASSERT_EQ(r.tiles.count(0), 1u);
  EXPECT_EQ(r.tiles.count(1), 0u);
  bool disabled = false, skipped = false;
  for (const std::string& w : r.warnings) {
    disabled = disabled || w.find("field lines disabled") != std::string::npos;
    skipped = skipped || w.find("skipped") != std::string::npos;
  }
  EXPECT_TRUE(disabled);
  EXPECT_TRUE(skipped);
  EXPECT_LE(r.warnings.size(), 3u);  // warned once, not per frame
}

}  // namespace
}  // namespace helio::test
