#include "compositor/overlay_raster.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

namespace helio {
namespace {

const proto::Rgba kWhite{1, 1, 1, 1};

float red(const RgbImage& f, int x, int y) { return f.pixel(x, y)[0]; }

double column_sum(const RgbImage& f, int x) {
  double s = 0;
  for (int y = 0; y < f.height; ++y) s += red(f, x, y);
  return s;
}

TEST(Polyline, HorizontalLineCoversItsWidthPerColumn) {
  for (float w : {0.5f, 1.0f, 2.5f, 3.0f, 7.25f}) {
    RgbImage f(100, 40);
    const float yc = 20.3f;
    draw(f, proto::Polyline{{{10, yc}, {90, yc}}, w, kWhite, false});
    for (int x = 12; x < 88; ++x) {
      EXPECT_NEAR(column_sum(f, x), w, 1e-4) << "width " << w << " column " << x;
      // Only rows whose centre is within (w + 1) / 2 of the line get ink.
      for (int y = 0; y < f.height; ++y) {
        if (std::fabs(y + 0.5 - yc) >= (w + 1) / 2) {
          EXPECT_EQ(red(f, x, y), 0.0f) << "row " << y;
        }
      }
    }
    // Butt ends: nothing beyond the end points (pixel 90 is past x = 90).
    EXPECT_EQ(column_sum(f, 90), 0.0);
    EXPECT_EQ(column_sum(f, 8), 0.0);
    EXPECT_NEAR(column_sum(f, 10), w, 1e-4) << "pixel [10, 11) lies wholly inside";
  }
}

TEST(Polyline, FractionalEndCoversHalfAPixel) {
  RgbImage f(40, 20);
  draw(f, proto::Polyline{{{5, 10}, {20.5f, 10}}, 2, kWhite, false});  // rows 9 and 10 full
  EXPECT_FLOAT_EQ(red(f, 19, 9), 1.0f);
  EXPECT_NEAR(red(f, 20, 9), 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(red(f, 21, 9), 0.0f);
}

TEST(Polyline, JointsAreNotBlendedTwice) {
  // A translucent L: at the corner both segments cover the same pixels.
  const proto::Rgba half{1, 1, 1, 0.5f};
  RgbImage joined(60, 60);
  draw(joined, proto::Polyline{{{10, 10.5f}, {40.5f, 10.5f}, {40.5f, 50}}, 5, half, false});
  float brightest = 0;
  for (float v : joined.rgb) brightest = std::max(brightest, v);
  EXPECT_NEAR(brightest, 0.5f, 1e-6) << "one blend of alpha 0.5 over black";
  // Pixel (38, 11) lies inside both strokes (x in [10, 40.5] x y in [8, 13], and
  // x in [38, 43] x y in [10.5, 50]).
  EXPECT_NEAR(red(joined, 38, 11), 0.5f, 1e-6);

  // Drawn as two separate lines it blends twice: 0.5 + 0.5 * 0.5.
  RgbImage separate(60, 60);
  draw(separate, proto::Polyline{{{10, 10.5f}, {40.5f, 10.5f}}, 5, half, false});
  draw(separate, proto::Polyline{{{40.5f, 10.5f}, {40.5f, 50}}, 5, half, false});
  EXPECT_NEAR(red(separate, 38, 11), 0.75f, 1e-6);
}

TEST(Polyline, ClosedOutlineHasNoGapAtTheFirstPoint) {
  RgbImage f(50, 50);
  draw(f, proto::Polyline{{{10, 10}, {40, 10}, {40, 40}, {10, 40}}, 2, kWhite, true});
  // The left edge (back to the first point) is drawn, corners included.
  for (int y = 10; y < 40; ++y) EXPECT_NEAR(red(f, 9, y) + red(f, 10, y), 2.0f, 1e-5) << y;
  // Joins are round: the outer corner pixel's centre is sqrt(0.5) from the vertex.
  EXPECT_NEAR(red(f, 9, 9), 1.5f - std::sqrt(0.5f), 1e-5);
}

TEST(Polyline, DiagonalLineHasItsWidthAcrossTheLine) {
  RgbImage f(80, 80);
  draw(f, proto::Polyline{{{5, 5}, {75, 75}}, 3, kWhite, false});
  // Area of ink over a stretch away from the ends ~ length * width.
  double area = 0;
  for (int y = 20; y < 60; ++y)
    for (int x = 0; x < 80; ++x) area += red(f, x, y);
  EXPECT_NEAR(area, 40 * std::sqrt(2.0) * 3, 0.03 * 40 * std::sqrt(2.0) * 3);
}

TEST(Polyline, HugeCoordinatesAreClippedAndCheap) {
  RgbImage f(64, 64);
  const auto t0 = std::chrono::steady_clock::now();
  draw(f, proto::Polyline{{{-1e6f, -1e6f}, {1e6f, 1e6f}}, 3, kWhite, false});
  draw(f, proto::Polyline{{{-1e6f, 1e6f}, {1e6f, 1e6f}}, 3, kWhite, false});  // entirely outside
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 0.5);
  EXPECT_NEAR(red(f, 32, 32), 1.0f, 1e-6);
  EXPECT_EQ(red(f, 60, 3), 0.0f);
}

TEST(FilledRect, EdgesGetTheirFractionalArea) {
  RgbImage f(30, 12);
  draw(f, proto::FilledRect{10.25f, 5.5f, 20.75f, 8.0f, kWhite});
  EXPECT_FLOAT_EQ(red(f, 15, 6), 1.0f);
  EXPECT_FLOAT_EQ(red(f, 10, 6), 0.75f);
  EXPECT_FLOAT_EQ(red(f, 20, 6), 0.75f);
  EXPECT_FLOAT_EQ(red(f, 15, 5), 0.5f);
  EXPECT_FLOAT_EQ(red(f, 10, 5), 0.375f);
  EXPECT_FLOAT_EQ(red(f, 15, 8), 0.0f);
  double area = 0;
  for (float v : f.rgb) area += v;
  EXPECT_NEAR(area / 3, 10.5 * 2.5, 1e-4);
}

TEST(FilledRect, BlendsStraightAlpha) {
  RgbImage f(4, 4, 0, 0, 1);
  draw(f, proto::FilledRect{-5, -5, 50, 50, proto::Rgba{1, 0, 0, 0.25f}});  // also: clipped
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      EXPECT_FLOAT_EQ(f.pixel(x, y)[0], 0.25f);
      EXPECT_FLOAT_EQ(f.pixel(x, y)[1], 0.0f);
      EXPECT_FLOAT_EQ(f.pixel(x, y)[2], 0.75f);
    }
}

std::vector<proto::Rgba> distinct_colors(int n) {
  std::vector<proto::Rgba> c;
  for (int i = 0; i < n; ++i) c.push_back({i / float(n), 1 - i / float(n), (i % 3) / 2.0f, 1});
  return c;
}

TEST(Gradient, VerticalBandsRunFromTheBottom) {
  RgbImage f(30, 90);
  const auto colors = distinct_colors(8);
  draw(f, proto::Gradient{10, 10, 20, 74, true, colors});
  // 64 rows, 8 bands of 8 rows: rows 66..73 are band 0 (bottom), rows 10..17 band 7.
  for (int k = 0; k < 8; ++k)
    for (int y = 74 - 8 * (k + 1); y < 74 - 8 * k; ++y)
      for (int x = 10; x < 20; ++x) {
        EXPECT_FLOAT_EQ(f.pixel(x, y)[0], colors[k].r) << "row " << y;
        EXPECT_FLOAT_EQ(f.pixel(x, y)[1], colors[k].g) << "row " << y;
        EXPECT_FLOAT_EQ(f.pixel(x, y)[2], colors[k].b) << "row " << y;
      }
  EXPECT_FLOAT_EQ(f.pixel(15, 9)[1], 0.0f);
  EXPECT_FLOAT_EQ(f.pixel(15, 74)[1], 0.0f);
  EXPECT_FLOAT_EQ(f.pixel(20, 40)[1], 0.0f);
}

TEST(Gradient, MoreColoursThanRowsPicksTheBandAtTheCentre) {
  // 256 colours over 32 rows: row y (counted from the bottom, b = 31 - y) holds the band
  // containing its centre, (b + 0.5) * 8 -> colour 8 b + 4.
  RgbImage f(4, 32);
  const auto colors = distinct_colors(256);
  draw(f, proto::Gradient{0, 0, 4, 32, true, colors});
  for (int y = 0; y < 32; ++y) EXPECT_FLOAT_EQ(f.pixel(1, y)[0], colors[8 * (31 - y) + 4].r) << y;
}

TEST(Gradient, HorizontalBandsRunFromTheLeftWithSoftEdges) {
  RgbImage f(40, 10);
  const auto colors = distinct_colors(4);
  draw(f, proto::Gradient{4, 2.5f, 36, 8, false, colors});
  for (int k = 0; k < 4; ++k)
    for (int x = 4 + 8 * k; x < 12 + 8 * k; ++x) EXPECT_FLOAT_EQ(f.pixel(x, 5)[1], colors[k].g) << x;
  EXPECT_FLOAT_EQ(f.pixel(20, 2)[1], 0.5f * colors[2].g) << "half-covered top row";
}

// Box of pixels brighter than `level` in the red channel.
struct Ink {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0; }
};
Ink ink(const RgbImage& f, float level = 0.5f) {
  Ink b;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x)
      if (red(f, x, y) > level) {
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      }
  return b;
}

