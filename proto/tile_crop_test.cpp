#include "proto/tile_crop.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "proto/span_codec.hpp"

namespace helio::proto {
namespace {

Tile numbered(PixelEncoding e, PixelBox box) {
  Tile t;
  t.canvas_width = 20;
  t.canvas_height = 20;
  t.cycle = 7;
  t.sim_rank = 3;
  t.order_position = 2;
  t.encoding = e;
  t.box = box;
  t.pixels.resize(box.area() * bytes_per_pixel(e));
  for (std::size_t i = 0; i < t.pixels.size(); ++i) t.pixels[i] = static_cast<std::uint8_t>(i * 7 + 1);
  return t;
}

TEST(TileCrop, KeepsTheRowsInsideTheBandByteForByte) {
  for (PixelEncoding e : {PixelEncoding::rgba8, PixelEncoding::rgba16f, PixelEncoding::abuffer}) {
    const Tile t = numbered(e, {2, 4, 3, 6});  // rows 4..9
    const Tile c = crop_rows(t, 6, 8);
    EXPECT_FALSE(validate(c)) << to_string(e);
    EXPECT_EQ(c.box, (PixelBox{2, 6, 3, 2}));
    EXPECT_EQ(c.cycle, 7u);
    EXPECT_EQ(c.sim_rank, 3u);
    EXPECT_EQ(c.order_position, 2u);
    const std::size_t row = 3 * bytes_per_pixel(e);
    ASSERT_EQ(c.pixels.size(), 2 * row);
    for (std::size_t i = 0; i < c.pixels.size(); ++i) EXPECT_EQ(c.pixels[i], t.pixels[2 * row + i]);
  }
}

TEST(TileCrop, BandsCoveringOrMissingTheBox) {
  const Tile t = numbered(PixelEncoding::abuffer, {0, 5, 4, 3});  // rows 5..7
  EXPECT_EQ(crop_rows(t, 0, 20), t);
  const Tile top = crop_rows(t, 0, 6);
  EXPECT_EQ(top.box, (PixelBox{0, 5, 4, 1}));
  const Tile none = crop_rows(t, 8, 12);
  EXPECT_TRUE(none.box.empty());
  EXPECT_TRUE(none.pixels.empty());
  EXPECT_FALSE(validate(none));
  EXPECT_TRUE(crop_rows(numbered(PixelEncoding::rgba8, {}), 0, 20).box.empty());
}

// A span tile is cut like its dense form (and comes out dense).
TEST(TileCrop, SpanTilesAreCutInTheirDenseForm) {
  Tile dense = numbered(PixelEncoding::rgba8, {2, 4, 6, 6});
  for (std::size_t i = 0; i < dense.box.area(); ++i)
    if (i % 3) std::fill_n(dense.pixels.begin() + static_cast<std::ptrdiff_t>(4 * i), 4, std::uint8_t{0});
  Tile spans = dense;
  compact(spans);
  ASSERT_EQ(spans.encoding, PixelEncoding::rgba8_spans);
  EXPECT_EQ(crop_rows(spans, 6, 8), crop_rows(dense, 6, 8));
}

}  // namespace
}  // namespace helio::proto
