// End-to-end driver: real simulation ranks (this program under mpiexec) render a 2D run, a 3D
// run and a 3D dome (fragments merged by depth) through the Renderer into a compositor, either an external helio-compositor group
// (found through HELIO_COMPOSITOR) or the embedded one; rank 0 then waits for the PNGs and
// checks each against the in-process composite of a one-block render of the same frame.
// Run by tests/pipeline_e2e.sh, which starts and stops the external group and the tap.
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "compositor/png_reader.hpp"
#include "embedded/embedded_compositor.hpp"
#include "proto/messages.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/overlay/frame_overlay.hpp"
#include "sim_side/renderer.hpp"
#include "tests/render_harness.hpp"

namespace fs = std::filesystem;
using namespace helio;

namespace {

struct Source : FieldSource {
  bool moment(const FieldRequest& r, const BlockView& out) override {
    if (r.quantity != Quantity::N) return false;
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
          const double x = out.box.lo[0] + i + 0.5, y = out.box.lo[1] + j + 0.5, z = out.box.lo[2] + k + 0.5;
          out.at(i, j, k) = static_cast<float>(0.5 + 0.4 * std::sin(0.3 * x) * std::cos(0.23 * y + 0.1 * z));
        }
    return true;
  }
  bool vector_component(VectorField, int, const BlockView&) override { return false; }
};

struct Sink : MessageSink {  // collects the one-block reference frame's tiles
  std::vector<proto::Tile> tiles;
  proto::SessionToken tok{};
  bool ready(bool*) override { return true; }
  int compositor_ranks() const override { return 1; }
  const proto::SessionToken& token() const override { return tok; }
  bool send(int, std::vector<std::uint8_t> m) override {
    proto::DecodeResult d = proto::decode(m, tok);
    if (auto* t = std::get_if<proto::Tile>(&d)) tiles.push_back(std::move(*t));
    return true;
  }
};

