#pragma once
// IEEE 754 binary16 ("half") <-> binary32 conversion, done on the bit patterns so the result
// does not depend on compiler support for a half type. Used by the rgba16f wire encoding.
#include <cstdint>

namespace helio::proto {

// Correctly rounded (round to nearest, ties to even). Values at or above 65520 in magnitude
// become infinity, tiny values become half denormals or signed zero, NaN stays NaN (the top
// payload bits are kept, and the result is never mistaken for infinity).
std::uint16_t float_to_half(float value);

// Exact: every half is representable as a float (denormals included).
float half_to_float(std::uint16_t bits);

}  // namespace helio::proto
