#include "compositor/finalize.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "compositor/over.hpp"

namespace helio {
namespace {

FloatTile one_pixel(std::uint32_t x, std::uint32_t y, std::array<float, 4> px) {
  FloatTile t = transparent_tile({x, y, 1, 1});
  t.rgba.assign(px.begin(), px.end());
  return t;
}

float float_below(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? f : std::nextafter(f, -INFINITY);
}
float float_above(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? f : std::nextafter(f, INFINITY);
}

TEST(Finalize, HalfTransparentTileOverColouredBackground) {
  // Straight colour (0.6, 0.3, 0.2) at alpha 0.5 is (0.3, 0.15, 0.1) premultiplied; over the
  // background (0.2, 0.4, 0.6): c + 0.5 * bg = (0.4, 0.35, 0.4).
  const std::array<float, 3> bg = {0.2f, 0.4f, 0.6f};
  const RgbImage f = apply_background(one_pixel(2, 1, {0.3f, 0.15f, 0.1f, 0.5f}), 4, 3, bg);
  ASSERT_EQ(f.rgb.size(), 4u * 3u * 3u);
  const float* p = &f.rgb[3 * (1 * 4 + 2)];
  EXPECT_NEAR(p[0], 0.4f, 1e-7f);
  EXPECT_NEAR(p[1], 0.35f, 1e-7f);
  EXPECT_NEAR(p[2], 0.4f, 1e-7f);
  for (std::size_t i = 0; i < 12; ++i) {
    if (i == 1 * 4 + 2) continue;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(f.rgb[3 * i + c], bg[c]) << i;  // uncovered: bg
  }
  const Rgb8Image q = to_rgb8(f);
  EXPECT_EQ(q.width, 4);
  EXPECT_EQ(q.height, 3);
  EXPECT_EQ(q.pixels[3 * 6 + 0], 102);  // 0.4 * 255 = 102
  EXPECT_EQ(q.pixels[3 * 6 + 1], 89);   // 0.35 * 255 = 89.25
  EXPECT_EQ(q.pixels[3 * 0 + 2], 153);  // 0.6 * 255 = 153
}

TEST(Finalize, BackgroundIsAppliedOnceAfterCompositing) {
  // Two white layers of alpha 0.5: together alpha 0.75, colour 0.75, so the background
  // shows through with weight 0.25 (0.5 if it were added per layer and then blended).
  const std::array<float, 3> bg = {0.0f, 0.0f, 1.0f};
  const FloatTile layer = one_pixel(0, 0, {0.5f, 0.5f, 0.5f, 0.5f});
  const RgbImage f = apply_background(over(layer, layer), 1, 1, bg);
  EXPECT_FLOAT_EQ(f.rgb[0], 0.75f);
  EXPECT_FLOAT_EQ(f.rgb[1], 0.75f);
  EXPECT_FLOAT_EQ(f.rgb[2], 1.0f);  // 0.75 + 0.25 * 1
}

TEST(Finalize, PlacesTileAtItsBoxAndClipsToTheFrame) {
  FloatTile t = transparent_tile({3, 2, 4, 2});  // reaches past the 5x3 frame
  for (std::size_t k = 0; k < t.rgba.size(); k += 4) t.rgba[k] = t.rgba[k + 3] = 1.0f;
  const RgbImage f = apply_background(t, 5, 3, {0, 1, 0});
  for (std::uint32_t y = 0; y < 3; ++y)
    for (std::uint32_t x = 0; x < 5; ++x) {
      const bool red = x >= 3 && y >= 2;
      const float* p = &f.rgb[3 * (y * 5 + x)];
      EXPECT_EQ(p[0], red ? 1.0f : 0.0f) << x << "," << y;
      EXPECT_EQ(p[1], red ? 0.0f : 1.0f) << x << "," << y;
    }
  const RgbImage none = apply_background(FloatTile{}, 2, 2, {0.5f, 0.5f, 0.5f});
  EXPECT_EQ(none.rgb, std::vector<float>(12, 0.5f));
}

TEST(Finalize, EightBitRoundsHalvesUpNotTruncating) {
  EXPECT_EQ(to_u8(0.5f), 128);  // 127.5 exactly; truncation gives 127
  for (int k = 0; k < 255; ++k) {
    const double half = (k + 0.5) / 255.0;
    EXPECT_EQ(to_u8(float_below(half)), k) << k;
    EXPECT_EQ(to_u8(float_above(half)), k + 1) << k;
    EXPECT_EQ(to_u8(static_cast<float>(k / 255.0)), k) << k;
  }
  EXPECT_EQ(to_u8(-1.0f), 0);
  EXPECT_EQ(to_u8(2.0f), 255);
  EXPECT_EQ(to_u8(NAN), 0);
}

}  // namespace
}  // namespace helio