int check(const Config& cfg, const fs::path& out, int cycles) {
  const CanvasLayout layout = frame_canvas_layout(cfg);
  CellBox global;
  for (int a = 0; a < cfg.simulation.grid.dim(); ++a) global.n[a] = cfg.simulation.grid.resolution[a];
  int bad = 0;
  for (int c = 0; c < cycles; ++c) {
    char name[64];
    std::snprintf(name, sizeof name, "N_%08d.png", c);
    const fs::path png = out / cfg.simulation.name / "renders" / name;
    for (int wait = 0; wait < 300 && !fs::exists(png); ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const PngReadResult r = read_png(png.string());
    if (!r.ok()) {
      std::printf("pipeline: %s: %s\n", png.c_str(), r.error.c_str());
      ++bad;
      continue;
    }
    auto sink = std::make_shared<Sink>();
    RendererOptions o;
    o.sink = sink;
    o.log = [](Severity s, const std::string& m) {
      if (s != Severity::info) std::printf("pipeline: reference render: %s\n", m.c_str());
    };
    {
      Renderer one(cfg, {global}, MPI_COMM_SELF, o);
      Source src;
      one.render(static_cast<std::uint64_t>(c), 0.25 * c, src);
      one.finish();
      if (!one.active() || one.stats().frames_rendered != 1) std::printf("pipeline: reference render failed\n");
    }
    if (sink->tiles.size() != 1) std::printf("pipeline: reference gave %zu tiles\n", sink->tiles.size());
    const Rgb8Image ref = test::composite(sink->tiles, cfg.render.width, cfg.render.height,
                                          {static_cast<float>(cfg.render.background[0]),
                                           static_cast<float>(cfg.render.background[1]),
                                           static_cast<float>(cfg.render.background[2])});
    int max_lsb = 0;
    const bool size_ok = r.image.width == layout.width && r.image.height == layout.height && r.image.channels == 3;
    for (int y = 0; size_ok && y < cfg.render.height; ++y)
      for (int x = 0; x < cfg.render.width; ++x)
        for (int ch = 0; ch < 3; ++ch)
          max_lsb = std::max(max_lsb, std::abs(int{r.image.pixel(layout.region.x + x, layout.region.y + y)[ch]} -
                                               int{ref.pixels[3 * (std::size_t(y) * cfg.render.width + x) + ch]}));
    std::printf("pipeline: %s %dx%d, region max %d LSB from the one-block composite\n", png.c_str(), r.image.width,
                r.image.height, max_lsb);
    bad += !size_ok || max_lsb > 1;
  }
  return bad;
}

Config load(const std::string& text) {
  LoadResult r = load_config_string(text, "pipeline");
  for (const Diagnostic& d : r.diagnostics) std::printf("%s\n", format(d, "pipeline").c_str());
  return r.config;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (argc != 3) {
    if (rank == 0) std::fprintf(stderr, "usage: pipeline_driver external|embedded OUTPUT_DIR\n");
    MPI_Finalize();
    return 2;
  }
  const bool embedded = std::string(argv[1]) == "embedded";
  const fs::path out = fs::absolute(argv[2]);
  const std::string mode = embedded ? "embedded" : "external";
  const Config flat = load("[simulation]\nname = \"flat_" + mode + "\"\n[grid]\nresolution = [64, 48]\n"
                           "extent = [[0.0, 2.0], [0.0, 1.5]]\n[render]\nenable = true\ninterval = 1\nwidth = 96\n"
                           "height = 72\n[render.compositor]\nmode = \"" + mode + "\"\n"
                           "frame_timeout = 20.0\n[[render.scene]]\nfield = \"N\"\n");
  const Config vol = load("[simulation]\nname = \"volume_" + mode + "\"\n[grid]\nresolution = [24, 20, 16]\n"
                          "extent = [[0.0, 3.0], [0.0, 2.5], [0.0, 2.0]]\n[render]\nenable = true\ninterval = 1\n"
                          "width = 80\nheight = 80\nwire = \"rgba16f\"\n[render.volume]\nsamples = 100\n"
                          "early_term_alpha = 1.0\n[render.compositor]\nmode = \"" + mode + "\"\nframe_timeout = 20.0\n"
                          "[[render.scene]]\nfield = \"N\"\nmin = 0.2\nalpha = [[0.0, 0.0], [1.0, 0.5]]\n");
  // The eye inside the box: every rank's fragments cover the whole frame and merge by depth.
  const Config dome = load("[simulation]\nname = \"dome_" + mode + "\"\n[grid]\nresolution = [20, 20, 20]\n"
                           "extent = [[0.0, 2.0], [0.0, 2.0], [0.0, 2.0]]\n[render]\nenable = true\ninterval = 1\n"
                           "resolution = 64\nwire = \"rgba16f\"\ncolorbar = false\n[render.camera]\nmode = \"dome\"\ndome_fov = 220.0\n"
                           "[render.volume]\nsamples = 60\nearly_term_alpha = 1.0\n[render.compositor]\nmode = \"" +
                           mode + "\"\nframe_timeout = 20.0\n[[render.scene]]\nfield = \"N\"\nmin = 0.2\n"
                           "alpha = [[0.0, 0.0], [1.0, 0.6]]\n");
  constexpr int kCycles = 3;
  for (const Config* cfg : {&flat, &vol, &dome}) {
    CellBox global;
    for (int a = 0; a < cfg->simulation.grid.dim(); ++a) global.n[a] = cfg->simulation.grid.resolution[a];
    const std::array<int, 3> parts = cfg->simulation.grid.dim() == 3 ? std::array<int, 3>{2, 1, size / 2}
                                                                    : std::array<int, 3>{size / 2, 2, 1};
    const auto boxes = split_even(global, parts);
    RendererOptions opt = embedded ? with_embedded_compositor() : RendererOptions{};
    opt.output_folder = out.string();
    opt.queue_frames = 8;
    Renderer r(*cfg, {boxes[static_cast<std::size_t>(rank)]}, MPI_COMM_WORLD, opt);
    Source src;
    for (int c = 0; c < kCycles; ++c) r.render(static_cast<std::uint64_t>(c), 0.25 * c, src);
    r.finish();
    const RendererStats st = r.stats();
    if (st.frames_dropped) std::printf("pipeline: rank %d dropped %llu frame(s)\n", rank, (unsigned long long)st.frames_dropped);
  }
  int bad = 0;
  if (rank == 0) bad = check(flat, out, kCycles) + check(vol, out, kCycles) + check(dome, out, kCycles);
  MPI_Bcast(&bad, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (rank == 0) std::printf("pipeline (%s, %d simulation ranks): %s\n", mode.c_str(), size, bad ? "FAILED" : "ok");
  MPI_Finalize();
  return bad ? 1 : 0;
}
