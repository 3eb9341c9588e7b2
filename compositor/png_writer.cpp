#include "compositor/png_writer.hpp"

#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <new>

#include "io/atomic_file.hpp"
#include "compositor/png_strips.hpp"

namespace helio {
namespace {

// Where libpng's output goes and the first error it ran into. Plain data on purpose: the
// callbacks below may leave through longjmp, which skips C++ destructors.
struct Sink {
  std::FILE* file = nullptr;
  std::vector<std::uint8_t>* memory = nullptr;
  char message[256] = {};
};

void remember(Sink& sink, const char* what) {
  if (sink.message[0] == '\0') std::snprintf(sink.message, sizeof sink.message, "%s", what);
}

void on_error(png_structp png, png_const_charp message) {
  remember(*static_cast<Sink*>(png_get_error_ptr(png)), message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // warnings (e.g. truncated keys) are not failures

void on_write(png_structp png, png_bytep data, png_size_t size) {
  Sink& sink = *static_cast<Sink*>(png_get_io_ptr(png));
  bool failed = false;
  if (sink.file) {
    if (std::fwrite(data, 1, size, sink.file) != size) {
      const int err = errno;
      remember(sink, err ? std::strerror(err) : "short write");
      failed = true;
    }
  } else {
    try {
      sink.memory->insert(sink.memory->end(), data, data + size);
    } catch (const std::bad_alloc&) {
      failed = true;
    }
    if (failed) remember(sink, "out of memory");
  }
  // Raised only here, outside any catch block, so longjmp leaves no exception half handled.
  if (failed) png_error(png, "write failed");
}

void on_flush(png_structp png) {
  Sink& sink = *static_cast<Sink*>(png_get_io_ptr(png));
  if (sink.file && std::fflush(sink.file) != 0) {
    const int err = errno;
    remember(sink, std::strerror(err));
    png_error(png, "flush failed");
  }
}

int filter_flags(PngFilter f) {
  switch (f) {
    case PngFilter::none: return PNG_FILTER_NONE;
    case PngFilter::sub: return PNG_FILTER_SUB;
    case PngFilter::up: return PNG_FILTER_UP;
    case PngFilter::avg: return PNG_FILTER_AVG;
    case PngFilter::paeth: return PNG_FILTER_PAETH;
    case PngFilter::all: return PNG_ALL_FILTERS;
    case PngFilter::library_default: break;
  }
  return -1;
}

int zlib_strategy(PngStrategy s) {
  switch (s) {
    case PngStrategy::default_strategy: return Z_DEFAULT_STRATEGY;
    case PngStrategy::filtered: return Z_FILTERED;
    case PngStrategy::rle: return Z_RLE;
    case PngStrategy::huffman_only: return Z_HUFFMAN_ONLY;
    case PngStrategy::library_default: break;
  }
  return -1;
}

bool is_ascii(const std::string& s) {
  for (unsigned char c : s)
    if (c >= 0x80) return false;
  return true;
}

// Owns the libpng write state.
struct WriteState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  explicit WriteState(Sink& sink) {
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
    if (png) info = png_create_info_struct(png);
  }
  WriteState(const WriteState&) = delete;
  WriteState& operator=(const WriteState&) = delete;
  ~WriteState() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

// The PNG filter type of a fixed filter; -1 for the adaptive choices, which libpng makes.
int fixed_filter_type(PngFilter f) {
  switch (f) {
    case PngFilter::none: return 0;
    case PngFilter::sub: return 1;
    case PngFilter::up: return 2;
    case PngFilter::avg: return 3;
    case PngFilter::paeth: return 4;
    case PngFilter::all:
    case PngFilter::library_default: break;
  }
  return -1;
}

// Everything libpng needs, prepared by the caller so that the setjmp frame below holds no
// object with a destructor. `idat`: the compressed rows in parts (one IDAT chunk each), or
// null when libpng compresses the rows itself.
struct Job {
  const Rgb8Image* image;
  const PngOptions* options;
  png_text* text;
  int n_text;
  const std::vector<std::vector<std::uint8_t>>* idat;
};

// The only frame that libpng's longjmp returns into. Returns false after a libpng error.
bool run_libpng(png_structp png, png_infop info, const Job& job) {
  if (setjmp(png_jmpbuf(png))) return false;
  const Rgb8Image& image = *job.image;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (job.options->zlib_level >= 0) png_set_compression_level(png, job.options->zlib_level);
  if (const int f = filter_flags(job.options->filter); f >= 0) png_set_filter(png, PNG_FILTER_TYPE_BASE, f);
  if (const int s = zlib_strategy(job.options->strategy); s >= 0) png_set_compression_strategy(png, s);
  // Bigger IDAT chunks than libpng's 8 KiB: fewer chunk headers and CRC restarts.
  png_set_compression_buffer_size(png, 1 << 17);
  if (job.n_text > 0) png_set_text(png, info, job.text, job.n_text);
  png_write_info(png, info);
  if (job.idat) {
    // libpng frames the chunks (length, type, CRC); every text chunk went out before IDAT.
    for (const std::vector<std::uint8_t>& part : *job.idat)
      png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), part.data(), part.size());
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
    return true;
  }
  const std::size_t stride = 3 * static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.pixels.data() + y * stride));
  }
  png_write_end(png, info);
  return true;
}