TEST(Text, AnchorsOnTheInkBox) {
  Font font;
  ASSERT_TRUE(font.ok()) << font.error();
  const std::pair<proto::Anchor, std::array<double, 2>> cases[] = {
      // Where the anchor point lies on the ink box, as fractions of its width and height.
      {proto::Anchor::top_left, {0, 0}},   {proto::Anchor::top, {0.5, 0}},   {proto::Anchor::top_right, {1, 0}},
      {proto::Anchor::left, {0, 0.5}},     {proto::Anchor::center, {0.5, 0.5}}, {proto::Anchor::right, {1, 0.5}},
      {proto::Anchor::bottom_left, {0, 1}}, {proto::Anchor::bottom, {0.5, 1}}, {proto::Anchor::bottom_right, {1, 1}}};
  for (const auto& [anchor, frac] : cases) {
    RgbImage f(240, 200);
    draw(f, proto::Text{"Hx8", 120, 100, 48, 0, anchor, kWhite}, font);
    const Ink b = ink(f, 0.0f);
    ASSERT_FALSE(b.empty());
    const double ax = b.x0 + frac[0] * (b.x1 + 1 - b.x0), ay = b.y0 + frac[1] * (b.y1 + 1 - b.y0);
    EXPECT_NEAR(ax, 120, 1.0) << static_cast<int>(anchor);
    EXPECT_NEAR(ay, 100, 1.0) << static_cast<int>(anchor);
  }
}

