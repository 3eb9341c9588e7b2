// The colorbar display list (sim_side) drawn by the overlay rasterizer (compositor).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "compositor/image.hpp"
#include "compositor/overlay_raster.hpp"
#include "sim_side/overlay/colorbar.hpp"
#include "sim_side/overlay/time_label.hpp"
#include "tests/overlay_boxes.hpp"

namespace helio {
namespace {

using testing::Box;
using testing::expected_ink_box;

// 256 distinct colours, so a row showing the wrong LUT entry cannot pass.
std::vector<proto::Rgba> test_lut() {
  std::vector<proto::Rgba> lut;
  for (int i = 0; i < 256; ++i) lut.push_back({i / 255.0f, 1 - i / 255.0f, ((i * 37) % 256) / 255.0f, 0.3f});
  return lut;
}

std::vector<const proto::Text*> texts(const proto::DisplayList& list) {
  std::vector<const proto::Text*> out;
  for (const auto& item : list.items)
    if (const auto* t = std::get_if<proto::Text>(&item)) out.push_back(t);
  return out;
}

int ink_pixels(const RgbImage& f, const Box& b, const std::array<double, 3>& bg) {
  int n = 0;
  for (int y = std::max(0, int(std::floor(b.y0))); y < std::min(f.height, int(std::ceil(b.y1))); ++y)
    for (int x = std::max(0, int(std::floor(b.x0))); x < std::min(f.width, int(std::ceil(b.x1))); ++x)
      if (std::fabs(f.pixel(x, y)[0] - bg[0]) > 0.5) ++n;
  return n;
}

struct Drawn {
  CanvasLayout layout;
  proto::DisplayList list;
  RgbImage frame;
};

Drawn draw_colorbar(int w, int h, bool outside, const ColorbarSpec& spec, std::array<double, 3> bg = {0, 0, 0}) {
  CanvasOptions opt;
  opt.colorbar_outside = outside;
  opt.background = bg;
  Drawn d{layout_canvas(w, h, opt), {}, {}};
  d.frame = RgbImage(d.layout.width, d.layout.height, float(bg[0]), float(bg[1]), float(bg[2]));
  EXPECT_EQ(append_colorbar(d.list, d.layout, spec), "");
  Font font;
  EXPECT_EQ(draw_display_list(d.frame, d.list, font), "");
  return d;
}

TEST(ColorbarRaster, GradientRowsShowTheLutColours) {
  const ColorbarSpec spec{test_lut(), 0.1, 1000, true, {}, "N"};
  const Drawn d = draw_colorbar(200, 200, true, spec);
  const BoxF& bar = d.layout.colorbar_place.bar;
  ASSERT_EQ(bar.y0, std::round(bar.y0));
  const Rgb8Image img = to_rgb8(d.frame);
  const double height = bar.y1 - bar.y0;
  int rows = 0;
  for (int y = int(bar.y0); y < int(bar.y1); ++y) {
    // Band rule of the rasterizer: LUT entry k fills [y1 - (k+1) h/n, y1 - k h/n); a row
    // takes the band holding its centre. Colours are drawn opaque whatever the LUT alpha.
    const int k = static_cast<int>(std::floor((bar.y1 - (y + 0.5)) / height * 256));
    for (int x = int(bar.x0); x < int(bar.x1); ++x) {
      const std::uint8_t* p = img.pixels.data() + 3 * (std::size_t(y) * img.width + x);
      ASSERT_EQ(p[0], to_u8(spec.lut[k].r)) << "row " << y << " column " << x;
      ASSERT_EQ(p[1], to_u8(spec.lut[k].g)) << "row " << y;
      ASSERT_EQ(p[2], to_u8(spec.lut[k].b)) << "row " << y;
    }
    ++rows;
  }
  EXPECT_GT(rows, 100);
  // Bottom row shows (nearly) the first LUT entry, the top row the last.
  EXPECT_LT(std::floor(0.5 / height * 256), 2);
  EXPECT_GT(std::floor((height - 0.5) / height * 256), 253);
}

TEST(ColorbarRaster, TickLabelsAndTitleHaveInkWhereTheySit) {
  const ColorbarSpec spec{test_lut(), 0.1, 1000, true, {}, "N / n0"};
  const Drawn d = draw_colorbar(256, 256, true, spec);
  Font font;
  const auto t = texts(d.list);
  ASSERT_EQ(t.size(), 6u);  // five decades and the title
  const char* expect[] = {"0.1", "1", "10", "100", "1000"};
  const BoxF& bar = d.layout.colorbar_place.bar;
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(t[i]->utf8, expect[i]);
    // Decade i sits at i/4 of the bar from the bottom, the label centred on it.
    const Box b = expected_ink_box(font, *t[i]);
    EXPECT_NEAR((b.y0 + b.y1) / 2, bar.y1 - i / 4.0 * (bar.y1 - bar.y0), 1.0) << expect[i];
    EXPECT_GT(ink_pixels(d.frame, b, {0, 0, 0}), 3) << expect[i];
    EXPECT_GE(b.x0, bar.x1) << "labels right of the bar";
  }
  EXPECT_EQ(t[5]->utf8, "N / n0");
  const Box title = expected_ink_box(font, *t[5]);
  EXPECT_GT(title.y1 - title.y0, title.x1 - title.x0) << "the title reads upwards";
  EXPECT_GT(ink_pixels(d.frame, title, {0, 0, 0}), 10);
}

TEST(ColorbarRaster, OutsideLayoutLeavesTheRegionUntouched) {
  const ColorbarSpec spec{test_lut(), -1, 1, false, {}, "E_x"};
  const std::array<double, 3> bg{0.2, 0.3, 0.4};
  const Drawn d = draw_colorbar(128, 160, true, spec, bg);
  EXPECT_GT(d.layout.width, 128);
  EXPECT_EQ(d.layout.height, 160);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 128; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(d.frame.pixel(x, y)[c], float(bg[c])) << x << "," << y;
  // ... and something was drawn in the margin.
  int changed = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 128; x < d.layout.width; ++x) changed += d.frame.pixel(x, y)[0] != float(bg[0]);
  EXPECT_GT(changed, 500);
}

