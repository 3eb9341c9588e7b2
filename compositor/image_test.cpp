#include "compositor/image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace helio {
namespace {

TEST(ToU8, RoundsToNearestAtEveryHalfStepBoundary) {
  // Just below (k + 0.5) / 255 must give k, just above k + 1; truncation would give k for both.
  for (int k = 0; k < 255; ++k) {
    const float below = static_cast<float>((k + 0.5 - 1e-3) / 255.0);
    const float above = static_cast<float>((k + 0.5 + 1e-3) / 255.0);
    EXPECT_EQ(to_u8(below), k) << "k = " << k;
    EXPECT_EQ(to_u8(above), k + 1) << "k = " << k;
  }
}

TEST(ToU8, ExactLevelsAndTheExactHalfGoUp) {
  for (int k = 0; k <= 255; ++k) EXPECT_EQ(to_u8(static_cast<float>(k / 255.0)), k);
  // 0.5 * 255 = 127.5 exactly: the half rounds up.
  EXPECT_EQ(to_u8(0.5f), 128);
  EXPECT_EQ(to_u8(0.999f), 255);  // 254.745 rounds to 255 (truncation: 254)
  EXPECT_EQ(to_u8(0.0019f), 0);   // 0.48 -> 0
  EXPECT_EQ(to_u8(0.0020f), 1);   // 0.51 -> 1 (truncation: 0)
}

TEST(ToU8, ClampsAndMapsNanToZero) {
  EXPECT_EQ(to_u8(-0.3f), 0);
  EXPECT_EQ(to_u8(1.7f), 255);
  EXPECT_EQ(to_u8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(to_u8(-std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(to_u8(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(ToRgb8, KeepsLayoutAndChannels) {
  RgbImage img(3, 2, 0.0f, 0.0f, 0.0f);
  img.pixel(2, 1)[0] = 1.0f;  // red at the bottom-right
  img.pixel(0, 1)[2] = 0.5f;  // half blue at the bottom-left
  const Rgb8Image out = to_rgb8(img);
  ASSERT_EQ(out.width, 3);
  ASSERT_EQ(out.height, 2);
  ASSERT_EQ(out.pixels.size(), 18u);
  EXPECT_EQ(out.pixels[3 * (1 * 3 + 2) + 0], 255);
  EXPECT_EQ(out.pixels[3 * (1 * 3 + 0) + 2], 128);
  int nonzero = 0;
  for (auto v : out.pixels) nonzero += v != 0;
  EXPECT_EQ(nonzero, 2);
}

TEST(RgbImage, ConstructorFillsEveryPixel) {
  const RgbImage img(4, 5, 0.1f, 0.2f, 0.3f);
  ASSERT_EQ(img.rgb.size(), 60u);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 4; ++x) {
      EXPECT_FLOAT_EQ(img.pixel(x, y)[0], 0.1f);
      EXPECT_FLOAT_EQ(img.pixel(x, y)[2], 0.3f);
    }
  EXPECT_TRUE(RgbImage(0, 7).rgb.empty());
}

}  // namespace
}  // namespace helio
