// Automatic colour ranges over real MPI ranks: the range each frame maps, as its FrameOverlay
// carries it, against the exact range of the whole field computed here in one pass (and its
// exact percentiles, to within one histogram bin), for each policy, a log scene, a scene with
// one end fixed and a field with a NaN. The colours follow the range: a field that doubles each
// frame looks the same under "frame" and saturates under "first".
#include <gtest/gtest.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "proto/messages.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/renderer.hpp"
#include "tests/mpi/collecting_sink.hpp"
#include "tests/mpi/mpi_support.hpp"
#include "tests/mpi/tile_gather.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {
namespace {

constexpr std::int64_t kNx = 48, kNy = 32;

// Signed, so a log scene sees only part of it; doubles each step (exactly, in float).
float value(std::int64_t i, std::int64_t j, std::uint64_t step) {
  const double x = i + 0.5, y = j + 0.5;
  const double g = 0.35 * std::sin(0.21 * x + 0.4) * std::cos(0.17 * y) + 0.1 * std::cos(0.05 * x * y) - 0.05;
  return static_cast<float>(g) * static_cast<float>(1u << step);
}
bool poisoned(std::int64_t i, std::int64_t j) { return i == 7 && j == 5; }

struct Doubling : FieldSource {
  std::uint64_t step = 0;
  bool moment(const FieldRequest& r, const BlockView& out) override {
    if (r.quantity != Quantity::N) return false;
    for (std::int64_t j = 0; j < out.box.n[1]; ++j)
      for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
        const std::int64_t gi = out.box.lo[0] + i, gj = out.box.lo[1] + j;
        out.at(i, j, 0) = poisoned(gi, gj) ? std::nanf("") : value(gi, gj, step);
      }
    return true;
  }
  // B = (1 + |value|, value, 0): field lines whose strength doubles with the field, never zero.
  bool vector_component(VectorField f, int c, const BlockView& out) override {
    if (f != VectorField::B) return false;
    for (std::int64_t j = 0; j < out.box.n[1]; ++j)
      for (std::int64_t i = 0; i < out.box.n[0]; ++i) {
        const float v = value(out.box.lo[0] + i, out.box.lo[1] + j, step);
        out.at(i, j, 0) = c == 0 ? static_cast<float>(1u << step) + std::abs(v) : c == 1 ? v : 0.0f;
      }
    return true;
  }
};

// Every finite value of the field at `step`, sorted (the positive ones only for log).
std::vector<double> sorted_values(std::uint64_t step, bool positive) {
  std::vector<double> v;
  for (std::int64_t j = 0; j < kNy; ++j)
    for (std::int64_t i = 0; i < kNx; ++i)
      if (!poisoned(i, j) && (!positive || value(i, j, step) > 0.0f)) v.push_back(value(i, j, step));
  std::sort(v.begin(), v.end());
  return v;
}

