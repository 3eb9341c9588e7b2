// The overlay helio-preview draws is the overlay the Renderer sends: a real Renderer over the
// MPI ranks renders one frame of every scene, and rank 0's decoded FrameOverlay messages must
// equal the preview's display lists for the same config, scene and time, item for item, on a
// canvas of the size the session announces.
#include <gtest/gtest.h>
#include <mpi.h>

#include <map>

#include "proto/messages.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/overlay/preview.hpp"
#include "sim_side/renderer.hpp"

#include "tests/mpi/collecting_sink.hpp"
namespace helio::test {
namespace {

struct ConstantSource : FieldSource {
  bool fill(const BlockView& out) {
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i) out.at(i, j, k) = 0.5f;
    return true;
  }
  bool moment(const FieldRequest&, const BlockView& out) override { return fill(out); }
  bool vector_component(VectorField, int, const BlockView& out) override { return fill(out); }
};

void expect_preview_overlays_equal_the_renderers(const std::string& toml, double time, const std::string& name) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  LoadResult loaded = load_config_string(toml, name);
  for (const Diagnostic& d : loaded.diagnostics)
    if (d.severity == Severity::error) ADD_FAILURE() << format(d, name);
  const Config& cfg = loaded.config;
  const GridConfig& g = cfg.simulation.grid;
  CellBox global;
  for (int a = 0; a < g.dim(); ++a) global.n[a] = g.resolution[static_cast<std::size_t>(a)];
  const std::array<int, 3> parts = g.dim() == 3 ? std::array<int, 3>{size, 1, 1} : std::array<int, 3>{1, size, 1};
  const auto boxes = split_even(global, parts);
  ASSERT_EQ(boxes.size(), static_cast<std::size_t>(size));

  auto sink = std::make_shared<CollectingSink>(1, 3);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 8;
  std::vector<std::string> problems;
  opt.log = [&](Severity s, const std::string& m) {
    if (s != Severity::info) problems.push_back(m);
  };
  {
    Renderer r(cfg, {boxes[static_cast<std::size_t>(rank)]}, MPI_COMM_WORLD, opt);
    ASSERT_TRUE(r.active()) << name;
    ConstantSource src;
    r.render(7, time, src);
    r.finish();
  }
  EXPECT_TRUE(problems.empty()) << name << ": " << problems.front();
  if (rank != 0) return;

  std::map<std::uint32_t, proto::DisplayList> sent;
  std::uint32_t canvas_w = 0, canvas_h = 0;
  for (const auto& [dest, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    ASSERT_FALSE(std::holds_alternative<proto::DecodeError>(d)) << std::get<proto::DecodeError>(d).message;
    if (const auto* o = std::get_if<proto::FrameOverlay>(&d)) {
      EXPECT_DOUBLE_EQ(o->sim_time, time);
      sent[o->scene_index] = o->overlay;
    }
    if (const auto* s = std::get_if<proto::SessionBegin>(&d)) {
      canvas_w = s->canvas_width;
      canvas_h = s->canvas_height;
    }
  }
  ASSERT_EQ(sent.size(), cfg.render.scenes.size()) << name;
  for (std::size_t s = 0; s < cfg.render.scenes.size(); ++s) {
    const Preview p = build_preview(cfg, s, time);
    ASSERT_TRUE(p.ok()) << name;
    EXPECT_EQ(static_cast<std::uint32_t>(p.layout.width), canvas_w) << name;
    EXPECT_EQ(static_cast<std::uint32_t>(p.layout.height), canvas_h) << name;
    EXPECT_GT(p.overlay.items.size(), 5u) << name;  // colorbar and time label
    EXPECT_EQ(p.overlay, sent[static_cast<std::uint32_t>(s)]) << name << ", scene " << s;
  }
  // Different scenes give different overlays, so the comparison above can tell them apart.
  EXPECT_NE(sent[0], sent[1]) << name;
}

TEST(PreviewOverlayMpi, VolumeScenes) {
  expect_preview_overlays_equal_the_renderers(R"(
[simulation]
name = "vol"
[grid]
resolution = [16, 12, 8]
extent = [[0.0, 2.0], [0.0, 1.5], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 96
height = 80
time_label = true
axes = true
[render.volume]
samples = 60
[[render.scene]]
field = "N"
label = "N / n0"
min = 0.1
max = 100.0
log = true
colormap = "cool2warm"
alpha = [[0.0, 0.0], [1.0, 0.3]]
[[render.scene]]
field = "Bmag"
min = 0.0
max = 4.0
colorbar_ticks = [0.0, 1.0, 3.5]
)",
                                              12.345, "volume");
}

TEST(PreviewOverlayMpi, MeridionalScenesWithTheColorbarInside) {
  expect_preview_overlays_equal_the_renderers(R"(
[simulation]
name = "disk"
[grid]
resolution = [32, 16]
extent = [[1.0, 10.0], [0.0, 3.141592653589793]]
[grid.metric]
metric = "spherical"
[render]
enable = true
interval = 1
width = 100
height = 120
colorbar_outside = false
time_label = true
background = [0.9, 0.9, 0.85]
[[render.scene]]
field = "N"
colormap = "plasma"
min = 0.0
max = 1.0
[[render.scene]]
field = "Emag"
label = "|E|"
min = 0.01
max = 10.0
log = true
)",
                                              -0.001, "meridional");
}

}  // namespace
}  // namespace helio::test
