#include "compositor/png_reader.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace helio {
namespace {

// Plain data: the callbacks may leave through longjmp, which skips destructors.
struct Source {
  std::FILE* file = nullptr;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0, offset = 0;
  char message[256] = {};
};

void remember(Source& src, const char* what) {
  if (src.message[0] == '\0') std::snprintf(src.message, sizeof src.message, "%s", what);
}

void on_error(png_structp png, png_const_charp message) {
  remember(*static_cast<Source*>(png_get_error_ptr(png)), message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

void on_read(png_structp png, png_bytep out, png_size_t size) {
  Source& src = *static_cast<Source*>(png_get_io_ptr(png));
  if (src.file) {
    if (std::fread(out, 1, size, src.file) != size) {
      remember(src, std::ferror(src.file) ? std::strerror(errno) : "file ends early (truncated PNG)");
      png_error(png, "read failed");
    }
    return;
  }
  if (size > src.size - src.offset) {
    remember(src, "data ends early (truncated PNG)");
    png_error(png, "read failed");
  }
  std::memcpy(out, src.data + src.offset, size);
  src.offset += size;
}

struct ReadState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  explicit ReadState(Source& src) {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &src, on_error, on_warning);
    if (png) info = png_create_info_struct(png);
  }
  ReadState(const ReadState&) = delete;
  ReadState& operator=(const ReadState&) = delete;
  ~ReadState() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// The decoded header, then the rows; filled in two setjmp-guarded steps so that the pixel
// buffer can be sized (a C++ allocation) outside any frame that longjmp may skip.
struct Header {
  png_uint_32 width = 0, height = 0;
  int channels = 0;
};

bool read_header(png_structp png, png_infop info, Header& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_strip_16(png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  h.width = png_get_image_width(png, info);
  h.height = png_get_image_height(png, info);
  h.channels = png_get_channels(png, info);
  return true;
}

bool read_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

PngReadResult decode(Source& src) {
  PngReadResult result;
  ReadState state(src);
  if (!state.png || !state.info) {
    result.error = "libpng could not allocate its state";
    return result;
  }
  png_set_read_fn(state.png, &src, on_read);
  Header h;
  auto fail = [&](const char* what) {
    result.error = std::string(what) + ": " + (src.message[0] ? src.message : "libpng error");
    return result;
  };
  if (!read_header(state.png, state.info, h)) return fail("not a readable PNG");
  if (h.channels != 3 && h.channels != 4) {
    result.error = "unexpected channel count " + std::to_string(h.channels);
    return result;
  }
  DecodedPng& img = result.image;
  img.width = static_cast<int>(h.width);
  img.height = static_cast<int>(h.height);
  img.channels = h.channels;
  const std::size_t stride = static_cast<std::size_t>(h.channels) * h.width;
  img.pixels.resize(stride * h.height);
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = img.pixels.data() + y * stride;
  if (!read_rows(state.png, state.info, rows.data())) {
    result.image = DecodedPng{};
    return fail("PNG data is corrupt");
  }
  png_textp text = nullptr;
  const int n = png_get_text(state.png, state.info, &text, nullptr);
  for (int i = 0; i < n; ++i) {
    const std::size_t len = text[i].compression == PNG_ITXT_COMPRESSION_NONE ||
                                    text[i].compression == PNG_ITXT_COMPRESSION_zTXt
                                ? text[i].itxt_length
                                : text[i].text_length;
    img.text.push_back({text[i].key, std::string(text[i].text, len)});
  }
  return result;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

PngReadResult read_png(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    const int err = errno;
    PngReadResult r;
    r.error = "cannot open \"" + path + "\": " + std::strerror(err);
    return r;
  }
  Source src;
  src.file = file.get();
  PngReadResult r = decode(src);
  if (!r.ok()) r.error = "\"" + path + "\": " + r.error;
  return r;
}

PngReadResult decode_png(const std::uint8_t* data, std::size_t size) {
  Source src;
  src.data = data;
  src.size = size;
  return decode(src);
}

}  // namespace helio
