#include "compositor/over.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

namespace helio {
namespace {

using proto::PixelBox;
using Px = std::array<float, 4>;

FloatTile uniform_tile(PixelBox box, Px px) {
  FloatTile t = transparent_tile(box);
  for (std::size_t i = 0; i < t.rgba.size(); i += 4)
    for (int c = 0; c < 4; ++c) t.rgba[i + c] = px[c];
  return t;
}

// The pixel a tile shows at (x, y): transparent outside its box.
Px sample(const FloatTile& t, std::uint32_t x, std::uint32_t y) {
  if (t.empty() || x < t.box.x0 || y < t.box.y0 || x >= t.box.x1() || y >= t.box.y1()) return {};
  const float* p = t.at(x, y);
  return {p[0], p[1], p[2], p[3]};
}

FloatTile random_tile(std::mt19937& rng, std::uint32_t canvas) {
  std::uniform_int_distribution<std::uint32_t> pos(0, canvas - 1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const std::uint32_t x0 = pos(rng), y0 = pos(rng);
  const std::uint32_t w = 1 + pos(rng) % (canvas - x0), h = 1 + pos(rng) % (canvas - y0);
  FloatTile t = transparent_tile({x0, y0, w, h});
  for (std::size_t i = 0; i < t.rgba.size(); i += 4) {
    const float a = u(rng);
    t.rgba[i + 3] = a;
    for (int c = 0; c < 3; ++c) t.rgba[i + c] = a * u(rng);
  }
  return t;
}

TEST(Over, UnionBoxIgnoresEmptyBoxes) {
  EXPECT_EQ(union_box({2, 3, 4, 2}, {5, 1, 3, 5}), (PixelBox{2, 1, 6, 5}));
  EXPECT_EQ(union_box({2, 3, 4, 2}, {100, 100, 0, 5}), (PixelBox{2, 3, 4, 2}));
  EXPECT_EQ(union_box({100, 100, 3, 0}, {2, 3, 4, 2}), (PixelBox{2, 3, 4, 2}));
  EXPECT_TRUE(union_box({7, 7, 0, 0}, {9, 9, 3, 0}).empty());
}

TEST(Over, EmptyTileIsTheIdentity) {
  const FloatTile t = uniform_tile({3, 4, 5, 6}, {0.1f, 0.2f, 0.3f, 0.5f});
  const FloatTile empty;
  const FloatTile a = over(empty, t), b = over(t, empty);
  EXPECT_EQ(a.box, t.box);
  EXPECT_EQ(a.rgba, t.rgba);
  EXPECT_EQ(b.box, t.box);
  EXPECT_EQ(b.rgba, t.rgba);
  EXPECT_TRUE(over(empty, empty).empty());
  FloatTile moved = over(FloatTile{}, FloatTile(t));
  EXPECT_EQ(moved.rgba, t.rgba);
}

TEST(Over, AnalyticPixel) {
  // out = f + (1 - 0.4) * b, worked by hand.
  const FloatTile f = uniform_tile({0, 0, 1, 1}, {0.2f, 0.1f, 0.0f, 0.4f});
  const FloatTile b = uniform_tile({0, 0, 1, 1}, {0.5f, 0.5f, 0.5f, 0.5f});
  const Px out = sample(over(f, b), 0, 0);
  const Px expected = {0.5f, 0.4f, 0.3f, 0.7f};
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(out[c], expected[c], 1e-7f) << c;
}

TEST(Over, OpaqueFrontHidesBack) {
  const Px red = {1, 0, 0, 1};
  const FloatTile front = uniform_tile({2, 2, 4, 4}, red);
  const FloatTile back = uniform_tile({0, 0, 8, 8}, {0.0f, 0.3f, 0.6f, 0.6f});
  const FloatTile out = over(front, back);
  EXPECT_EQ(out.box, back.box);
  for (std::uint32_t y = 0; y < 8; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) {
      const bool in_front = x >= 2 && x < 6 && y >= 2 && y < 6;
      EXPECT_EQ(sample(out, x, y), in_front ? red : sample(back, x, y)) << x << "," << y;
    }
}

TEST(Over, TransparentFrontShowsBackAndWidensBox) {
  const FloatTile front = transparent_tile({0, 0, 2, 2});
  const FloatTile back = uniform_tile({3, 3, 2, 2}, {0.1f, 0.2f, 0.3f, 0.4f});
  const FloatTile out = over(front, back);
  EXPECT_EQ(out.box, (PixelBox{0, 0, 5, 5}));
  for (std::uint32_t y = 0; y < 5; ++y)
    for (std::uint32_t x = 0; x < 5; ++x) EXPECT_EQ(sample(out, x, y), sample(back, x, y));
}

TEST(Over, OffsetBoxesLandInTheUnionBox) {
  const Px pf = {0.3f, 0.2f, 0.1f, 0.5f}, pb = {0.2f, 0.4f, 0.6f, 0.8f};
  const FloatTile front = uniform_tile({2, 3, 4, 2}, pf);
  const FloatTile back = uniform_tile({5, 1, 3, 5}, pb);
  const FloatTile out = over(front, back);
  ASSERT_EQ(out.box, (PixelBox{2, 1, 6, 5}));
  ASSERT_EQ(out.rgba.size(), 6u * 5u * 4u);
  for (std::uint32_t y = 0; y < 10; ++y)
    for (std::uint32_t x = 0; x < 10; ++x) {
      const bool f = x >= 2 && x < 6 && y >= 3 && y < 5, b = x >= 5 && x < 8 && y >= 1 && y < 6;
      Px expected{};
      for (int c = 0; c < 4; ++c)
        expected[c] = f && b ? pf[c] + (1 - pf[3]) * pb[c] : f ? pf[c] : b ? pb[c] : 0.0f;
      const Px got = sample(out, x, y);
      for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(got[c], expected[c]) << x << "," << y;
    }
}

TEST(Over, IsAssociativeOnRandomTiles) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const FloatTile a = random_tile(rng, 24), b = random_tile(rng, 24), c = random_tile(rng, 24);
    const FloatTile left = over(over(a, b), c), right = over(a, over(b, c));
    EXPECT_EQ(left.box, right.box);
    for (std::uint32_t y = 0; y < 24; ++y)
      for (std::uint32_t x = 0; x < 24; ++x) {
        const Px l = sample(left, x, y), r = sample(right, x, y);
        for (int ch = 0; ch < 4; ++ch) ASSERT_NEAR(l[ch], r[ch], 1e-6f);
      }
  }
}

TEST(Over, MovingOverloadMatchesCopyingOneBitForBit) {
  std::mt19937 rng(13);
  const FloatTile big = random_tile(rng, 16);
  FloatTile small = transparent_tile({big.box.x0, big.box.y0, 1, 1});
  small.rgba = {0.1f, 0.2f, 0.05f, 0.3f};
  // Union equal to the back box, to the front box, and to neither.
  const FloatTile other = random_tile(rng, 16);
  using Pair = std::pair<const FloatTile*, const FloatTile*>;
  for (const auto& [f, b] : {Pair{&small, &big}, Pair{&big, &small}, Pair{&other, &big}}) {
    const FloatTile copied = over(*f, *b);
    const FloatTile moved = over(FloatTile(*f), FloatTile(*b));
    EXPECT_EQ(copied.box, moved.box);
    EXPECT_EQ(copied.rgba, moved.rgba);
  }
}

}  // namespace
}  // namespace helio