TEST(AutoRangeMpi, EachPolicyMapsTheRangeOfTheWholeField) {
  LoadResult loaded = load_config_string(R"(
[simulation]
name = "auto"
[grid]
resolution = [48, 32]
extent = [[-3.0, 3.0], [-2.0, 2.0]]
[render]
enable = true
interval = 1
width = 96
height = 64
[[render.scene]]
field = "N"
prefix = "frame_"
range_policy = "frame"
[[render.scene]]
field = "N"
prefix = "grow_"
range_policy = "grow"
[[render.scene]]
field = "N"
prefix = "first_"
range_policy = "first"
[[render.scene]]
field = "N"
prefix = "log_"
log = true
range_policy = "frame"
[[render.scene]]
field = "N"
prefix = "clip_"
range_policy = "frame"
range_percentiles = [2.0, 98.0]
[[render.scene]]
field = "N"
prefix = "half_"
min = 0.0
range_policy = "frame"
[[render.scene]]
field = "fieldlines"
prefix = "lines_"
[render.fieldlines]
range_policy = "grow"
)",
                                         "auto_range_mpi");
  for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << format(d, "auto_range_mpi");
  const Config& cfg = loaded.config;
  CellBox global;
  global.n = {kNx, kNy, 1};
  const CellBox mine = split_even(global, {world_size(), 1, 1})[static_cast<std::size_t>(world_rank())];

  auto sink = std::make_shared<CollectingSink>(1, 7);
  RendererOptions opt;
  opt.sink = sink;
  opt.output_folder = "/tmp";
  opt.queue_frames = 32;
  std::vector<std::string> warnings;
  opt.log = [&](Severity s, const std::string& m) {
    if (s == Severity::warning && m.find("NaN") == std::string::npos) warnings.push_back(m);
  };
  constexpr std::uint64_t kSteps = 3;
  {
    Renderer r(cfg, {mine}, MPI_COMM_WORLD, opt);
    ASSERT_TRUE(r.active());
    Doubling src;
    for (std::uint64_t step = 0; step < kSteps; ++step) {
      src.step = step;
      r.render(step, 0.1 * static_cast<double>(step), src);
    }
    r.finish();
    EXPECT_EQ(r.stats().frames_rendered, kSteps * 7);
  }
  EXPECT_TRUE(warnings.empty()) << warnings.front();

  std::map<std::pair<std::uint64_t, std::uint32_t>, proto::FrameOverlay> overlays;  // (cycle, scene)
  std::map<std::pair<std::uint64_t, std::uint32_t>, std::vector<proto::Tile>> tiles;
  for (auto& [k, bytes] : sink->sent) {
    proto::DecodeResult d = proto::decode(bytes, sink->tok);
    ASSERT_FALSE(std::holds_alternative<proto::DecodeError>(d)) << std::get<proto::DecodeError>(d).message;
    if (auto* o = std::get_if<proto::FrameOverlay>(&d)) overlays[{o->cycle, o->scene_index}] = *o;
    if (auto* t = std::get_if<proto::Tile>(&d)) tiles[{t->cycle, t->scene_index}].push_back(*t);
  }
  // The tiles of "frame" and "first" at the first and last step, composited on rank 0.
  std::map<std::pair<std::uint64_t, std::uint32_t>, Rgb8Image> images;
  for (std::uint32_t scene : {0u, 2u})
    for (std::uint64_t step : {std::uint64_t{0}, kSteps - 1}) {
      const auto all = gather_tiles(tiles[{step, scene}], MPI_COMM_WORLD);
      if (world_rank() == 0) images[{step, scene}] = composite(all, cfg.render.width, cfg.render.height, {0, 0, 0});
    }
  if (world_rank() != 0) return;
  ASSERT_EQ(overlays.size(), kSteps * 7);
  // The lines' automatic colour range under "grow": their strength doubles each frame, so the
  // top end doubles and the bottom stays at the first frame's ("frame" would double it too).
  for (std::uint64_t step = 1; step < kSteps; ++step) {
    const auto& first = overlays.at({0, 6});
    const auto& now = overlays.at({step, 6});
    EXPECT_GT(first.range_min, 0.0);
    EXPECT_EQ(now.range_min, first.range_min) << step;
    EXPECT_EQ(now.range_max, first.range_max * static_cast<double>(1u << step)) << step;
  }

  auto range_of = [&](std::uint64_t step, std::uint32_t scene) {
    const proto::FrameOverlay& o = overlays.at({step, scene});
    return std::pair{o.range_min, o.range_max};
  };
  double grow_lo = 1e300, grow_hi = -1e300;
  for (std::uint64_t step = 0; step < kSteps; ++step) {
    const std::vector<double> all = sorted_values(step, false), pos = sorted_values(step, true);
    grow_lo = std::min(grow_lo, all.front());
    grow_hi = std::max(grow_hi, all.back());
    const std::string at = "step " + std::to_string(step);
    EXPECT_EQ(range_of(step, 0), (std::pair{all.front(), all.back()})) << at;  // exact: a min and max of floats
    EXPECT_EQ(range_of(step, 1), (std::pair{grow_lo, grow_hi})) << at;
    const std::vector<double> first = sorted_values(0, false);
    EXPECT_EQ(range_of(step, 2), (std::pair{first.front(), first.back()})) << at;
    EXPECT_EQ(range_of(step, 3), (std::pair{pos.front(), pos.back()})) << at;  // log: the positive values
    // Percentiles from the summed histogram: each end a q-quantile to within one of its 4096
    // bins, that is at most q of the values lie a bin below it and at least q up to a bin above.
    const double bin = (all.back() - all.front()) / 4096.0;
    const auto is_quantile = [&](double r, double q) {
      const auto below = std::lower_bound(all.begin(), all.end(), r - bin) - all.begin();
      const auto upto = std::upper_bound(all.begin(), all.end(), r + bin) - all.begin();
      const double want = q * static_cast<double>(all.size());
      return static_cast<double>(below) <= want && want <= static_cast<double>(upto);
    };
    EXPECT_TRUE(is_quantile(range_of(step, 4).first, 0.02)) << at << ": " << range_of(step, 4).first;
    EXPECT_TRUE(is_quantile(range_of(step, 4).second, 0.98)) << at << ": " << range_of(step, 4).second;
    EXPECT_GT(range_of(step, 4).first, all.front() + 10 * bin) << at << ": the tails are clipped";
    EXPECT_EQ(range_of(step, 5), (std::pair{0.0, all.back()})) << at << ": a fixed min, the max from the data";
  }
  // The colours follow the range: the field doubles, so "frame" draws it alike each step and
  // "first" saturates what passes the first frame's top.
  const ImageDiff same = compare(images[{0, 0}], images[{kSteps - 1, 0}]);
  EXPECT_LE(same.max_lsb, 1) << same.summary();
  const ImageDiff saturated = compare(images[{0, 2}], images[{kSteps - 1, 2}]);
  EXPECT_GT(saturated.max_lsb, 20) << saturated.summary();
}

}  // namespace
}  // namespace helio::test
