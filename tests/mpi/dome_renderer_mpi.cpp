// The Renderer with the 3D dome camera over real MPI ranks: it announces an A-buffer session,
// sends every compositor rank one fragment tile per simulation rank cut to that rank's image
// strip, and the strips merged by depth (compositor/abuffer_merge) and joined equal the
// one-block dome.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "compositor/abuffer_merge.hpp"
#include "compositor/finalize.hpp"
#include "compositor/ordered_reduce.hpp"
#include "proto/messages.hpp"
#include "proto/routing.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/overlay/frame_overlay.hpp"
#include "sim_side/renderer.hpp"
#include "tests/mpi/collecting_sink.hpp"
#include "tests/mpi/mpi_support.hpp"
#include "tests/mpi/tile_gather.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {
namespace {

constexpr int kCompositors = 3;


struct ShellSource : FieldSource {
  std::array<std::int64_t, 3> n{};
  bool moment(const FieldRequest& r, const BlockView& out) override {
    if (r.quantity != Quantity::N) return false;
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
          const double x = (out.box.lo[0] + i + 0.5) / n[0] - 0.5, y = (out.box.lo[1] + j + 0.5) / n[1] - 0.5,
                       z = (out.box.lo[2] + k + 0.5) / n[2] - 0.5;
          const double r2 = std::sqrt(x * x + y * y + z * z);
          out.at(i, j, k) = static_cast<float>(std::exp(-(r2 - 0.3) * (r2 - 0.3) / 0.01) * (0.6 + 0.4 * std::sin(9 * x)));
        }
    return true;
  }
  bool vector_component(VectorField, int, const BlockView&) override { return false; }
};

constexpr const char* kDome = R"(
[simulation]
name = "dome"
[grid]
resolution = [24, 20, 22]
extent = [[-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0]]
[render]
enable = true
interval = 1
resolution = 96
colorbar = false  # a 96^2 dome has no corner room for one (it would warn)
wire = "rgba16f"
axes = true
time_label = true
[render.camera]
mode = "dome"
dome_fov = 200.0
position = [0.13, -0.21, 0.08]  # off the split planes, so rays cross blocks
[render.volume]
samples = 100
early_term_alpha = 1.0
[[render.scene]]
field = "N"
min = 0.0
max = 1.0
alpha = [[0.0, 0.0], [0.2, 0.0], [1.0, 0.3]]
)";

// Decodes what a Renderer sent; returns the tiles of cycle 1 per compositor rank.
std::array<std::vector<proto::Tile>, kCompositors> tiles_by_strip(CollectingSink& sink, int sim_ranks) {
  std::array<std::vector<proto::Tile>, kCompositors> out;
  for (auto& [k, bytes] : sink.sent) {
    proto::DecodeResult d = proto::decode(bytes, sink.tok);
    EXPECT_FALSE(std::holds_alternative<proto::DecodeError>(d)) << std::get<proto::DecodeError>(d).message;
    if (auto* s = std::get_if<proto::SessionBegin>(&d)) {
      EXPECT_EQ(s->composite_mode, proto::CompositeMode::abuffer);
      EXPECT_EQ(s->wire_encoding, proto::PixelEncoding::abuffer16f);
      EXPECT_EQ(s->canvas_width, s->region_width);  // a dome master stays square: no margins
      EXPECT_EQ(s->canvas_height, s->region_height);
    }
    if (auto* o = std::get_if<proto::FrameOverlay>(&d)) {
      EXPECT_EQ(o->expected_tiles, static_cast<std::uint32_t>(sim_ranks));  // per compositor rank
      // axes = true adds nothing to a dome master: the overlay is the one without axes.
      std::string text = kDome;
      text.replace(text.find("axes = true"), 11, "axes = false");
      const Config bare = load_config_string(text, "bare").config;
      const CanvasLayout l = frame_canvas_layout(bare);
      EXPECT_EQ(o->overlay, frame_overlay_at(bare, l, o->sim_time).list);
    }
    if (auto* t = std::get_if<proto::Tile>(&d)) {
      EXPECT_EQ(t->encoding, proto::PixelEncoding::abuffer16f);
      const proto::RowRange rows = proto::strip_rows(t->canvas_height, kCompositors, static_cast<std::uint32_t>(k));
      if (!t->box.empty()) {
        EXPECT_GE(t->box.y0, rows.y0);
        EXPECT_LE(t->box.y1(), rows.y1);
      }
      if (t->cycle == 1) out[static_cast<std::size_t>(k)].push_back(*t);
    }
  }
  return out;
}