std::string check_input(const Rgb8Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0) {
    return "image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           " is empty";
  }
  if (image.pixels.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    return "image holds " + std::to_string(image.pixels.size()) + " bytes, " +
           std::to_string(image.width) + "x" + std::to_string(image.height) + " RGB needs " +
           std::to_string(3 * static_cast<std::size_t>(image.width) * image.height);
  }
  if (options.zlib_level < -1 || options.zlib_level > 9) {
    return "zlib level " + std::to_string(options.zlib_level) + " outside -1..9";
  }
  return "";
}

std::string encode(Sink& sink, const Rgb8Image& image, const std::vector<PngText>& text,
                   const PngOptions& options) {
  if (std::string bad = check_input(image, options); !bad.empty()) return bad;
  std::vector<png_text> chunks(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    png_text& c = chunks[i];
    c = png_text{};
    c.key = const_cast<char*>(text[i].key.c_str());
    c.text = const_cast<char*>(text[i].value.c_str());
    if (is_ascii(text[i].value)) {
      c.compression = PNG_TEXT_COMPRESSION_NONE;
      c.text_length = text[i].value.size();
    } else {
      c.compression = PNG_ITXT_COMPRESSION_NONE;
      c.itxt_length = text[i].value.size();
    }
  }
  PngStrips strips;
  const int filter_type = fixed_filter_type(options.filter);
  if (options.threads >= 2 && filter_type >= 0) {
    int strategy = zlib_strategy(options.strategy);
    if (strategy < 0) strategy = filter_type == 0 ? Z_DEFAULT_STRATEGY : Z_FILTERED;  // libpng's own choice
    strips = deflate_png_strips(image, filter_type, options.zlib_level, strategy, options.threads);
    if (!strips.ok()) return "PNG encoding failed: " + strips.error;
  }
  WriteState state(sink);
  if (!state.png || !state.info) return "libpng could not allocate its state";
  png_set_write_fn(state.png, &sink, on_write, on_flush);
  const Job job{&image, &options, chunks.data(), static_cast<int>(chunks.size()),
                strips.parts.empty() ? nullptr : &strips.parts};
  if (!run_libpng(state.png, state.info, job)) {
    return std::string("PNG encoding failed: ") + (sink.message[0] ? sink.message : "libpng error");
  }
  return "";
}

}  // namespace

const char* to_string(PngFilter f) {
  switch (f) {
    case PngFilter::library_default: return "libpng-default";
    case PngFilter::none: return "none";
    case PngFilter::sub: return "sub";
    case PngFilter::up: return "up";
    case PngFilter::avg: return "avg";
    case PngFilter::paeth: return "paeth";
    case PngFilter::all: return "all";
  }
  return "?";
}

const char* to_string(PngStrategy s) {
  switch (s) {
    case PngStrategy::library_default: return "libpng-default";
    case PngStrategy::default_strategy: return "default";
    case PngStrategy::filtered: return "filtered";
    case PngStrategy::rle: return "rle";
    case PngStrategy::huffman_only: return "huffman";
  }
  return "?";
}

std::string encode_png(std::FILE* sink, const Rgb8Image& image, const std::vector<PngText>& text,
                       const PngOptions& options) {
  if (!sink) return "no output stream";
  Sink s;
  s.file = sink;
  if (std::string err = encode(s, image, text, options); !err.empty()) return err;
  // A short write can hide in the stdio buffer until here.
  if (std::fflush(sink) != 0) {
    const int err = errno;
    return std::string("PNG encoding failed: ") + std::strerror(err);
  }
  return "";
}

PngEncodeResult encode_png(const Rgb8Image& image, const std::vector<PngText>& text,
                           const PngOptions& options) {
  PngEncodeResult result;
  Sink s;
  s.memory = &result.bytes;
  result.error = encode(s, image, text, options);
  if (!result.ok()) result.bytes.clear();
  return result;
}

PngWriteResult write_png(const std::string& path, const Rgb8Image& image,
                         const std::vector<PngText>& text, const PngOptions& options) {
  return {write_file_atomically(path, [&](std::FILE* f) { return encode_png(f, image, text, options); })};
}

PngWriteResult write_png(const std::string& path, const RgbImage& image,
                         const std::vector<PngText>& text, const PngOptions& options) {
  return write_png(path, to_rgb8(image), text, options);
}

}  // namespace helio
