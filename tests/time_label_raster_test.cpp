// The time label (sim_side) drawn by the overlay rasterizer (compositor).
#include <gtest/gtest.h>

#include <climits>
#include <cmath>

#include "compositor/overlay_raster.hpp"
#include "sim_side/overlay/time_label.hpp"

namespace helio {
namespace {

TEST(TimeLabel, TwoDecimals) {
  EXPECT_EQ(time_label_text(3.14159), "T = 3.14");
  EXPECT_EQ(time_label_text(2.5), "T = 2.50");
  EXPECT_EQ(time_label_text(1234.5678), "T = 1234.57");
  EXPECT_EQ(time_label_text(-0.001), "T = 0.00");
  EXPECT_EQ(time_label_text(-1.25), "T = -1.25");
}

struct InkBox {
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;  // inclusive
};

TEST(TimeLabelRaster, ContrastsWithTheBackgroundAndSitsTopRight) {
  for (const std::array<double, 3> bg : {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{1, 1, 1},
                                         std::array<double, 3>{0.9, 0.8, 0.2}}) {
    CanvasOptions opt;
    opt.background = bg;
    const CanvasLayout l = layout_canvas(256, 256, opt);
    RgbImage frame(l.width, l.height, float(bg[0]), float(bg[1]), float(bg[2]));
    proto::DisplayList list;
    append_time_label(list, l, 42.125);
    Font font;
    ASSERT_EQ(draw_display_list(frame, list, font), "");
    const bool dark = bg[0] + bg[1] + bg[2] < 1.5;
    float extreme = dark ? 0.0f : 1.0f;
    InkBox b;
    for (int y = 0; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x) {
        const float* p = frame.pixel(x, y);
        if (std::fabs(p[0] - bg[0]) + std::fabs(p[1] - bg[1]) + std::fabs(p[2] - bg[2]) < 1e-6) continue;
        extreme = dark ? std::max(extreme, p[0]) : std::min(extreme, p[0]);
        if (dark) {
          // White ink: moves every channel up.
          EXPECT_GE(p[2], float(bg[2]));
        } else {
          EXPECT_LE(p[2], float(bg[2]));
        }
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      }
    EXPECT_FLOAT_EQ(extreme, dark ? 1.0f : 0.0f) << "fully covered glyph pixels are pure white/black";
    // Top right of the region, centred between its top and the colorbar's top.
    ASSERT_LE(b.x0, b.x1);
    EXPECT_LT(b.x1, l.region.right());
    EXPECT_GT(b.x0, l.region.right() / 2);
    EXPECT_GE(b.y0, l.region.y);
    EXPECT_LT(b.y1, l.colorbar_place.bar.y0);
    EXPECT_NEAR((b.y0 + b.y1 + 1) / 2.0, (l.region.y + l.colorbar_place.bar.y0) / 2.0, 1.0);
  }
}

// Over data as light as the ink (a dark background's white ink on a white field) the label
// still reads: its backing darkens the field around the glyphs, which stay pure ink.
TEST(TimeLabelRaster, ReadsOverDataAsLightAsItsInk) {
  CanvasOptions opt;
  opt.background = {0, 0, 0};
  const CanvasLayout l = layout_canvas(256, 256, opt);
  RgbImage frame(l.width, l.height, 1.0f, 1.0f, 1.0f);  // the field fills the band
  proto::DisplayList list;
  append_time_label(list, l, 42.125);
  Font font;
  ASSERT_EQ(draw_display_list(frame, list, font), "");
  float darkest = 1.0f, lightest = 0.0f;
  for (int y = l.region.y; y < l.colorbar_place.bar.y0; ++y)
    for (int x = l.region.right() / 2; x < l.region.right(); ++x) {
      darkest = std::min(darkest, frame.pixel(x, y)[0]);
      lightest = std::max(lightest, frame.pixel(x, y)[0]);
    }
  EXPECT_LT(darkest, 0.5f) << "no backing behind the label";
  EXPECT_FLOAT_EQ(lightest, 1.0f);
}

}  // namespace
}  // namespace helio
