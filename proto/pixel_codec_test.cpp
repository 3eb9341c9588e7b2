#include "proto/pixel_codec.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "proto/half.hpp"

namespace helio::proto {
namespace {

// Largest float below / smallest float above a double that floats cannot hold exactly.
float float_below(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? f : std::nextafter(f, -INFINITY);
}
float float_above(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? f : std::nextafter(f, INFINITY);
}

std::array<std::uint8_t, 4> q8(float r, float g, float b, float a) {
  const float in[4] = {r, g, b, a};
  std::array<std::uint8_t, 4> out{};
  quantize_rgba8(in, out.data());
  return out;
}

TEST(PixelCodec, Rgba8RoundsToNearestCodeNotTruncating) {
  // 0.5 * 255 = 127.5 exactly: rounding gives 128, truncation would give 127.
  EXPECT_EQ(q8(0.5f, 0, 0, 1)[0], 128);
  EXPECT_EQ(q8(1, 1, 1, 0.5f)[3], 128);
  // Around every half-way point (k + 0.5) / 255: the float just below rounds to k, the one
  // just above to k + 1.
  for (int k = 0; k < 255; ++k) {
    const double half = (k + 0.5) / 255.0;
    EXPECT_EQ(q8(float_below(half), 0, 0, 1)[0], k) << k;
    EXPECT_EQ(q8(float_above(half), 0, 0, 1)[0], k + 1) << k;
    EXPECT_EQ(q8(1, 1, 1, float_below(half))[3], k) << k;
    EXPECT_EQ(q8(1, 1, 1, float_above(half))[3], k + 1) << k;
  }
}

TEST(PixelCodec, Rgba8ClampsOutOfRangeAndNaN) {
  EXPECT_EQ(q8(-0.25f, 0, 0, 1)[0], 0);
  EXPECT_EQ(q8(0, 0, 0, 1.5f)[3], 255);
  EXPECT_EQ(q8(NAN, 0, 0, 1)[0], 0);
  EXPECT_EQ(q8(0, 0, 0, NAN)[3], 0);
  EXPECT_EQ(q8(1, 1, 1, NAN), (std::array<std::uint8_t, 4>{0, 0, 0, 0}));  // capped at a = 0
}

TEST(PixelCodec, Rgba8CapsColourAtAlpha) {
  // The case from the header: alone, the colour would round to 128 and the alpha to 127.
  const float a = 0.49999997f, c = 0.50000006f;
  ASSERT_EQ(q8(c, 0, 0, 1)[0], 128);
  ASSERT_EQ(q8(0, 0, 0, a)[3], 127);
  EXPECT_EQ(q8(c, c, c, a), (std::array<std::uint8_t, 4>{127, 127, 127, 127}));

  // Random pixels valid up to float error (c = a * s, some nudged a few ulps above a).
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::uniform_int_distribution<int> ulps(0, 4);
  for (int i = 0; i < 200000; ++i) {
    const float alpha = u(rng);
    float rgb[3];
    for (float& v : rgb) {
      v = i % 2 ? alpha * u(rng) : alpha;
      for (int n = ulps(rng); n > 0; --n) v = std::nextafter(v, 2.0f);
    }
    const auto q = q8(rgb[0], rgb[1], rgb[2], alpha);
    for (int ch = 0; ch < 3; ++ch) {
      ASSERT_LE(q[ch], q[3]) << rgb[ch] << " vs " << alpha;
      const int nearest = static_cast<int>(std::floor(static_cast<double>(rgb[ch]) * 255 + 0.5));
      ASSERT_LE(nearest - q[ch], 1);  // the cap costs at most one code
      ASSERT_GE(nearest - q[ch], 0);
    }
  }
}

TEST(PixelCodec, Rgba8DecodesToCodeOver255AndRoundTrips) {
  for (int k = 0; k < 256; ++k) {
    const std::uint8_t in[4] = {static_cast<std::uint8_t>(k), 0, 0, 255};
    float f[4];
    dequantize_rgba8(in, f);
    EXPECT_FLOAT_EQ(f[0], k / 255.0f);
    EXPECT_EQ(f[3], 1.0f);
    std::uint8_t back[4];
    quantize_rgba8(f, back);
    EXPECT_EQ(back[0], k);
  }
}

TEST(PixelCodec, Rgba16fIsLittleEndianHalvesCappedAtAlpha) {
  const float in[4] = {0.25f, 1.0f, -1.0f, 1.0f};
  std::uint8_t out[8];
  quantize_rgba16f(in, out);
  // 0.25 = 0x3400, 1 = 0x3c00, clamped -1 = 0: low byte first.
  const std::uint8_t expected[8] = {0x00, 0x34, 0x00, 0x3c, 0x00, 0x00, 0x00, 0x3c};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(out[i], expected[i]) << i;

  // Halves near 0.375 are 2^-12 apart. Alpha just below the midpoint 0.375 + 2^-13 rounds
  // down to 0.375, a colour just above it would round up: the cap keeps it at alpha.
  const double mid = 0.375 + std::ldexp(1.0, -13);
  const float a = float_below(mid), c = float_above(mid);
  ASSERT_GT(float_to_half(c), float_to_half(a));
  const float px[4] = {c, a, 0.1f, a};
  quantize_rgba16f(px, out);
  float back[4];
  dequantize_rgba16f(out, back);
  EXPECT_EQ(back[3], 0.375f);
  EXPECT_EQ(back[0], 0.375f);
  EXPECT_EQ(back[1], 0.375f);
  EXPECT_EQ(back[2], half_to_float(float_to_half(0.1f)));  // below alpha: untouched
}

TEST(PixelCodec, Rgba16fRoundTripsWithinHalfPrecision) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 100000; ++i) {
    const float a = u(rng);
    const float px[4] = {a * u(rng), a * u(rng), a * u(rng), a};
    std::uint8_t enc[8];
    float back[4];
    quantize_rgba16f(px, enc);
    dequantize_rgba16f(enc, back);
    for (int ch = 0; ch < 4; ++ch) {
      // Half has 11 significant bits: relative error <= 2^-11, absolute 2^-25 for denormals.
      ASSERT_LE(std::fabs(back[ch] - px[ch]), std::ldexp(px[ch], -11) + std::ldexp(1.0f, -25));
      ASSERT_LE(back[ch], back[3]);
    }
  }
}

