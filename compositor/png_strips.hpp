#pragma once
// The IDAT payload of an 8-bit RGB PNG (filtered rows in one zlib stream), deflated in
// horizontal strips on several threads, the way pigz splits a file: each strip is a raw
// deflate stream of its own that ends on a byte boundary (Z_SYNC_FLUSH; the last one with
// the final block), so the strips laid end to end, behind a zlib header and followed by the
// Adler-32 of all the rows (adler32_combine of the strips' own), form one valid zlib stream.
// The strips are cut by image size only, so the bytes do not depend on the thread count.
// A strip starts without the previous strip's 32 KiB of history: a little larger at high
// levels, no change at all with Z_RLE, which looks one pixel back.
#include <cstdint>
#include <string>
#include <vector>

#include "compositor/image.hpp"

namespace helio {

struct PngStrips {
  // In order; concatenated, they are the zlib stream (parts.front() begins with the header,
  // parts.back() ends with the checksum). One part per strip, so each can be an IDAT chunk.
  std::vector<std::vector<std::uint8_t>> parts;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// Rows per strip for an image of `height` rows: at most 32 strips of at least 16 rows.
int png_strip_rows(int height);

// `row_filter`: the PNG filter type written on every row (0 none, 1 sub, 2 up, 3 average,
// 4 Paeth). `level` -1..9 and `strategy` are zlib's. `threads` >= 1, the caller's included.
// Failures (zlib, memory, bad arguments) come back in `error`; nothing throws.
PngStrips deflate_png_strips(const Rgb8Image& image, int row_filter, int level, int strategy, int threads);

}  // namespace helio
