#include "proto/abuffer_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "proto/half.hpp"
#include "proto/pixel_codec.hpp"

namespace helio::proto {
namespace {

TEST(AbufferCodec, ColourAsRgba8ThenLittleEndianDepth) {
  const float rgba[8] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.0f, 0.0f, 0.5f};
  const float depth[2] = {1.0f, -0.0f};
  std::vector<std::uint8_t> out;
  ASSERT_TRUE(encode_abuffer_pixels(rgba, depth, 2, PixelEncoding::abuffer, out));
  ASSERT_EQ(out.size(), 16u);
  std::uint8_t q[4];
  quantize_rgba8(rgba, q);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(out[static_cast<std::size_t>(c)], q[c]);
  // 1.0f is 0x3f800000: little-endian 00 00 80 3f.
  EXPECT_EQ(out[4], 0x00);
  EXPECT_EQ(out[5], 0x00);
  EXPECT_EQ(out[6], 0x80);
  EXPECT_EQ(out[7], 0x3f);
  EXPECT_EQ(out[15], 0x80);  // -0.0f: the sign bit in the last byte
}

TEST(AbufferCodec, SixteenBitColourThenDepth) {
  const float rgba[4] = {0.25f, 0.5f, 0.125f, 0.75f};
  const float depth = 2.0f;  // 0x40000000
  std::vector<std::uint8_t> out;
  ASSERT_TRUE(encode_abuffer_pixels(rgba, &depth, 1, PixelEncoding::abuffer16f, out));
  ASSERT_EQ(out.size(), 12u);
  EXPECT_EQ(out[0] | (out[1] << 8), float_to_half(0.25f));
  EXPECT_EQ(out[6] | (out[7] << 8), float_to_half(0.75f));
  EXPECT_EQ(out[8], 0x00);
  EXPECT_EQ(out[11], 0x40);
  float back[4], d = 0;
  decode_abuffer_pixel(out.data(), PixelEncoding::abuffer16f, back, &d);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(back[c], rgba[c]);  // exact in binary16
  EXPECT_EQ(d, 2.0f);
}

TEST(AbufferCodec, RoundTripsDepthBitsAndColourCodes) {
  const float depths[] = {0.0f, 1.5e-30f, 3.25f, 12345.678f, std::numeric_limits<float>::infinity()};
  for (float d : depths) {
    const float rgba[4] = {0.25f, 0.5f, 0.125f, 0.75f};
    std::vector<std::uint8_t> out;
    ASSERT_TRUE(encode_abuffer_pixels(rgba, &d, 1, PixelEncoding::abuffer, out));
    float back[4], depth = 0;
    decode_abuffer_pixel(out.data(), PixelEncoding::abuffer, back, &depth);
    EXPECT_EQ(std::memcmp(&depth, &d, 4), 0) << d;
    for (int c = 0; c < 4; ++c) EXPECT_EQ(back[c], std::round(rgba[c] * 255) / 255);
  }
}

TEST(AbufferCodec, RefusesColourEncodings) {
  const float rgba[4] = {0, 0, 0, 0}, depth = 0;
  std::vector<std::uint8_t> out(3, 7);
  EXPECT_FALSE(encode_abuffer_pixels(rgba, &depth, 1, PixelEncoding::rgba8, out));
  EXPECT_FALSE(encode_abuffer_pixels(rgba, &depth, 1, PixelEncoding::rgba16f, out));
  EXPECT_EQ(out.size(), 3u);
  EXPECT_TRUE(is_fragment_encoding(PixelEncoding::abuffer16f));
  EXPECT_FALSE(is_fragment_encoding(PixelEncoding::rgba16f));
}

}  // namespace
}  // namespace helio::proto
