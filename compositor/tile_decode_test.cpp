#include "compositor/tile_decode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "proto/half.hpp"
#include "proto/pixel_codec.hpp"
#include "proto/span_codec.hpp"

namespace helio {
namespace {

using proto::PixelEncoding;
using proto::TileErrorKind;

proto::Tile wire_tile(PixelEncoding enc, proto::PixelBox box, std::vector<std::uint8_t> px) {
  proto::Tile t;
  t.sim_rank = 5;
  t.scene_index = 2;
  t.cycle = 7;
  t.canvas_width = 16;
  t.canvas_height = 8;
  t.box = box;
  t.encoding = enc;
  t.pixels = std::move(px);
  return t;
}

void put_half(std::vector<std::uint8_t>& v, float f) {
  const std::uint16_t h = proto::float_to_half(f);
  v.push_back(static_cast<std::uint8_t>(h & 0xff));
  v.push_back(static_cast<std::uint8_t>(h >> 8));
}

TEST(TileDecode, Rgba8BecomesCodesOver255AtTheBox) {
  const DecodedTile d =
      to_float_tile(wire_tile(PixelEncoding::rgba8, {3, 2, 2, 1}, {51, 0, 102, 204, 0, 0, 0, 255}));
  ASSERT_FALSE(d.error) << d.error.message;
  EXPECT_EQ(d.tile.box, (proto::PixelBox{3, 2, 2, 1}));
  EXPECT_FLOAT_EQ(d.tile.at(3, 2)[0], 0.2f);
  EXPECT_FLOAT_EQ(d.tile.at(3, 2)[2], 0.4f);
  EXPECT_FLOAT_EQ(d.tile.at(3, 2)[3], 0.8f);
  EXPECT_EQ(d.tile.at(4, 2)[3], 1.0f);
}

// A tile in row spans decodes to exactly what its dense form gives: the runs' pixels, and
// transparent pixels between them; a bad pixel in a run is named at its own coordinates.
TEST(TileDecode, RowSpansDecodeLikeTheirDenseForm) {
  for (PixelEncoding enc : {PixelEncoding::rgba8, PixelEncoding::rgba16f}) {
    const proto::PixelBox box{2, 1, 6, 4};
    std::vector<float> rgba(4 * box.area(), 0.0f);
    for (std::size_t i = 0; i < box.area(); ++i)
      if ((i * 5) % 7 < 3) {
        const float a = 0.1f + 0.1f * static_cast<float>(i % 8);
        rgba[4 * i] = 0.5f * a;
        rgba[4 * i + 3] = a;
      }
    proto::Tile dense = wire_tile(enc, box, {});
    ASSERT_TRUE(proto::encode_pixels(rgba.data(), box.area(), enc, dense.pixels));
    proto::Tile spans = dense;
    proto::compact(spans);
    ASSERT_TRUE(proto::is_span_encoding(spans.encoding)) << proto::to_string(enc);
    const DecodedTile a = to_float_tile(dense), b = to_float_tile(spans);
    ASSERT_FALSE(b.error) << b.error.message;
    EXPECT_EQ(b.tile.box, a.tile.box);
    EXPECT_EQ(b.tile.rgba, a.tile.rgba);
  }
  std::vector<std::uint8_t> px(32, 0);  // pixels 3 and 7 of an 8-pixel row; (10, 3) has r > a
  px[12] = 10;
  px[15] = 20;
  px[28] = 30;
  px[31] = 20;
  proto::Tile bad = wire_tile(PixelEncoding::rgba8, {3, 3, 8, 1}, px);
  proto::compact(bad);
  ASSERT_EQ(bad.encoding, PixelEncoding::rgba8_spans);
  const DecodedTile d = to_float_tile(bad);
  EXPECT_EQ(d.error.kind, TileErrorKind::bad_pixel);
  EXPECT_NE(d.error.message.find("pixel (10, 3)"), std::string::npos) << d.error.message;
}

TEST(TileDecode, Rgba16fBecomesItsHalves) {
  std::vector<std::uint8_t> px;
  for (float f : {0.125f, 0.0f, 0.25f, 0.5f}) put_half(px, f);
  const DecodedTile d = to_float_tile(wire_tile(PixelEncoding::rgba16f, {0, 7, 1, 1}, px));
  ASSERT_FALSE(d.error) << d.error.message;
  EXPECT_EQ(d.tile.at(0, 7)[0], 0.125f);
  EXPECT_EQ(d.tile.at(0, 7)[2], 0.25f);
  EXPECT_EQ(d.tile.at(0, 7)[3], 0.5f);
}

TEST(TileDecode, EncodedRandomTilesComeBackWithinOneQuantizationStep) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> src(4 * 6 * 5);
  for (std::size_t k = 0; k < src.size(); k += 4) {
    src[k + 3] = u(rng);
    for (int c = 0; c < 3; ++c) src[k + c] = src[k + 3] * u(rng);
  }
  for (PixelEncoding enc : {PixelEncoding::rgba8, PixelEncoding::rgba16f}) {
    proto::Tile t = wire_tile(enc, {10, 3, 6, 5}, {});
    ASSERT_TRUE(proto::encode_pixels(src.data(), 30, enc, t.pixels));
    const DecodedTile d = to_float_tile(t);
    ASSERT_FALSE(d.error) << d.error.message;
    const float tol = enc == PixelEncoding::rgba8 ? 0.5f / 255 + 1e-7f : std::ldexp(1.0f, -11);
    for (std::size_t k = 0; k < src.size(); ++k) ASSERT_NEAR(d.tile.rgba[k], src[k], tol) << k;
  }
}

TEST(TileDecode, EmptyTileDecodesToTheEmptyTile) {
  const DecodedTile d = to_float_tile(wire_tile(PixelEncoding::rgba8, {0, 0, 0, 0}, {}));
  EXPECT_FALSE(d.error);
  EXPECT_TRUE(d.tile.empty());
}

TEST(TileDecode, RejectsWrongPayloadSize) {
  const DecodedTile d = to_float_tile(wire_tile(PixelEncoding::rgba8, {0, 0, 2, 2}, std::vector<std::uint8_t>(15, 0)));
  EXPECT_EQ(d.error.kind, TileErrorKind::payload_size);
  EXPECT_NE(d.error.message.find("rank 5"), std::string::npos) << d.error.message;
  EXPECT_TRUE(d.tile.empty());
  const DecodedTile h = to_float_tile(wire_tile(PixelEncoding::rgba16f, {0, 0, 2, 2}, std::vector<std::uint8_t>(16, 0)));
  EXPECT_EQ(h.error.kind, TileErrorKind::payload_size);
}

TEST(TileDecode, RejectsBoxOutsideCanvas) {
  const DecodedTile d = to_float_tile(wire_tile(PixelEncoding::rgba8, {15, 0, 2, 1}, std::vector<std::uint8_t>(8, 0)));
  EXPECT_EQ(d.error.kind, TileErrorKind::box_outside_canvas);
  const DecodedTile e = to_float_tile(wire_tile(PixelEncoding::rgba8, {0, 8, 1, 1}, std::vector<std::uint8_t>(4, 0)));
  EXPECT_EQ(e.error.kind, TileErrorKind::box_outside_canvas);
}

TEST(TileDecode, RejectsAbufferTiles) {
  const DecodedTile d = to_float_tile(wire_tile(PixelEncoding::abuffer, {0, 0, 1, 1}, std::vector<std::uint8_t>(8, 0)));
  EXPECT_EQ(d.error.kind, TileErrorKind::unsupported_encoding);
}

TEST(TileDecode, RejectsPixelsThatAreNotPremultiplied) {
  // Colour 200 above alpha 100 at the second pixel, i.e. (4, 2) in region coordinates.
  const DecodedTile d = to_float_tile(
      wire_tile(PixelEncoding::rgba8, {3, 2, 2, 1}, {0, 0, 0, 0, 10, 200, 10, 100}));
  EXPECT_EQ(d.error.kind, TileErrorKind::bad_pixel);
  EXPECT_NE(d.error.message.find("(4, 2)"), std::string::npos) << d.error.message;
  EXPECT_TRUE(d.tile.empty());

  for (float bad : {NAN, INFINITY, 1.5f, -0.25f}) {
    std::vector<std::uint8_t> px;
    for (float f : {0.0f, 0.0f, 0.0f}) put_half(px, f);
    put_half(px, bad);
    const DecodedTile h = to_float_tile(wire_tile(PixelEncoding::rgba16f, {0, 0, 1, 1}, px));
    EXPECT_EQ(h.error.kind, TileErrorKind::bad_pixel) << bad;
  }
}

}  // namespace
}  // namespace helio
