#pragma once
// The fragment encodings of the dome (proto/tile.hpp): one fragment per pixel, its
// premultiplied colour quantized exactly as rgba8 (abuffer, 4 bytes) or rgba16f (abuffer16f,
// 8 bytes) by proto/pixel_codec.hpp, then its entry depth (distance from the eye along the
// pixel's ray) as a little-endian IEEE binary32: 8 or 12 bytes per pixel.
// A fragment whose colour and alpha are all 0 is empty: it adds nothing, and its depth is not
// meaningful (the dome writes +infinity there).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proto/tile.hpp"

namespace helio::proto {

bool is_fragment_encoding(PixelEncoding encoding);  // abuffer or abuffer16f

// `count` fragments (4 floats of rgba and one depth each) in `encoding`; returns false,
// leaving `out` untouched, for an encoding that is not a fragment encoding.
bool encode_abuffer_pixels(const float* rgba, const float* depth, std::size_t count, PixelEncoding encoding,
                           std::vector<std::uint8_t>& out);

// One fragment back (`in` points at bytes_per_pixel(encoding) bytes of a fragment encoding).
void decode_abuffer_pixel(const std::uint8_t* in, PixelEncoding encoding, float* rgba, float* depth);

}  // namespace helio::proto
