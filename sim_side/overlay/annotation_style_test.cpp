#include "sim_side/overlay/annotation_style.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helio {
namespace {

TEST(AnnotationStyle, LuminanceFollowsWcag) {
  EXPECT_DOUBLE_EQ(relative_luminance({0, 0, 0}), 0.0);
  EXPECT_NEAR(relative_luminance({1, 1, 1}), 1.0, 1e-12);
  // sRGB 0.5 decodes to ((0.5 + 0.055) / 1.055)^2.4 = 0.2140.
  EXPECT_NEAR(relative_luminance({0.5, 0.5, 0.5}), 0.2140, 1e-4);
  EXPECT_NEAR(relative_luminance({0, 1, 0}), 0.7152, 1e-12);
}

TEST(AnnotationStyle, InkContrastsWithTheBackground) {
  auto is_white = [](const proto::Rgba& c) { return c.r == 1 && c.g == 1 && c.b == 1 && c.a == 1; };
  auto is_black = [](const proto::Rgba& c) { return c.r == 0 && c.g == 0 && c.b == 0 && c.a == 1; };
  EXPECT_TRUE(is_white(contrasting_ink({0, 0, 0})));
  EXPECT_TRUE(is_black(contrasting_ink({1, 1, 1})));
  EXPECT_TRUE(is_white(contrasting_ink({0, 0, 1})));    // saturated blue is dark
  EXPECT_TRUE(is_black(contrasting_ink({1, 1, 0})));    // yellow is light
  EXPECT_TRUE(is_black(contrasting_ink({0.5, 0.5, 0.5})));  // contrast 5.3 with black, 4.0 with white
  EXPECT_TRUE(is_white(contrasting_ink({0.4, 0.4, 0.4})));
}

TEST(AnnotationStyle, SizesScaleWithHeightAboveAFloor) {
  const auto a = annotation_style(1024, {0, 0, 0}), b = annotation_style(4096, {0, 0, 0});
  EXPECT_NEAR(b.tick_font_px / a.tick_font_px, 4.0, 1e-5);
  EXPECT_GE(annotation_style(64, {0, 0, 0}).tick_font_px, 9.0f);
  EXPECT_GE(annotation_style(64, {0, 0, 0}).line_px, 1.0f);
  EXPECT_EQ(b.line_px, std::round(b.line_px));
  EXPECT_GT(b.label_font_px, b.tick_font_px);
}

}  // namespace
}  // namespace helio
