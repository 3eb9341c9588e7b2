#include "compositor/png_strips.hpp"

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <thread>

namespace helio {
namespace {

constexpr std::size_t kBpp = 3;  // bytes per pixel, RGB8

// Writes the filter byte and the filtered row (n bytes) to out; prior is the row above (a row
// of zeros above the first, as the PNG rules have it). The first pixel has no left neighbour
// (zeros too); the loops after it read only the input, so the compiler vectorizes them.
void filter_row(int type, const std::uint8_t* row, const std::uint8_t* prior, std::size_t n, std::uint8_t* out) {
  *out++ = static_cast<std::uint8_t>(type);
  const std::size_t first = std::min(kBpp, n);
  switch (type) {
    case 1:
      for (std::size_t i = 0; i < first; ++i) out[i] = row[i];
      for (std::size_t i = first; i < n; ++i) out[i] = static_cast<std::uint8_t>(row[i] - row[i - kBpp]);
      return;
    case 2:
      for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint8_t>(row[i] - prior[i]);
      return;
    case 3:
      for (std::size_t i = 0; i < first; ++i) out[i] = static_cast<std::uint8_t>(row[i] - (prior[i] >> 1));
      for (std::size_t i = first; i < n; ++i)
        out[i] = static_cast<std::uint8_t>(row[i] - ((row[i - kBpp] + prior[i]) >> 1));
      return;
    case 4:
      // Paeth with a = 0 and c = 0 on the first pixel predicts b, the byte above.
      for (std::size_t i = 0; i < first; ++i) out[i] = static_cast<std::uint8_t>(row[i] - prior[i]);
      for (std::size_t i = first; i < n; ++i) {
        // Whichever of left a, up b, upper-left c is closest to a + b - c; ties go a, b, c.
        const int a = row[i - kBpp], b = prior[i], c = prior[i - kBpp];
        const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
        const int pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
        out[i] = static_cast<std::uint8_t>(row[i] - pred);
      }
      return;
    default:
      std::memcpy(out, row, n);
      return;
  }
}

// One raw deflate stream per thread, reset between its strips.
struct Deflater {
  z_stream z{};
  int status = Z_OK;
  Deflater(int level, int strategy) { status = deflateInit2(&z, level, Z_DEFLATED, -15, 8, strategy); }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  ~Deflater() {
    if (status == Z_OK) deflateEnd(&z);
  }
};

std::string zlib_error(const char* what, int code, const z_stream& z) {
  return std::string("zlib ") + what + " failed: " + (z.msg ? z.msg : zError(code));
}

// Deflates `in` into `out` after `prefix` bytes already there; the last strip finishes the
// stream, the others end byte-aligned on an empty stored block (sync flush).
std::string deflate_into(Deflater& d, const std::uint8_t* in, std::size_t n, bool last, std::vector<std::uint8_t>& out) {
  z_stream& z = d.z;
  if (const int r = deflateReset(&z); r != Z_OK) return zlib_error("reset", r, z);
  const std::size_t prefix = out.size();
  out.resize(prefix + deflateBound(&z, static_cast<uLong>(n)) + 16);
  z.next_in = const_cast<Bytef*>(in);
  z.avail_in = static_cast<uInt>(n);
  const int flush = last ? Z_FINISH : Z_SYNC_FLUSH;
  for (;;) {
    const std::size_t used = prefix + z.total_out;
    z.next_out = out.data() + used;
    z.avail_out = static_cast<uInt>(out.size() - used);
    const int r = deflate(&z, flush);
    if (r == Z_STREAM_ERROR) return zlib_error("deflate", r, z);
    const bool done = last ? r == Z_STREAM_END : (z.avail_in == 0 && z.avail_out > 0);
    if (done) break;
    if (z.avail_out == 0) out.resize(out.size() + out.size() / 2 + 64);  // rare: incompressible input
  }
  out.resize(prefix + z.total_out);
  return "";
}

void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

// The two zlib header bytes: deflate with a 32 KiB window, the level hint zlib itself writes,
// and the check bits that make the pair a multiple of 31.
void put_zlib_header(std::vector<std::uint8_t>& out, int level, int strategy) {
  int hint = 2;
  if (strategy >= Z_HUFFMAN_ONLY || (level >= 0 && level < 2)) hint = 0;
  else if (level >= 0 && level < 6) hint = 1;
  else if (level > 6) hint = 3;
  unsigned header = (0x78u << 8) | (static_cast<unsigned>(hint) << 6);
  header += 31 - header % 31;
  out.push_back(static_cast<std::uint8_t>(header >> 8));
  out.push_back(static_cast<std::uint8_t>(header & 0xff));
}

}  // namespace

int png_strip_rows(int height) {
  constexpr int kMaxStrips = 32, kMinRows = 16;
  return std::max(kMinRows, (height + kMaxStrips - 1) / kMaxStrips);
}

PngStrips deflate_png_strips(const Rgb8Image& image, int row_filter, int level, int strategy, int threads) {
  PngStrips out;
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != kBpp * static_cast<std::size_t>(image.width) * image.height) {
    out.error = "image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                " does not match its " + std::to_string(image.pixels.size()) + " bytes";
    return out;
  }
  if (row_filter < 0 || row_filter > 4) {
    out.error = "PNG row filter " + std::to_string(row_filter) + " outside 0..4";
    return out;
  }
  const std::size_t stride = kBpp * static_cast<std::size_t>(image.width);
  const int rows = png_strip_rows(image.height);
  const int n_strips = (image.height + rows - 1) / rows;
  std::vector<std::string> errors(static_cast<std::size_t>(n_strips));
  std::vector<uLong> adler(static_cast<std::size_t>(n_strips), 1);
  std::vector<std::size_t> raw_bytes(static_cast<std::size_t>(n_strips), 0);
  std::vector<std::uint8_t> zero_row;  // the row above the first
  try {
    out.parts.resize(static_cast<std::size_t>(n_strips));
    zero_row.assign(stride, 0);
  } catch (const std::bad_alloc&) {
    out.error = "out of memory";
    return out;
  }
  std::atomic<int> next{0};
  // Each thread takes the next strip until none is left; every strip writes only its own slots.
  const auto work = [&] {
    int s = -1;
    try {
      Deflater d(level, strategy);
      std::vector<std::uint8_t> filtered;
      while ((s = next.fetch_add(1)) < n_strips) {
        const std::size_t i = static_cast<std::size_t>(s);
        if (d.status != Z_OK) {
          errors[i] = zlib_error("init", d.status, d.z);
          continue;
        }
        const int y0 = s * rows, y1 = std::min(image.height, y0 + rows);
        filtered.resize(static_cast<std::size_t>(y1 - y0) * (stride + 1));
        for (int y = y0; y < y1; ++y) {
          const std::uint8_t* row = image.pixels.data() + static_cast<std::size_t>(y) * stride;
          filter_row(row_filter, row, y > 0 ? row - stride : zero_row.data(), stride,
                     filtered.data() + static_cast<std::size_t>(y - y0) * (stride + 1));
        }
        raw_bytes[i] = filtered.size();
        adler[i] = adler32(1, filtered.data(), static_cast<uInt>(filtered.size()));
        std::vector<std::uint8_t>& part = out.parts[i];
        if (s == 0) put_zlib_header(part, level, strategy);
        errors[i] = deflate_into(d, filtered.data(), filtered.size(), s == n_strips - 1, part);
      }
    } catch (const std::bad_alloc&) {
      // Only the loop body allocates, so s is the strip this thread was working on.
      errors[static_cast<std::size_t>(s)] = "out of memory";
      next.store(n_strips);
    }
  };
  std::vector<std::thread> helpers;
  const int n_threads = std::clamp(threads, 1, n_strips);
  for (int t = 1; t < n_threads; ++t) {
    try {
      helpers.emplace_back(work);
    } catch (const std::exception&) {  // std::system_error, or std::bad_alloc from the vector
      break;  // no more threads: the ones running (and this one) do all the strips
    }
  }
  work();
  for (std::thread& t : helpers) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) {
      out.error = e;
      out.parts.clear();
      return out;
    }
  uLong total = adler[0];
  for (std::size_t i = 1; i < adler.size(); ++i)
    total = adler32_combine(total, adler[i], static_cast<z_off_t>(raw_bytes[i]));
  put_be32(out.parts.back(), static_cast<std::uint32_t>(total));
  return out;
}

}  // namespace helio
