#pragma once
// PNG encoding of finished frames (8-bit RGB, libpng): to a stream, to memory (live tap), and
// atomically to a file. Every failure comes back as a message; nothing here throws or aborts.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "compositor/image.hpp"

namespace helio {

// PNG row filters. `all` lets libpng pick per row (slowest); `library_default` leaves the
// choice to libpng, which for RGB is the same adaptive set as `all`.
enum class PngFilter { library_default, none, sub, up, avg, paeth, all };

// zlib strategies; `library_default` leaves libpng's choice (Z_FILTERED when rows are filtered).
enum class PngStrategy { library_default, default_strategy, filtered, rle, huffman_only };

// The default comes from bench/suite_png.sh (docs/PERFORMANCE.md, "PNG encoding"): on 1024^2
// crops of frames heliograph renders (a 2D heatmap with contours and axes, a volume render on
// black), level 1 + Paeth + Z_RLE was within 2x of libpng's smallest files on the heatmap and
// 1.1x on the volume, at several times libpng's default speed; `up` + RLE (the previous
// default, chosen on a made-up frame) was 7x larger on the heatmap. RLE only looks one pixel
// back, which suits Paeth residuals of smooth colour and flat backgrounds, and it makes the
// zlib level nearly irrelevant (kept at 1 so a change of strategy stays fast). Frames come at
// simulation cadence, so encode time matters more than the last 30% of disk.
//
// threads >= 2 deflates horizontal strips in parallel (png_strips.hpp) for the fixed filters
// (none .. paeth); the bytes are the same for any count >= 2. threads <= 1, and the adaptive
// filters (all, library_default) whatever the count, let libpng write the rows as one stream.
// The default of 4: strips run as fast as there are free cores (on this project's 2-core
// machine 2 threads encoded a 1024^2 heatmap frame up to 2x faster than one stream when the
// cores were free), and 4 covers a small node while the root's writer pool (2 workers by
// default) with two frames in flight asks for at most 8 threads; on 2 cores 4 threads
// measured within the noise of 2.
struct PngOptions {
  int zlib_level = 1;  // 0 (store) .. 9 (smallest); -1 = libpng's default (6)
  PngFilter filter = PngFilter::paeth;
  PngStrategy strategy = PngStrategy::rle;
  int threads = 4;     // see above; the calling thread is one of them
};

// One text chunk. Written as tEXt when the value is plain ASCII, as iTXt (UTF-8) otherwise,
// so labels like "θ" survive. Keys: 1 to 79 Latin-1 characters (PNG rule).
struct PngText {
  std::string key, value;
};

struct PngEncodeResult {
  std::vector<std::uint8_t> bytes;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

struct PngWriteResult {
  std::string error;  // empty on success; names the path and the reason otherwise
  bool ok() const { return error.empty(); }
};

const char* to_string(PngFilter f);
const char* to_string(PngStrategy s);

// Streams the PNG to `sink`; returns "" or why it failed (bad image, libpng error, short write).
std::string encode_png(std::FILE* sink, const Rgb8Image& image, const std::vector<PngText>& text,
                       const PngOptions& options = {});

PngEncodeResult encode_png(const Rgb8Image& image, const std::vector<PngText>& text = {},
                           const PngOptions& options = {});

// Writes `path` atomically (see atomic_file.hpp): a reader sees the old file or the new one.
PngWriteResult write_png(const std::string& path, const Rgb8Image& image,
                         const std::vector<PngText>& text = {}, const PngOptions& options = {});
PngWriteResult write_png(const std::string& path, const RgbImage& image,
                         const std::vector<PngText>& text = {}, const PngOptions& options = {});

}  // namespace helio