TEST(ColorbarRaster, InsideLayoutHasATranslucentBacking) {
  CanvasOptions opt;
  opt.colorbar_outside = false;
  const CanvasLayout l = layout_canvas(240, 240, opt);
  ASSERT_EQ(l.width, 240);
  RgbImage frame(240, 240, 1, 1, 1);  // bright data everywhere
  proto::DisplayList list;
  append_colorbar(list, l, ColorbarSpec{test_lut(), 0, 1, false, {}, "Rho"});
  Font font;
  ASSERT_EQ(draw_display_list(frame, list, font), "");
  const BoxF& block = l.colorbar_place.block;
  // A corner of the backing box: 60% black (the background) over white.
  EXPECT_NEAR(frame.pixel(int(block.x0) + 1, int(block.y0) + 1)[0], 0.4f, 1e-5);
  // Ink is white on the dark backing; the data outside the block is untouched.
  EXPECT_FLOAT_EQ(frame.pixel(5, 5)[0], 1.0f);
  EXPECT_FLOAT_EQ(frame.pixel(int(block.x0) - 2, 120)[1], 1.0f);
  for (const proto::Text* t : texts(list)) {
    const Box b = expected_ink_box(font, *t);
    EXPECT_TRUE(b.inside(block.x0, block.y0, block.x1, block.y1)) << t->utf8;
  }
}

TEST(ColorbarLayout, EverythingFitsTheCanvasAtEverySize) {
  Font font;
  // Wide labels ("-2e+05") and a long title stress the reserved room.
  const ColorbarSpec spec{test_lut(), -2e5, 2e5, false, {}, "|B| in units of B0, lab frame"};
  for (int size : {64, 256, 1024, 4096}) {
    for (bool outside : {true, false}) {
      CanvasOptions opt;
      opt.colorbar_outside = outside;
      const CanvasLayout l = layout_canvas(size, size, opt);
      proto::DisplayList list;
      ASSERT_EQ(append_colorbar(list, l, spec), "");
      append_time_label(list, l, 1234.5);
      const auto t = texts(list);
      ASSERT_EQ(t.size(), 7u);
      std::vector<Box> boxes;
      for (const proto::Text* x : t) boxes.push_back(expected_ink_box(font, *x));
      const Box& title = boxes[5];
      const Box& time = boxes[6];
      for (int i = 0; i < 6; ++i) {
        EXPECT_TRUE(boxes[i].inside(0, 0, l.width, l.height)) << size << " " << t[i]->utf8;
        if (outside) {
          EXPECT_GE(boxes[i].x0, l.region.right()) << size << " " << t[i]->utf8;
        }
        if (i < 5) {
          EXPECT_FALSE(boxes[i].overlaps(title)) << size << " " << t[i]->utf8;
        }
        if (i < 4) {
          EXPECT_FALSE(boxes[i].overlaps(boxes[i + 1])) << size << " " << t[i]->utf8;
        }
      }
      // The time label stays in the region, in the band above the colorbar.
      EXPECT_TRUE(time.inside(l.region.x, l.region.y, l.region.right(), l.colorbar_place.bar.y0)) << size;
      // At 64 px the fonts' legibility floor makes the backing box reach into that band.
      if (size >= 256) {
        EXPECT_FALSE(time.overlaps({l.colorbar_place.block.x0, l.colorbar_place.block.y0,
                                    l.colorbar_place.block.x1, l.colorbar_place.block.y1}))
            << size;
      }
    }
  }
}

TEST(ColorbarRaster, UnusableInputWarnsAndStillDrawsTheRest) {
  const CanvasLayout l = layout_canvas(128, 128, CanvasOptions{});
  proto::DisplayList list;
  const std::string w = append_colorbar(list, l, ColorbarSpec{test_lut(), 0, 10, true, {}, "N"});
  EXPECT_NE(w.find("[0, 10] on a log scale"), std::string::npos) << w;
  EXPECT_EQ(texts(list).size(), 1u);  // the title only
  proto::DisplayList empty_lut;
  EXPECT_NE(append_colorbar(empty_lut, l, ColorbarSpec{{}, 0, 1, false, {}, "N"}).find("no colours"),
            std::string::npos);
  EXPECT_EQ(texts(empty_lut).size(), 6u);  // ticks and title are still there
  Font font;
  RgbImage f(l.width, l.height);
  EXPECT_EQ(draw_display_list(f, empty_lut, font), "");
}

}  // namespace
}  // namespace helio
