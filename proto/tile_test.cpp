#include "proto/tile.hpp"

#include <gtest/gtest.h>

namespace helio::proto {
namespace {

Tile good_tile() {
  Tile t;
  t.sim_rank = 3;
  t.scene_index = 1;
  t.cycle = 40;
  t.canvas_width = 64;
  t.canvas_height = 32;
  t.box = {10, 4, 5, 2};
  t.encoding = PixelEncoding::rgba8;
  t.pixels.assign(5 * 2 * 4, 0);
  return t;
}

TEST(Tile, PixelSizes) {
  EXPECT_EQ(bytes_per_pixel(PixelEncoding::rgba8), 4u);
  EXPECT_EQ(bytes_per_pixel(PixelEncoding::rgba16f), 8u);
  EXPECT_EQ(bytes_per_pixel(PixelEncoding::abuffer), 8u);      // rgba8 + float32 depth
  EXPECT_EQ(bytes_per_pixel(PixelEncoding::abuffer16f), 12u);  // rgba16f + float32 depth
  EXPECT_EQ(bytes_per_pixel(static_cast<PixelEncoding>(9)), 0u);
}

TEST(Tile, AcceptsConsistentTiles) {
  EXPECT_FALSE(validate(good_tile()));
  Tile edge = good_tile();  // touching the right and bottom canvas edges is inside
  edge.box = {59, 30, 5, 2};
  EXPECT_FALSE(validate(edge));
  Tile wide = good_tile();
  wide.encoding = PixelEncoding::rgba16f;
  wide.pixels.resize(5 * 2 * 8);
  EXPECT_FALSE(validate(wide));
  Tile empty = good_tile();  // header only: any position, no payload
  empty.box = {1000, 1000, 0, 7};
  empty.pixels.clear();
  EXPECT_FALSE(validate(empty));
}

TEST(Tile, RejectsWrongPayloadSize) {
  Tile t = good_tile();
  t.pixels.pop_back();
  const TileError e = validate(t);
  EXPECT_EQ(e.kind, TileErrorKind::payload_size);
  EXPECT_NE(e.message.find("rank 3"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("expected 40"), std::string::npos) << e.message;

  Tile wrong_encoding = good_tile();  // rgba8-sized payload declared as rgba16f
  wrong_encoding.encoding = PixelEncoding::rgba16f;
  EXPECT_EQ(validate(wrong_encoding).kind, TileErrorKind::payload_size);

  Tile empty = good_tile();
  empty.box.width = 0;
  EXPECT_EQ(validate(empty).kind, TileErrorKind::payload_size);
}

TEST(Tile, RejectsBoxOutsideCanvas) {
  Tile t = good_tile();
  t.box.x0 = 60;  // 60 + 5 > 64
  EXPECT_EQ(validate(t).kind, TileErrorKind::box_outside_canvas);
  t = good_tile();
  t.box.y0 = 31;  // 31 + 2 > 32
  const TileError e = validate(t);
  EXPECT_EQ(e.kind, TileErrorKind::box_outside_canvas);
  EXPECT_NE(e.message.find("64x32"), std::string::npos) << e.message;
  t = good_tile();
  t.box.x0 = 0xffffffffu;  // x0 + width wraps in 32 bits
  EXPECT_EQ(validate(t).kind, TileErrorKind::box_outside_canvas);
}

TEST(Tile, RejectsBadCanvasAndEncoding) {
  Tile t = good_tile();
  t.canvas_height = 0;
  EXPECT_EQ(validate(t).kind, TileErrorKind::bad_canvas);
  t = good_tile();
  t.canvas_width = kMaxCanvasSide + 1;
  EXPECT_EQ(validate(t).kind, TileErrorKind::bad_canvas);
  t = good_tile();
  t.encoding = static_cast<PixelEncoding>(6);
  EXPECT_EQ(validate(t).kind, TileErrorKind::bad_encoding);
}

}  // namespace
}  // namespace helio::proto