TEST(Text, RotatesAboutTheAnchor) {
  Font font;
  RgbImage flat(300, 300), up(300, 300);
  draw(flat, proto::Text{"T = 12.50", 150, 150, 30, 0, proto::Anchor::center, kWhite}, font);
  draw(up, proto::Text{"T = 12.50", 150, 150, 30, 90, proto::Anchor::center, kWhite}, font);
  const Ink a = ink(flat, 0.0f), b = ink(up, 0.0f);
  EXPECT_NEAR(b.x1 - b.x0, a.y1 - a.y0, 1.0);
  EXPECT_NEAR(b.y1 - b.y0, a.x1 - a.x0, 1.0);
  EXPECT_NEAR((b.x0 + b.x1 + 1) / 2.0, 150, 1.0);
  EXPECT_NEAR((b.y0 + b.y1 + 1) / 2.0, 150, 1.0);

  // Counter-clockwise on screen: anchored at its left end, the text runs upward.
  RgbImage left(300, 300);
  draw(left, proto::Text{"T = 12.50", 150, 150, 30, 90, proto::Anchor::left, kWhite}, font);
  const Ink c = ink(left, 0.0f);
  EXPECT_NEAR(c.y1 + 1, 150, 1.0);
  EXPECT_NEAR(c.y0, 150 - (a.x1 + 1 - a.x0), 1.0);
  EXPECT_NEAR((c.x0 + c.x1 + 1) / 2.0, 150, 1.0);
}

TEST(Text, CapHeightInPixels) {
  Font font;
  for (float s : {12.0f, 40.0f, 120.0f}) {
    RgbImage f(200, 200);
    draw(f, proto::Text{"H", 20, 180, s, 0, proto::Anchor::bottom_left, kWhite}, font);
    const Ink b = ink(f, 0.5f);
    EXPECT_NEAR(b.y1 - b.y0 + 1, 1493.0 / 2048.0 * s, 1.0) << s;
  }
}

TEST(Text, IsBlendedOnceWithItsAlpha) {
  Font font;
  RgbImage f(200, 100);
  draw(f, proto::Text{"WAVE", 100, 50, 60, 0, proto::Anchor::center, proto::Rgba{1, 1, 1, 0.5f}}, font);
  float brightest = 0;
  for (float v : f.rgb) brightest = std::max(brightest, v);
  EXPECT_NEAR(brightest, 0.5f, 1e-6);  // overlapping glyph edges (kerned "WA", "AV") max, not sum
}

TEST(Text, OutsideTheFrameDrawsNothingQuickly) {
  Font font;
  RgbImage f(64, 64);
  const auto t0 = std::chrono::steady_clock::now();
  draw(f, proto::Text{"far away", 9e5f, -9e5f, 1000, 33, proto::Anchor::center, kWhite}, font);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  for (float v : f.rgb) EXPECT_EQ(v, 0.0f);
}

TEST(DisplayList, DrawsInOrderAndRejectsInvalidLists) {
  Font font;
  RgbImage f(20, 20);
  proto::DisplayList list;
  list.items.push_back(proto::FilledRect{0, 0, 20, 20, proto::Rgba{1, 0, 0, 1}});
  list.items.push_back(proto::FilledRect{0, 0, 10, 20, proto::Rgba{0, 0, 1, 1}});
  EXPECT_EQ(draw_display_list(f, list, font), "");
  EXPECT_FLOAT_EQ(f.pixel(5, 5)[2], 1.0f);
  EXPECT_FLOAT_EQ(f.pixel(5, 5)[0], 0.0f);
  EXPECT_FLOAT_EQ(f.pixel(15, 5)[0], 1.0f);

  RgbImage g(20, 20);
  list.items.push_back(proto::Polyline{{{0, 0}, {5, 5}}, 1, proto::Rgba{2, 0, 0, 1}, false});
  const std::string err = draw_display_list(g, list, font);
  EXPECT_NE(err.find("item 2"), std::string::npos) << err;
  for (float v : g.rgb) EXPECT_EQ(v, 0.0f) << "an invalid list draws nothing";
}

}  // namespace
}  // namespace helio
