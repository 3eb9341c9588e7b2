#include "compositor/ordered_reduce.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <random>

#include "compositor/over.hpp"

namespace helio {
namespace {

using proto::PixelBox;

constexpr std::uint32_t kCanvas = 48;

// A random premultiplied tile; every fourth one is empty and some are 1-pixel specks, so
// boxes overlap, nest, and lie apart.
FloatTile random_tile(std::mt19937& rng, std::uint32_t canvas, int i) {
  if (i % 4 == 3) return {};
  std::uniform_int_distribution<std::uint32_t> pos(0, canvas - 1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const std::uint32_t x0 = pos(rng), y0 = pos(rng);
  const std::uint32_t w = i % 5 == 1 ? 1 : 1 + pos(rng) % (canvas - x0);
  const std::uint32_t h = i % 5 == 1 ? 1 : 1 + pos(rng) % (canvas - y0);
  FloatTile t = transparent_tile({x0, y0, w, h});
  for (std::size_t k = 0; k < t.rgba.size(); k += 4) {
    const float a = 0.3f * u(rng);  // keep light so the back tiles still matter
    t.rgba[k + 3] = a;
    for (int c = 0; c < 3; ++c) t.rgba[k + c] = a * u(rng);
  }
  return t;
}

// Independent reference: the per-pixel sequential front-to-back fold, in double, on a dense
// canvas (acc := acc + (1 - acc.a) * next). It does not use over().
std::vector<double> sequential_fold(const std::vector<FloatTile>& tiles, std::uint32_t w,
                                    std::uint32_t h) {
  std::vector<double> acc(std::size_t{w} * h * 4, 0.0);
  for (const FloatTile& t : tiles) {
    if (t.empty()) continue;
    for (std::uint32_t y = t.box.y0; y < t.box.y1(); ++y)
      for (std::uint32_t x = t.box.x0; x < t.box.x1(); ++x) {
        double* d = &acc[4 * (std::size_t{y} * w + x)];
        const float* p = t.at(x, y);
        const double transmit = 1.0 - d[3];
        for (int c = 0; c < 4; ++c) d[c] += transmit * p[c];
      }
  }
  return acc;
}

std::string scientific(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

PixelBox union_of(const std::vector<FloatTile>& tiles) {
  PixelBox u;
  for (const FloatTile& t : tiles) u = union_box(u, t.box);
  return u;
}

// Largest difference between a reduced tile (transparent outside its box) and the reference.
double max_error(const FloatTile& got, const std::vector<double>& ref, std::uint32_t w,
                 std::uint32_t h) {
  double worst = 0;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const bool inside = !got.empty() && x >= got.box.x0 && x < got.box.x1() &&
                          y >= got.box.y0 && y < got.box.y1();
      for (int c = 0; c < 4; ++c) {
        const double v = inside ? got.at(x, y)[c] : 0.0;
        worst = std::max(worst, std::fabs(v - ref[4 * (std::size_t{y} * w + x) + c]));
      }
    }
  return worst;
}

// A tile on `box` with random premultiplied pixels, alpha below `alpha_max`.
FloatTile lattice_tile(std::mt19937& rng, const PixelBox& box, float alpha_max) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  FloatTile t = transparent_tile(box);
  for (std::size_t k = 0; k < t.rgba.size(); k += 4) {
    const float a = alpha_max * u(rng);
    t.rgba[k + 3] = a;
    for (int c = 0; c < 3; ++c) t.rgba[k + c] = a * u(rng);
  }
  return t;
}

TEST(OrderedReduce, NoTilesOrOnlyEmptyOnesGiveAnEmptyTile) {
  EXPECT_TRUE(ordered_reduce(std::vector<FloatTile>{}).empty());
  EXPECT_TRUE(ordered_reduce(std::vector<FloatTile>(5)).empty());
}

TEST(OrderedReduce, SingleTileComesBackUnchanged) {
  std::mt19937 rng(1);
  const FloatTile t = random_tile(rng, kCanvas, 0);
  const FloatTile out = ordered_reduce(std::vector<FloatTile>{t});
  EXPECT_EQ(out.box, t.box);
  EXPECT_EQ(out.rgba, t.rgba);
}

TEST(OrderedReduce, OrderMattersFrontFirst) {
  // Opaque red at position 0 in front of opaque blue: red wins, whatever the count.
  FloatTile red = transparent_tile({0, 0, 1, 1}), blue = transparent_tile({0, 0, 1, 1});
  red.rgba = {1, 0, 0, 1};
  blue.rgba = {0, 0, 1, 1};
  for (std::size_t n = 2; n <= 9; ++n) {
    std::vector<FloatTile> tiles(n, blue);
    tiles[0] = red;
    EXPECT_EQ(ordered_reduce(tiles).rgba, red.rgba) << n;
    std::vector<FloatTile> back_red(n, FloatTile{});
    back_red[n - 1] = red;
    back_red[n - 2] = blue;
    EXPECT_EQ(ordered_reduce(back_red).rgba, blue.rgba) << n;
  }
}

TEST(OrderedReduce, EqualsSequentialFoldForOneToSeventyTiles) {
  std::mt19937 rng(2024);
  double worst = 0;
  for (int n = 1; n <= 70; ++n) {
    std::vector<FloatTile> tiles;
    for (int i = 0; i < n; ++i) tiles.push_back(random_tile(rng, kCanvas, i));
    if (n % 7 == 0) std::swap(tiles.front(), tiles.back());  // empty tiles at the ends too
    const std::vector<double> ref = sequential_fold(tiles, kCanvas, kCanvas);
    const PixelBox expected_box = union_of(tiles);
    const FloatTile out = ordered_reduce(tiles);
    EXPECT_EQ(out.box, expected_box) << n;
    const double err = max_error(out, ref, kCanvas, kCanvas);
    EXPECT_LE(err, 1e-6) << n;
    worst = std::max(worst, err);
  }
  RecordProperty("max_error", scientific(worst));
}

TEST(OrderedReduce, DisjointTilesKeepTheirOwnPixels) {
  // Four 2x2 tiles in the corners of a 10x10 region, none overlapping.
  std::vector<FloatTile> tiles;
  for (std::uint32_t i = 0; i < 4; ++i) {
    FloatTile t = transparent_tile({(i % 2) * 8, (i / 2) * 8, 2, 2});
    for (std::size_t k = 0; k < t.rgba.size(); k += 4) t.rgba[k + i % 3] = t.rgba[k + 3] = 0.25f * (i + 1);
    tiles.push_back(t);
  }
  const std::vector<double> ref = sequential_fold(tiles, 10, 10);
  const FloatTile out = ordered_reduce(tiles);
  EXPECT_EQ(out.box, (PixelBox{0, 0, 10, 10}));
  EXPECT_EQ(max_error(out, ref, 10, 10), 0.0);  // nothing overlaps: no arithmetic at all
}

TEST(OrderedReduce, RunsReducedThenCombinedEqualTheWholeReduction) {
  std::mt19937 rng(99);
  const std::size_t n = 37;
  std::vector<FloatTile> tiles;
  for (std::size_t i = 0; i < n; ++i) tiles.push_back(random_tile(rng, kCanvas, static_cast<int>(i)));
  const std::vector<double> ref = sequential_fold(tiles, kCanvas, kCanvas);
  const FloatTile whole = ordered_reduce(tiles);
  for (std::size_t k = 1; k <= 40; k += (k < 8 ? 1 : 11)) {
    // Compositor rank c owns the positions p with floor(p * k / n) == c: contiguous runs,
    // some empty when k > n.
    std::vector<FloatTile> copy = tiles, partials;
    std::size_t begin = 0;
    for (std::size_t c = 0; c < k; ++c) {
      std::size_t end = begin;
      while (end < n && end * k / n == c) ++end;
      partials.push_back(ordered_reduce(std::span<FloatTile>(copy).subspan(begin, end - begin)));
      begin = end;
    }
    ASSERT_EQ(begin, n);
    const FloatTile combined = ordered_reduce(partials);
    EXPECT_EQ(combined.box, whole.box) << k;
    EXPECT_LE(max_error(combined, ref, kCanvas, kCanvas), 1e-6) << k;
    // And against the whole reduction directly.
    std::vector<double> whole_dense(ref.size(), 0.0);
    for (std::uint32_t y = whole.box.y0; y < whole.box.y1(); ++y)
      for (std::uint32_t x = whole.box.x0; x < whole.box.x1(); ++x)
        for (int c = 0; c < 4; ++c) whole_dense[4 * (y * kCanvas + x) + c] = whole.at(x, y)[c];
    EXPECT_LE(max_error(combined, whole_dense, kCanvas, kCanvas), 1e-6) << k;
  }
}

TEST(OrderedReduce, DeepTreeOf4096SmallTilesIsFastAndAccurate) {
  // A 64 x 64 layout of overlapping 8x8 footprints on a 4-pixel lattice, in row order, as a
  // grid decomposition seen face-on gives; every 5th rank is empty.
  constexpr std::uint32_t side = 64, canvas = side * 4 + 4;
  std::mt19937 rng(4096);
  std::vector<FloatTile> tiles;
  for (std::uint32_t i = 0; i < side * side; ++i) {
    if (i % 5 == 4) {
      tiles.emplace_back();
      continue;
    }
    tiles.push_back(lattice_tile(rng, {(i % side) * 4, (i / side) * 4, 8, 8}, 0.5f));
  }
  const std::vector<double> ref = sequential_fold(tiles, canvas, canvas);
  const auto start = std::chrono::steady_clock::now();
  const FloatTile out = ordered_reduce(std::move(tiles));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("reduce_ms", scientific(seconds * 1e3));
  EXPECT_LT(seconds, 1.0);  // about 12 rounds over a 260^2 region: milliseconds
  EXPECT_EQ(out.box, (PixelBox{0, 0, canvas, canvas}));
  const double err = max_error(out, ref, canvas, canvas);
  RecordProperty("max_error", scientific(err));
  EXPECT_LE(err, 1e-6);
}

// A 3D decomposition's visibility order puts neighbours in the order far apart on the image:
// tiles in a shuffled order over a lattice, some nested in others, still equal the sequential
// fold in that order, and the result covers exactly their union.
TEST(OrderedReduce, ScatteredOrderEqualsTheSequentialFold) {
  constexpr std::uint32_t side = 24, canvas = side * 4 + 12;
  std::mt19937 rng(77);
  std::vector<std::uint32_t> order(side * side);
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<FloatTile> tiles;
  for (std::uint32_t i : order) {
    const std::uint32_t s = i % 7 == 0 ? 16 : 8;  // some tiles hold their neighbours' boxes
    tiles.push_back(lattice_tile(rng, {(i % side) * 4, (i / side) * 4, s, s}, 0.2f));
  }
  const std::vector<double> ref = sequential_fold(tiles, canvas, canvas);
  const PixelBox all = union_of(tiles);
  const FloatTile out = ordered_reduce(std::move(tiles));
  EXPECT_EQ(out.box, all);
  EXPECT_LE(max_error(out, ref, canvas, canvas), 1e-6);
}

}  // namespace
}  // namespace helio
