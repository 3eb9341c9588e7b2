#include "compositor/font.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <string>
#include <vector>

namespace helio {
namespace {

// DejaVu Sans's cap height: 1493 of 2048 font units (its OS/2 table), i.e. 0.729 em.
constexpr double kCapHeightEm = 1493.0 / 2048.0;

// Coverage of `text` drawn into a w x h canvas, and the box of the pixels at or above `level`.
struct Drawn {
  int w, h;
  std::vector<int> cov;
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;  // inclusive
  int at(int x, int y) const { return cov[static_cast<std::size_t>(y) * w + x]; }
};

Drawn draw_text(Font& font, const char* text, float size, float ox, float oy, float angle, int w, int h,
                int level = 128) {
  Drawn d{w, h, std::vector<int>(static_cast<std::size_t>(w) * h, 0)};
  font.rasterize(text, size, ox, oy, angle, PixelBox{0, 0, w, h}, [&](const GlyphCoverage& g) {
    EXPECT_GE(g.x0, 0);
    EXPECT_GE(g.y0, 0);
    EXPECT_LE(g.x0 + g.width, w);
    EXPECT_LE(g.y0 + g.height, h);
    for (int j = 0; j < g.height; ++j)
      for (int i = 0; i < g.width; ++i) {
        int& v = d.cov[static_cast<std::size_t>(g.y0 + j) * w + g.x0 + i];
        v = std::max<int>(v, g.coverage[j * g.width + i]);
      }
  });
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (d.at(x, y) >= level) {
        d.x0 = std::min(d.x0, x), d.x1 = std::max(d.x1, x);
        d.y0 = std::min(d.y0, y), d.y1 = std::max(d.y1, y);
      }
  return d;
}

TEST(Font, LoadsTheEmbeddedFace) {
  Font font;
  EXPECT_TRUE(font.ok()) << font.error();
}

TEST(Font, CapHeightOfHMatchesDejaVu) {
  Font font;
  for (float s : {6.0f, 12.0f, 25.6f, 48.0f, 200.0f, 700.0f}) {
    const TextMetrics m = font.measure("H", s);
    EXPECT_NEAR(m.ink.height(), kCapHeightEm * s, 0.002 * s) << "size " << s;
    EXPECT_NEAR(m.ink.y1, 0.0, 1e-3 * s) << "H stands on the baseline";
    EXPECT_LT(m.ink.y0, 0.0f) << "ink above the baseline is negative y";
  }
}

TEST(Font, RasterizedCapHeightMatches) {
  Font font;
  const Drawn d = draw_text(font, "H", 100, 20.3f, 110.6f, 0, 120, 130);
  ASSERT_LE(d.y0, d.y1);
  // Rows at least half covered: the cap height within a pixel.
  EXPECT_NEAR(d.y1 - d.y0 + 1, kCapHeightEm * 100, 1.0);
  EXPECT_NEAR(d.y1 + 1, 110.6, 1.0);  // bottom of the H on the baseline
}

TEST(Font, WidthScalesLinearlyWithSize) {
  Font font;
  const char* text = "Heliograph T = 12.50";
  const TextMetrics ref = font.measure(text, 10);
  ASSERT_GT(ref.advance, 0);
  for (float s : {7.0f, 20.0f, 33.3f, 400.0f}) {
    const TextMetrics m = font.measure(text, s);
    EXPECT_NEAR(m.advance / s, ref.advance / 10, 1e-5) << "size " << s;
    EXPECT_NEAR(m.ink.width() / s, ref.ink.width() / 10, 1e-5) << "size " << s;
  }
  // And rasterized: twice the size, twice the ink width (within the pixel grid).
  const Drawn a = draw_text(font, "Heliograph", 20, 5, 40, 0, 300, 60);
  const Drawn b = draw_text(font, "Heliograph", 40, 5, 60, 0, 300, 80);
  EXPECT_NEAR(b.x1 - b.x0 + 1, 2.0 * (a.x1 - a.x0 + 1), 2.0);
}

TEST(Font, KerningPullsPairsTogether) {
  Font font;
  // DejaVu Sans kerns "AV" and "To" tighter than the letters' own advances.
  for (const char* pair : {"AV", "To"}) {
    const std::string p(pair);
    const float sum = font.measure(p.substr(0, 1), 100).advance + font.measure(p.substr(1), 100).advance;
    EXPECT_LT(font.measure(p, 100).advance, sum - 2.0f) << pair;
  }
  // No kerning between "H" and "H": advances simply add up.
  EXPECT_NEAR(font.measure("HH", 100).advance, 2 * font.measure("H", 100).advance, 1e-3);
  EXPECT_TRUE(font.measure(" ", 50).ink.empty());
  EXPECT_GT(font.measure(" ", 50).advance, 0);
}

TEST(Font, NinetyDegreesTransposesTheInkBox) {
  Font font;
  const float ox = 100, oy = 250;
  const Drawn flat = draw_text(font, "Heliograph", 40, ox, oy, 0, 320, 320);
  const Drawn up = draw_text(font, "Heliograph", 40, ox, oy, 90, 320, 320);
  ASSERT_LE(flat.x0, flat.x1);
  ASSERT_LE(up.x0, up.x1);
  EXPECT_NEAR(up.x1 - up.x0, flat.y1 - flat.y0, 1.0);
  EXPECT_NEAR(up.y1 - up.y0, flat.x1 - flat.x0, 1.0);
  // Counter-clockwise on screen: the text runs upwards from the origin, its ascenders point left.
  EXPECT_LE(up.y1, oy + 1);
  EXPECT_NEAR(up.y0, oy - (flat.x1 + 1 - ox), 1.5);
  EXPECT_LT(up.x0, ox - 20);
  EXPECT_LE(up.x1, ox + 12);  // the descender of "g" and "p" sticks out right of the baseline
}

TEST(Font, GreekLettersHaveTheirOwnGlyphs) {
  Font font;
  const Drawn pi = draw_text(font, "\xCF\x80", 40, 10, 45, 0, 60, 60, 1);           // π
  const Drawn theta = draw_text(font, "\xCE\xB8", 40, 10, 45, 0, 60, 60, 1);        // θ
  const Drawn missing = draw_text(font, "\xEE\x80\x80", 40, 10, 45, 0, 60, 60, 1);  // U+E000, not in DejaVu
  ASSERT_LE(pi.x0, pi.x1) << "π has ink";
  ASSERT_LE(theta.x0, theta.x1) << "θ has ink";
  EXPECT_NE(pi.cov, theta.cov);
  EXPECT_NE(pi.cov, missing.cov) << "π is not the missing-glyph box";
  EXPECT_NE(theta.cov, missing.cov);
  // θ is taller than π (an ascender letter against an x-height letter).
  EXPECT_GT(font.measure("\xCE\xB8", 40).ink.height(), 1.2f * font.measure("\xCF\x80", 40).ink.height());
}

TEST(Font, MalformedUtf8DoesNotStopTheRest) {
  Font font;
  const TextMetrics bad = font.measure("A\xFF\xC3(B", 30);  // a stray byte and a cut sequence
  const TextMetrics ab = font.measure("AB", 30);
  EXPECT_GT(bad.advance, ab.advance);  // replacement glyphs take room, A and B are still there
  EXPECT_FALSE(bad.ink.empty());
}

TEST(Font, ClippingBoundsTheWork) {
  Font font;
  int calls = 0;
  font.rasterize("far away", 30, 1e6f, 1e6f, 0, PixelBox{0, 0, 64, 64}, [&](const GlyphCoverage&) { ++calls; });
  EXPECT_EQ(calls, 0);
  // A 2000 px glyph over a 64 px frame hands over only the visible part.
  std::size_t largest = 0;
  font.rasterize("W", 2000, -500, 1200, 15, PixelBox{0, 0, 64, 64}, [&](const GlyphCoverage& g) {
    largest = std::max(largest, static_cast<std::size_t>(g.width) * g.height);
  });
  EXPECT_GT(largest, 0u);
  EXPECT_LE(largest, 64u * 64u);
}

}  // namespace
}  // namespace helio
