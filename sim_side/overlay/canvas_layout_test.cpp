#include "sim_side/overlay/canvas_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helio {
namespace {

TEST(CanvasLayout, OutsideColorbarWidensTheCanvasInProportionToHeight) {
  const CanvasOptions opt;  // colorbar outside
  const CanvasLayout small = layout_canvas(1024, 256, opt), big = layout_canvas(1024, 4096, opt);
  EXPECT_GT(small.width, 1024);
  EXPECT_EQ(small.height, 256);
  EXPECT_EQ(small.region.x, 0);
  EXPECT_EQ(small.region.y, 0);
  EXPECT_EQ(small.region.width, 1024);
  const double m_small = small.width - 1024, m_big = big.width - 1024;
  const double m_mid = layout_canvas(1024, 2048, opt).width - 1024;
  // Above the font's size floor the margin is proportional to the height ...
  EXPECT_NEAR(m_big / m_mid, 2.0, 0.01);
  // ... and below it the margin keeps the floor's width instead of shrinking further.
  EXPECT_GT(m_small, m_big * 256 / 4096);
  EXPECT_LT(m_small, m_big);
  // The bar is right of the region, inside the canvas, and spans 10%..90% of the height.
  EXPECT_GT(big.colorbar_place.bar.x0, 1024);
  EXPECT_LT(big.colorbar_place.block.x1, big.width);
  EXPECT_FLOAT_EQ(big.colorbar_place.bar.y0, 410);
  EXPECT_FLOAT_EQ(big.colorbar_place.bar.y1, 3686);
}

TEST(CanvasLayout, InsideColorbarKeepsTheCanvasAndSitsInTheRegion) {
  CanvasOptions opt;
  opt.colorbar_outside = false;
  const CanvasLayout l = layout_canvas(512, 384, opt);
  EXPECT_EQ(l.width, 512);
  EXPECT_EQ(l.height, 384);
  EXPECT_FALSE(l.colorbar_outside);
  EXPECT_GT(l.colorbar_place.block.x0, 256);
  EXPECT_LT(l.colorbar_place.block.x1, 512);
  EXPECT_GT(l.colorbar_place.block.y0, 0);
  EXPECT_LT(l.colorbar_place.block.y1, 384);
}

// A dome master's colorbar sits in the bottom-right corner, wholly outside the disk inscribed
// in the region (the backing box's corner nearest the centre lies beyond the radius), with a
// bar long enough for five labels at the font it is drawn with; the time label's band ends
// above where the disk's edge meets the label's left end.
TEST(CanvasLayout, DomeColorbarFitsTheCornerOutsideTheDisk) {
  for (int size : {512, 1024, 4096}) {
    CanvasOptions opt;
    opt.colorbar_outside = false;
    opt.colorbar_in_corner = true;
    const CanvasLayout l = layout_canvas(size, size, opt);
    EXPECT_EQ(l.width, size);
    EXPECT_EQ(l.height, size);
    const ColorbarPlacement& c = l.colorbar_place;
    const double r = size / 2.0, dx = c.block.x0 - r, dy = c.block.y0 - r;
    EXPECT_GT(dx, 0) << size;
    EXPECT_GT(dy, 0) << size;
    EXPECT_GE(dx * dx + dy * dy, r * r) << size << ": the colorbar reaches into the disk";
    EXPECT_LE(c.block.x1, size) << size;
    EXPECT_LE(c.block.y1, size) << size;
    EXPECT_GE(l.style.tick_font_px, 9.0f) << size;
    EXPECT_GE(c.bar.y1 - c.bar.y0, 5.0f * l.style.tick_font_px) << size;
    EXPECT_TRUE(l.colorbar_in_corner) << size;
    // A second bar (the field lines') mirrors into the bottom-left corner, as clear of the disk.
    const ColorbarPlacement m = mirrored_corner(l);
    EXPECT_FLOAT_EQ(m.block.x0, size - c.block.x1) << size;
    EXPECT_FLOAT_EQ(m.bar.y0, c.bar.y0) << size;
    EXPECT_GE(m.block.x0, 0.0f) << size;
    EXPECT_LT(m.bar.x0, m.tick_label_x) << size;  // the labels still on the bar's right
    const double mx = r - m.block.x1, my = m.block.y0 - r;
    EXPECT_GE(mx * mx + my * my, r * r) << size << ": the second colorbar reaches into the disk";
    // The time label: its band's bottom at or above the disk's edge below its left end.
    const double left = size - 0.8 * l.style.tick_font_px - 5.2 * l.style.label_font_px - r;
    EXPECT_LE(l.time_band_y1, r - std::sqrt(r * r - left * left) + 1e-3) << size;
    EXPECT_GT(l.time_band_y1, 0.05 * size) << size;
  }
  // Elsewhere the bar spans 10%..90% of the height and the time band ends at its top; a dome
  // master too small for the corner draws none (it would cover the disk), with the same band.
  CanvasOptions inside;
  inside.colorbar_outside = false;
  const CanvasLayout l = layout_canvas(512, 512, inside);
  EXPECT_EQ(l.colorbar_place.bar.y0, std::round(0.1 * 512));
  EXPECT_EQ(l.time_band_y1, l.colorbar_place.bar.y0);
  CanvasOptions small = inside;
  small.colorbar_in_corner = true;
  const CanvasLayout s256 = layout_canvas(256, 256, small), p256 = layout_canvas(256, 256, inside);
  EXPECT_EQ(s256.time_band_y1, p256.time_band_y1);
  EXPECT_EQ(s256.style.tick_font_px, p256.style.tick_font_px);
  EXPECT_FALSE(s256.colorbar_in_corner);
  EXPECT_FALSE(s256.colorbar);
  EXPECT_TRUE(s256.colorbar_dropped);
  EXPECT_TRUE(p256.colorbar);
  EXPECT_FALSE(p256.colorbar_dropped);
}

TEST(CanvasLayout, NoColorbarNoMargin) {
  CanvasOptions opt;
  opt.colorbar = false;
  const CanvasLayout l = layout_canvas(300, 200, opt);
  EXPECT_EQ(l.width, 300);
  EXPECT_FALSE(l.colorbar);
  EXPECT_FALSE(l.colorbar_outside);
  EXPECT_FLOAT_EQ(l.colorbar_place.bar.y0, 20);
  EXPECT_FLOAT_EQ(l.time_band_y1, 20);  // the time label's band
}

TEST(CanvasLayout, AxisMarginsMoveTheRegion) {
  CanvasOptions opt;
  opt.margin_left = 40, opt.margin_top = 10, opt.margin_right = 5, opt.margin_bottom = 30;
  const CanvasLayout plain = layout_canvas(256, 256, CanvasOptions{});
  const CanvasLayout l = layout_canvas(256, 256, opt);
  EXPECT_EQ(l.region.x, 40);
  EXPECT_EQ(l.region.y, 10);
  EXPECT_EQ(l.width, plain.width + 45);
  EXPECT_EQ(l.height, 256 + 40);
  EXPECT_FLOAT_EQ(l.colorbar_place.bar.x0, plain.colorbar_place.bar.x0 + 45);
  EXPECT_FLOAT_EQ(l.colorbar_place.bar.y0, plain.colorbar_place.bar.y0 + 10);
}

TEST(CanvasLayout, DegenerateSizesStillGiveACanvas) {
  const CanvasLayout l = layout_canvas(0, -5, CanvasOptions{});
  EXPECT_EQ(l.region.width, 1);
  EXPECT_EQ(l.region.height, 1);
  EXPECT_GT(l.width, 1);
}

}  // namespace
}  // namespace helio