Rgb8Image merge_strips(const std::array<std::vector<proto::Tile>, kCompositors>& strips, std::uint32_t size) {
  std::vector<FloatTile> parts;
  for (std::uint32_t c = 0; c < kCompositors; ++c) {
    StripMerge m = merge_strip(strips[c], size, kCompositors, c);
    EXPECT_FALSE(m.error) << m.error.message;
    parts.push_back(std::move(m.tile));
  }
  return to_rgb8(apply_background(ordered_reduce(std::move(parts)), size, size, {0, 0, 0}));
}

TEST(DomeRendererMpi, StripsMergedByDepthEqualTheOneBlockDome) {
  LoadResult lr = load_config_string(kDome, "dome_renderer_mpi");
  for (const Diagnostic& d : lr.diagnostics) ADD_FAILURE() << format(d, "dome_renderer_mpi");
  const Config& cfg = lr.config;
  const CellBox global{{0, 0, 0}, {24, 20, 22}};
  const auto boxes = split_even(global, world_size() == 4 ? std::array<int, 3>{2, 1, 2} : std::array<int, 3>{1, 2, 1});
  ASSERT_EQ(boxes.size(), static_cast<std::size_t>(world_size()));
  auto sink = std::make_shared<CollectingSink>(kCompositors, 3);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 4;
  std::vector<std::string> problems;
  opt.log = [&](Severity s, const std::string& m) {
    if (s != Severity::info) problems.push_back(m);
  };
  ShellSource src;
  src.n = {24, 20, 22};
  {
    Renderer r(cfg, {boxes[static_cast<std::size_t>(world_rank())]}, MPI_COMM_WORLD, opt);
    ASSERT_TRUE(r.active());
    for (std::uint64_t step = 0; step < 2; ++step)
      if (r.due(step, 0.25 * step)) r.render(step, 0.25 * step, src);
    r.finish();
    EXPECT_EQ(r.stats().frames_rendered, 2u);
  }
  EXPECT_TRUE(problems.empty()) << problems.front();
  const auto mine = tiles_by_strip(*sink, world_size());
  std::array<std::vector<proto::Tile>, kCompositors> all;
  for (int c = 0; c < kCompositors; ++c) {
    EXPECT_EQ(mine[static_cast<std::size_t>(c)].size(), 1u) << "one tile per compositor rank and frame";
    all[static_cast<std::size_t>(c)] = gather_tiles(mine[static_cast<std::size_t>(c)], MPI_COMM_WORLD);
  }
  if (world_rank() != 0) return;
  for (auto& strip : all)
    for (proto::Tile& t : strip) t.encoding = proto::PixelEncoding::abuffer16f;  // gather keeps pixels, not all fields
  const Rgb8Image split = merge_strips(all, 96);

  auto one_sink = std::make_shared<CollectingSink>(kCompositors, 3);
  RendererOptions one = opt;
  one.sink = one_sink;
  {
    Renderer single(cfg, {global}, MPI_COMM_SELF, one);
    single.render(1, 0.25, src);
    single.finish();
  }
  const Rgb8Image whole = merge_strips(tiles_by_strip(*one_sink, 1), 96);
  const ImageDiff d = compare(split, whole);
  std::printf("[dome renderer %d ranks, %d strips] %s\n", world_size(), kCompositors, d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1);
  std::int64_t lit = 0;
  for (std::uint8_t v : whole.pixels) lit += v > 10;
  EXPECT_GT(lit, 1000) << "the shell must show";
  save_artifact(split, "dome_renderer_np" + std::to_string(world_size()));
}

}  // namespace
}  // namespace helio::test