TEST(PixelCodec, EncodePixelsFillsWholeBufferOrRefuses) {
  const float px[8] = {0.1f, 0.2f, 0.3f, 0.4f, 0, 0, 0, 1};
  std::vector<std::uint8_t> out;
  ASSERT_TRUE(encode_pixels(px, 2, PixelEncoding::rgba8, out));
  EXPECT_EQ(out, (std::vector<std::uint8_t>{26, 51, 77, 102, 0, 0, 0, 255}));
  ASSERT_TRUE(encode_pixels(px, 2, PixelEncoding::rgba16f, out));
  EXPECT_EQ(out.size(), 16u);
  out.assign(3, 9);
  EXPECT_FALSE(encode_pixels(px, 2, PixelEncoding::abuffer, out));
  EXPECT_EQ(out.size(), 3u);
}

// Into the middle of a larger buffer (one row of a payload): the same bytes as the vector
// form, and nothing outside the span written; other encodings write nothing.
TEST(PixelCodec, EncodePixelsIntoASpanWritesOnlyThatSpan) {
  const float px[8] = {0.1f, 0.2f, 0.3f, 0.4f, 0.05f, 0.0f, 0.5f, 0.5f};
  for (PixelEncoding e : {PixelEncoding::rgba8, PixelEncoding::rgba16f}) {
    std::vector<std::uint8_t> whole;
    ASSERT_TRUE(encode_pixels(px, 2, e, whole));
    std::vector<std::uint8_t> buf(whole.size() + 6, 0xAB);
    ASSERT_TRUE(encode_pixels(px, 2, e, buf.data() + 3));
    EXPECT_EQ(std::vector<std::uint8_t>(buf.begin() + 3, buf.end() - 3), whole);
    for (int i : {0, 1, 2}) {
      EXPECT_EQ(buf[i], 0xAB);
      EXPECT_EQ(buf[buf.size() - 1 - i], 0xAB);
    }
  }
  std::vector<std::uint8_t> buf(16, 0xAB);
  EXPECT_FALSE(encode_pixels(px, 2, PixelEncoding::abuffer16f, buf.data()));
  EXPECT_EQ(buf, std::vector<std::uint8_t>(16, 0xAB));
}

}  // namespace
}  // namespace helio::proto
