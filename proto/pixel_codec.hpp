#pragma once
// Premultiplied float RGBA <-> the wire encodings rgba8 and rgba16f (see proto/tile.hpp).
//
// Quantizing: every channel is clamped to [0, 1] (NaN counts as 0) and rounded: rgba8 to
// the nearest of the codes k / 255 with halves going up, rgba16f to the nearest half with
// ties to even. Each colour channel is then capped at the quantized alpha.
// Why the cap: rounding is monotone, so it would keep c <= a if the input had it exactly, but
// float input has it only up to rounding error (c = a + 1e-8 after a few compositing or
// opacity-correction steps). When a lies just below a rounding boundary, that excess pushes
// c one code above a: a = 0.49999997 and c = 0.50000006 straddle 127.5 / 255 = 0.5 and give
// a = 127, c = 128. A premultiplied pixel with c > a stands for a straight colour above 1 and
// can push later "over" results past 1. For input that is valid up to float error, the cap
// moves c by at most that one code.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proto/tile.hpp"

namespace helio::proto {

// One pixel: `rgba` holds 4 floats; `out` receives 4 bytes (rgba8) or 8 bytes (rgba16f).
void quantize_rgba8(const float* rgba, std::uint8_t* out);
void quantize_rgba16f(const float* rgba, std::uint8_t* out);
void dequantize_rgba8(const std::uint8_t* in, float* rgba);
void dequantize_rgba16f(const std::uint8_t* in, float* rgba);

// `count` pixels (4 * count floats) in rgba8 or rgba16f; returns false, leaving `out`
// untouched, for any other encoding (abuffer carries depth and is written by the dome).
bool encode_pixels(const float* rgba, std::size_t count, PixelEncoding encoding,
                   std::vector<std::uint8_t>& out);
// The same into `out`, which holds count * bytes_per_pixel(encoding) bytes (a row of a larger
// payload, say); false, writing nothing, for other encodings.
bool encode_pixels(const float* rgba, std::size_t count, PixelEncoding encoding, std::uint8_t* out);

}  // namespace helio::proto
