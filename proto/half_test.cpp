#include "proto/half.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace helio::proto {
namespace {

// The value a half bit pattern stands for, straight from the IEEE 754 definition (not from
// the code under test): (-1)^s * 2^(e-15) * (1 + m/1024), denormals 2^-14 * m/1024.
double half_value(std::uint16_t h) {
  const int sign = h >> 15, e = (h >> 10) & 0x1f, m = h & 0x3ff;
  const double mag = e == 0 ? std::ldexp(m, -24) : std::ldexp(1024 + m, e - 25);
  return sign ? -mag : mag;
}

// Round to nearest, ties to even, by locating |f| among the finite halves. The midpoint of
// two neighbouring halves has 12 significant bits, so it and f compare exactly in double.
std::uint16_t reference_half(float f) {
  static const std::vector<double> table = [] {
    std::vector<double> t;
    for (std::uint32_t h = 0; h <= 0x7bff; ++h) t.push_back(half_value(static_cast<std::uint16_t>(h)));
    t.push_back(65536.0);  // where 0x7c00 would sit if the exponent range went on
    return t;
  }();
  const std::uint16_t sign = std::signbit(f) ? 0x8000 : 0;
  const double a = std::fabs(static_cast<double>(f));
  if (a >= 65520.0) return sign | 0x7c00;
  const auto it = std::upper_bound(table.begin(), table.end(), a);
  const std::uint16_t lo = static_cast<std::uint16_t>((it - table.begin()) - 1);
  if (table[lo] == a) return sign | lo;
  const double mid = (table[lo] + table[lo + 1]) / 2;
  std::uint16_t pick = a < mid ? lo : a > mid ? lo + 1 : (lo % 2 == 0 ? lo : lo + 1);
  return sign | pick;
}

float bits_to_float(std::uint32_t b) { return std::bit_cast<float>(b); }

TEST(Half, EveryHalfDecodesToItsValueAndRoundTrips) {
  for (std::uint32_t i = 0; i < 65536; ++i) {
    const auto h = static_cast<std::uint16_t>(i);
    const float f = half_to_float(h);
    const bool nan = ((h >> 10) & 0x1f) == 0x1f && (h & 0x3ff);
    const bool inf = ((h >> 10) & 0x1f) == 0x1f && !(h & 0x3ff);
    if (nan) {
      EXPECT_TRUE(std::isnan(f)) << std::hex << h;
    } else if (inf) {
      EXPECT_TRUE(std::isinf(f)) << std::hex << h;
      EXPECT_EQ(std::signbit(f), (h >> 15) != 0);
    } else {
      EXPECT_EQ(static_cast<double>(f), half_value(h)) << std::hex << h;
      EXPECT_EQ(std::signbit(f), (h >> 15) != 0) << std::hex << h;  // -0 stays -0
    }
    EXPECT_EQ(float_to_half(f), h) << std::hex << h;  // NaN payloads included
  }
}

TEST(Half, RoundsTiesToEven) {
  // 1 + 2^-11 lies halfway between 1 (mantissa 0, even) and 1 + 2^-10 (odd): goes down.
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(1.0f, -11)), 0x3c00);
  // 1 + 3 * 2^-11 lies halfway between mantissas 1 (odd) and 2 (even): goes up.
  EXPECT_EQ(float_to_half(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3c02);
  // Just above a tie always goes up, just below always down.
  EXPECT_EQ(float_to_half(std::nextafter(1.0f + std::ldexp(1.0f, -11), 2.0f)), 0x3c01);
  EXPECT_EQ(float_to_half(std::nextafter(1.0f + 3 * std::ldexp(1.0f, -11), 0.0f)), 0x3c01);
  // Carry from the mantissa into the exponent: 2 - 2^-11 is halfway between 0x3bff (odd)
  // and 2.0 (0x4000).
  EXPECT_EQ(float_to_half(2.0f - std::ldexp(1.0f, -11)), 0x4000);
  // Denormal ties: 2^-25 between 0 and 2^-24 (odd) goes to 0; 3 * 2^-25 goes to 2 * 2^-24.
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -25)), 0x0000);
  EXPECT_EQ(float_to_half(-std::ldexp(1.0f, -25)), 0x8000);
  EXPECT_EQ(float_to_half(std::nextafter(std::ldexp(1.0f, -25), 1.0f)), 0x0001);
  EXPECT_EQ(float_to_half(3 * std::ldexp(1.0f, -25)), 0x0002);
  // Largest denormal + half a unit ties to the smallest normal (0x03ff is odd).
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -14) - std::ldexp(1.0f, -25)), 0x0400);
  // Overflow: 65504 is the largest half; 65520 is the tie with 2^16 and becomes infinity.
  EXPECT_EQ(float_to_half(65504.0f), 0x7bff);
  EXPECT_EQ(float_to_half(std::nextafter(65520.0f, 0.0f)), 0x7bff);
  EXPECT_EQ(float_to_half(65520.0f), 0x7c00);
  EXPECT_EQ(float_to_half(-65520.0f), 0xfc00);
  EXPECT_EQ(float_to_half(1e30f), 0x7c00);
}

