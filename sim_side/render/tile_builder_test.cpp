// build_tile: the tile keeps exactly the bounding box of the painted pixels, quantized.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "proto/half.hpp"
#include "sim_side/render/tile_builder.hpp"

namespace helio {
namespace {

TEST(TileBuilder, TightensToThePaintedPixels) {
  const proto::PixelBox fp{10, 20, 6, 5};
  std::vector<float> px(4 * 30, 0.0f);
  auto set = [&](int x, int y, float v) {
    float* p = px.data() + 4 * (y * 6 + x);
    p[0] = p[1] = p[2] = v * 0.5f;
    p[3] = v;
  };
  set(1, 1, 1.0f);
  set(4, 3, 0.2f);
  const proto::Tile t = build_tile(px, fp, 100, 80, proto::PixelEncoding::rgba8);
  EXPECT_EQ(t.canvas_width, 100u);
  EXPECT_EQ(t.canvas_height, 80u);
  EXPECT_EQ(t.box, (proto::PixelBox{11, 21, 4, 3}));
  ASSERT_EQ(t.pixels.size(), 4u * 12u);
  EXPECT_FALSE(proto::validate(t));
  // (1, 1) is the first pixel of the tight box; (4, 3) the last.
  EXPECT_EQ(t.pixels[0], 128);  // 0.5 * 255 = 127.5 rounds up
  EXPECT_EQ(t.pixels[3], 255);
  EXPECT_EQ(t.pixels[4 * 11 + 0], 26);  // 0.1 * 255 = 25.5
  EXPECT_EQ(t.pixels[4 * 11 + 3], 51);
  for (int i = 1; i < 11; ++i) EXPECT_EQ(t.pixels[4 * i + 3], 0) << i;
}

TEST(TileBuilder, EmptyFootprintGivesAHeaderOnlyTile) {
  const proto::PixelBox fp{3, 4, 5, 2};
  const std::vector<float> px(4 * 10, 0.0f);
  const proto::Tile t = build_tile(px, fp, 16, 16, proto::PixelEncoding::rgba16f);
  EXPECT_TRUE(t.box.empty());
  EXPECT_TRUE(t.pixels.empty());
  EXPECT_EQ(t.encoding, proto::PixelEncoding::rgba16f);
  EXPECT_FALSE(proto::validate(t));
}

TEST(TileBuilder, Rgba16fKeepsHalfPrecision) {
  const proto::PixelBox fp{0, 0, 1, 1};
  const std::vector<float> px{0.1f, 0.2f, 0.3f, 1.0f};
  const proto::Tile t = build_tile(px, fp, 1, 1, wire_encoding(WireFormat::rgba16f));
  ASSERT_EQ(t.pixels.size(), 8u);
  const auto h = static_cast<std::uint16_t>(t.pixels[0] | (t.pixels[1] << 8));
  EXPECT_NEAR(proto::half_to_float(h), 0.1f, 1e-4f);
}

TEST(TileBuilder, RejectsMismatchedInput) {
  const std::vector<float> px(4 * 3, 0.0f);
  EXPECT_THROW(build_tile(px, {0, 0, 2, 2}, 4, 4, proto::PixelEncoding::rgba8), std::invalid_argument);
  EXPECT_THROW(build_tile(px, {0, 0, 3, 1}, 4, 4, proto::PixelEncoding::abuffer), std::invalid_argument);
}

}  // namespace
}  // namespace helio
