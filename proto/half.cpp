#include "proto/half.hpp"

#include <bit>

namespace helio::proto {

std::uint16_t float_to_half(float value) {
  const std::uint32_t x = std::bit_cast<std::uint32_t>(value);
  const auto sign = static_cast<std::uint16_t>((x >> 16) & 0x8000u);
  const std::uint32_t ax = x & 0x7fffffffu;

  if (ax >= 0x7f800000u) {  // infinity or NaN
    if (ax == 0x7f800000u) return sign | 0x7c00u;
    std::uint32_t payload = (ax >> 13) & 0x3ffu;
    if (payload == 0) payload = 0x200u;  // payload only in the low bits: keep it a NaN
    return static_cast<std::uint16_t>(sign | 0x7c00u | payload);
  }
  // 65520 is halfway between the largest half (65504) and 2^16; the tie goes to the even
  // neighbour, which is 2^16, so it and everything above overflows to infinity.
  if (ax >= 0x477ff000u) return sign | 0x7c00u;

  if (ax >= 0x38800000u) {  // result is a normal half (|value| >= 2^-14)
    // Rebias the exponent (127 -> 15), then drop 13 mantissa bits rounding to nearest even;
    // a carry out of the mantissa correctly bumps the exponent.
    std::uint32_t r = ax - (112u << 23);
    r += 0x0fffu + ((r >> 13) & 1u);
    return static_cast<std::uint16_t>(sign | (r >> 13));
  }

  // Half denormal or zero: the result counts units of 2^-24.
  const std::uint32_t exponent = ax >> 23;  // biased float exponent, <= 112 here
  const std::uint32_t shift = 126u - exponent;  // value / 2^-24 == mantissa >> shift
  if (shift > 24) return sign;  // below half of the smallest denormal (float denormals too)
  const std::uint32_t mantissa = (ax & 0x7fffffu) | 0x800000u;
  std::uint32_t q = mantissa >> shift;
  const std::uint32_t rest = mantissa & ((1u << shift) - 1u);
  const std::uint32_t halfway = 1u << (shift - 1);
  if (rest > halfway || (rest == halfway && (q & 1u))) ++q;  // may reach 0x400: smallest normal
  return static_cast<std::uint16_t>(sign | q);
}

float half_to_float(std::uint16_t bits) {
  const std::uint32_t sign = static_cast<std::uint32_t>(bits & 0x8000u) << 16;
  const std::uint32_t exponent = (bits >> 10) & 0x1fu;
  std::uint32_t mantissa = bits & 0x3ffu;

  if (exponent == 0x1fu)  // infinity or NaN, payload kept
    return std::bit_cast<float>(sign | 0x7f800000u | (mantissa << 13));
  if (exponent != 0)
    return std::bit_cast<float>(sign | ((exponent + 112u) << 23) | (mantissa << 13));
  if (mantissa == 0) return std::bit_cast<float>(sign);

  // Denormal half: normalise, since in float it is an ordinary normal number.
  std::uint32_t e = 113;  // biased float exponent of 2^-14
  while (!(mantissa & 0x400u)) {
    mantissa <<= 1;
    --e;
  }
  return std::bit_cast<float>(sign | (e << 23) | ((mantissa & 0x3ffu) << 13));
}

}  // namespace helio::proto
