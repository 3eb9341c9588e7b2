#include "tests/render_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <filesystem>

#include "compositor/abuffer_merge.hpp"
#include "compositor/ordered_reduce.hpp"
#include "compositor/png_writer.hpp"
#include "compositor/tile_decode.hpp"
#include "proto/abuffer_codec.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/field/halo_exchange.hpp"

namespace helio::test {

GlobalField make_field(const CellBox& box, int dim, const std::function<double(double, double, double)>& f) {
  GlobalField g;
  g.box = box;
  g.dim = dim;
  g.values.resize(static_cast<std::size_t>(box.cells()));
  std::size_t at = 0;
  for (std::int64_t k = box.lo[2]; k < box.lo[2] + box.n[2]; ++k)
    for (std::int64_t j = box.lo[1]; j < box.lo[1] + box.n[1]; ++j)
      for (std::int64_t i = box.lo[0]; i < box.lo[0] + box.n[0]; ++i)
        g.values[at++] = static_cast<float>(f(i + 0.5, j + 0.5, dim == 3 ? k + 0.5 : 0.0));
  return g;
}

ScalarBlock block_of(const GlobalField& field, const CellBox& b) {
  ScalarBlock block(b, field.dim);
  BlockView v = block.active();
  for (std::int64_t k = 0; k < b.n[2]; ++k)
    for (std::int64_t j = 0; j < b.n[1]; ++j)
      for (std::int64_t i = 0; i < b.n[0]; ++i) v.at(i, j, k) = field.at(b.lo[0] + i, b.lo[1] + j, b.lo[2] + k);
  return block;
}

void poison_ghosts(ScalarBlock& block, float value) {
  const auto e = block.extent();
  for (std::int64_t k = 0; k < e[2]; ++k)
    for (std::int64_t j = 0; j < e[1]; ++j)
      for (std::int64_t i = 0; i < e[0]; ++i) {
        const std::array<std::int64_t, 3> c{block.box.lo[0] + i - block.ghost(0), block.box.lo[1] + j - block.ghost(1),
                                            block.box.lo[2] + k - block.ghost(2)};
        if (!block.box.contains(c)) block.at(c) = value;
      }
}

std::vector<ScalarBlock> make_blocks(const GlobalField& field, const std::vector<CellBox>& boxes) {
  HaloExchange halo(boxes, field.box, field.dim, MPI_COMM_NULL);
  std::vector<ScalarBlock> blocks;
  for (const CellBox& b : boxes) blocks.push_back(block_of(field, b));
  std::vector<ScalarBlock*> ptrs;
  for (ScalarBlock& b : blocks) ptrs.push_back(&b);
  halo.fill(ptrs);
  return blocks;
}

void dump_frame(const Rgb8Image& frame) {
  const char* dir = std::getenv("HELIO_TEST_DUMP_DIR");
  if (!dir || !*dir) return;
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return;
  static int counter = 0;  // one test per process under ctest, so the numbers repeat run to run
  std::string name = std::string(info->test_suite_name()) + "." + info->name() + "." + std::to_string(counter++);
  // Under mpiexec every rank may dump, and a test runs at several sizes: keep them apart.
  if (const char* size = std::getenv("OMPI_COMM_WORLD_SIZE"))
    name += std::string(".np") + size + ".r" + std::getenv("OMPI_COMM_WORLD_RANK");
  for (char& c : name)
    if (c == '/') c = '_';
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const PngWriteResult r = write_png((std::filesystem::path(dir) / (name + ".png")).string(), frame);
  EXPECT_TRUE(r.ok()) << r.error;
}

namespace {
Rgb8Image composite_tiles(const std::vector<proto::Tile>& tiles, std::uint32_t width, std::uint32_t height,
                          const std::array<float, 3>& background) {
  if (!tiles.empty() && proto::is_fragment_encoding(tiles.front().encoding)) {
    std::vector<FragmentTile> frags;
    for (const proto::Tile& t : tiles) {
      DecodedFragments d = decode_fragments(t);
      if (d.error) ADD_FAILURE() << d.error.message;
      frags.push_back(std::move(d.tile));
    }
    return to_rgb8(apply_background(merge_abuffer(frags), width, height, background));
  }
  std::vector<const proto::Tile*> sorted;
  for (const proto::Tile& t : tiles) sorted.push_back(&t);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const proto::Tile* a, const proto::Tile* b) { return a->order_position < b->order_position; });
  std::vector<FloatTile> floats;
  for (const proto::Tile* t : sorted) {
    DecodedTile d = to_float_tile(*t);
    if (d.error) ADD_FAILURE() << d.error.message;
    floats.push_back(std::move(d.tile));
  }
  return to_rgb8(apply_background(ordered_reduce(std::move(floats)), width, height, background));
}
}  // namespace

Rgb8Image composite(const std::vector<proto::Tile>& tiles, std::uint32_t width, std::uint32_t height,
                    const std::array<float, 3>& background) {
  Rgb8Image out = composite_tiles(tiles, width, height, background);
  dump_frame(out);
  return out;
}

FrameOverlayBuild frame_overlay_at(const Config& cfg, const CanvasLayout& layout, double time, std::size_t scene) {
  const FrameSetupResult fs = resolve_frame_setup(cfg, time);
  EXPECT_FALSE(fs.error.has_value()) << (fs.error ? fs.error->key + ": " + fs.error->message : "");
  const SceneConfig& sc = cfg.render.scenes.at(scene);
  return build_frame_overlay(fs.setup, cfg.render, layout, sc, colorbar_colors(sc, cfg.render.n_lut));
}

std::string ImageDiff::summary() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "max %d LSB, %lld px differ, %lld px >= 2 LSB, rmse %.4f LSB", max_lsb,
                static_cast<long long>(pixels_differing), static_cast<long long>(pixels_over_1), rmse_lsb);
  return buf;
}

ImageDiff compare(const Rgb8Image& a, const Rgb8Image& b) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) {
    ADD_FAILURE() << "frames differ in size: " << a.width << "x" << a.height << " vs " << b.width << "x" << b.height;
    d.max_lsb = 255;
    return d;
  }
  double sq = 0;
  for (std::size_t p = 0; p < a.pixels.size() / 3; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int e = std::abs(int(a.pixels[3 * p + c]) - int(b.pixels[3 * p + c]));
      worst = std::max(worst, e);
      sq += double(e) * e;
    }
    d.max_lsb = std::max(d.max_lsb, worst);
    d.pixels_differing += worst > 0;
    d.pixels_over_1 += worst > 1;
  }
  d.rmse_lsb = a.pixels.empty() ? 0.0 : std::sqrt(sq / double(a.pixels.size()));
  return d;
}

void save_artifact(const Rgb8Image& frame, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(HELIO_BINARY_DIR) / "test-artifacts";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const PngWriteResult r = write_png((dir / (name + ".png")).string(), frame);
  EXPECT_TRUE(r.ok()) << r.error;
}

}  // namespace helio::test