TEST(Half, SpecialValues) {
  EXPECT_EQ(float_to_half(0.0f), 0x0000);
  EXPECT_EQ(float_to_half(-0.0f), 0x8000);
  EXPECT_EQ(float_to_half(INFINITY), 0x7c00);
  EXPECT_EQ(float_to_half(-INFINITY), 0xfc00);
  EXPECT_EQ(float_to_half(1e-30f), 0x0000);
  EXPECT_EQ(float_to_half(bits_to_float(0x00000001u)), 0x0000);  // float denormal
  EXPECT_EQ(float_to_half(bits_to_float(0x80000001u)), 0x8000);
  // NaN stays NaN even when its payload sits only in bits that halves do not have.
  for (std::uint32_t nan_bits : {0x7fc00000u, 0x7f800001u, 0xff800fffu, 0x7fffffffu}) {
    const std::uint16_t h = float_to_half(bits_to_float(nan_bits));
    EXPECT_EQ(h & 0x7c00, 0x7c00) << std::hex << nan_bits;
    EXPECT_NE(h & 0x3ff, 0) << std::hex << nan_bits;
    EXPECT_EQ((h >> 15) != 0, (nan_bits >> 31) != 0);
  }
}

TEST(Half, EveryMidpointAndItsNeighboursRoundLikeTheReference) {
  // All 2 * 31744 ties between neighbouring finite halves (and up to infinity), each with the
  // floats on either side: the exhaustive set of cases where rounding direction matters.
  for (std::uint32_t h = 0; h <= 0x7bff; ++h) {
    const double mid = (half_value(static_cast<std::uint16_t>(h)) +
                        (h == 0x7bff ? 65536.0 : half_value(static_cast<std::uint16_t>(h + 1)))) / 2;
    const float m = static_cast<float>(mid);
    ASSERT_EQ(static_cast<double>(m), mid);  // midpoints are floats
    for (float f : {m, std::nextafter(m, 0.0f), std::nextafter(m, INFINITY)}) {
      EXPECT_EQ(float_to_half(f), reference_half(f)) << f;
      EXPECT_EQ(float_to_half(-f), reference_half(-f)) << -f;
    }
  }
}

TEST(Half, RandomFloatsRoundLikeTheReference) {
  std::mt19937 rng(7);
  // Exponents from 2^-27 to 2^17 cover zero-rounding, denormals, normals and overflow.
  std::uniform_int_distribution<std::uint32_t> exponent(100, 144), mantissa(0, 0x7fffff), sign(0, 1);
  for (int i = 0; i < 400000; ++i) {
    const float f = bits_to_float((sign(rng) << 31) | (exponent(rng) << 23) | mantissa(rng));
    ASSERT_EQ(float_to_half(f), reference_half(f)) << f;
  }
}

}  // namespace
}  // namespace helio::proto
