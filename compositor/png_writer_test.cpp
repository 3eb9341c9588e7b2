#include "compositor/png_writer.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <zlib.h>

#include "compositor/png_reader.hpp"
#include "compositor/png_strips.hpp"
#include "tests/support/temp_dir.hpp"

namespace helio {
namespace {

// Deterministic test pattern with gradients, edges and noise, so every filter has work.
Rgb8Image pattern(int w, int h, unsigned seed = 1) {
  Rgb8Image img{w, h, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(w) * h)};
  unsigned s = seed;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      s = s * 1664525u + 1013904223u;
      std::uint8_t* p = img.pixels.data() + 3 * (static_cast<std::size_t>(y) * w + x);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>((x / 7 + y / 5) % 2 ? 200 : 30);
      p[2] = static_cast<std::uint8_t>(s >> 24);
    }
  return img;
}

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Chunk {
  std::string type;
  std::string data;
};

// Walks the chunk list by the PNG specification, independently of libpng.
std::vector<Chunk> chunks(const std::vector<std::uint8_t>& png) {
  std::vector<Chunk> out;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::size_t len = (std::size_t{png[at]} << 24) | (png[at + 1] << 16) | (png[at + 2] << 8) | png[at + 3];
    Chunk c;
    c.type.assign(reinterpret_cast<const char*>(&png[at + 4]), 4);
    if (at + 12 + len > png.size()) break;
    c.data.assign(reinterpret_cast<const char*>(&png[at + 8]), len);
    out.push_back(c);
    at += 12 + len;
  }
  return out;
}

// Like a rendered frame: a black surround, smooth colour gradients, a few sharp edges.
Rgb8Image frame_like(int w, int h) {
  Rgb8Image img{w, h, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(w) * h, 0)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int dx = x - w / 2, dy = y - h / 2;
      if (4 * (dx * dx + dy * dy) > w * w) continue;
      std::uint8_t* p = img.pixels.data() + 3 * (static_cast<std::size_t>(y) * w + x);
      p[0] = static_cast<std::uint8_t>(128 + dx);
      p[1] = static_cast<std::uint8_t>((x * 3 + y) / 4);
      p[2] = static_cast<std::uint8_t>(dy > 0 ? 220 : 40);
    }
  return img;
}

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// A decoder that shares nothing with libpng or the encoder: checks every chunk's CRC, inflates
// the IDAT data with zlib (which checks the stream's end and Adler-32) and undoes the row
// filters by the PNG specification.
struct Decoded {
  std::vector<std::uint8_t> pixels;  // RGB8; empty on failure
  int idat_chunks = 0;
  std::string error;
};

Decoded independent_decode(const std::vector<std::uint8_t>& png) {
  Decoded d;
  const auto fail = [&](std::string why) {
    d.pixels.clear();
    d.error = std::move(why);
    return d;
  };
  static const std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (png.size() < 8 || std::memcmp(png.data(), kSignature, 8) != 0) return fail("no PNG signature");
  std::vector<std::uint8_t> idat;
  std::uint32_t w = 0, h = 0;
  bool end = false;
  for (std::size_t at = 8; at < png.size() && !end;) {
    if (at + 12 > png.size()) return fail("truncated chunk");
    const std::uint32_t len = be32(&png[at]);
    if (at + 12 + len > png.size()) return fail("chunk runs past the end");
    const std::uint8_t* type = &png[at + 4];
    const std::uint8_t* data = type + 4;
    if (crc32(crc32(0, nullptr, 0), type, 4 + len) != be32(data + len))
      return fail("bad CRC on " + std::string(reinterpret_cast<const char*>(type), 4));
    const std::string t(reinterpret_cast<const char*>(type), 4);
    if (t == "IHDR") {
      w = be32(data);
      h = be32(data + 4);
      if (data[8] != 8 || data[9] != 2 || data[12] != 0) return fail("not 8-bit RGB non-interlaced");
    } else if (t == "IDAT") {
      idat.insert(idat.end(), data, data + len);
      ++d.idat_chunks;
    } else if (t == "IEND") {
      end = true;
    }
    at += 12 + len;
  }
  if (!end || w == 0 || h == 0) return fail("no IHDR or IEND");
  const std::size_t stride = 3 * static_cast<std::size_t>(w);
  std::vector<std::uint8_t> raw(h * (stride + 1) + 1);  // one spare byte: more data than rows is an error
  uLongf raw_len = static_cast<uLongf>(raw.size());
  if (const int r = uncompress(raw.data(), &raw_len, idat.data(), static_cast<uLong>(idat.size())); r != Z_OK)
    return fail(std::string("inflate: ") + zError(r));
  if (raw_len != h * (stride + 1)) return fail("wrong amount of row data");
  std::vector<std::uint8_t>& px = d.pixels;
  px.resize(h * stride);
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t f = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* out = &px[y * stride];
    const std::uint8_t* up = y ? out - stride : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= 3 ? out[i - 3] : 0, b = up ? up[i] : 0, c = up && i >= 3 ? up[i - 3] : 0;
      int pred = 0;
      if (f == 1) pred = a;
      else if (f == 2) pred = b;
      else if (f == 3) pred = (a + b) / 2;
      else if (f == 4) {
        const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
        pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
      } else if (f != 0) {
        return fail("filter type " + std::to_string(f));
      }
      out[i] = static_cast<std::uint8_t>(in[i] + pred);
    }
  }
  return d;
}

TEST(PngWriter, StripsDecodeBitExactlyWithLibpngAndAnIndependentDecoder) {
  const int w = 203, h = 150;
  const int strips = (h + png_strip_rows(h) - 1) / png_strip_rows(h);
  ASSERT_GT(strips, 2);  // the image really is cut
  const Rgb8Image noisy = pattern(w, h, 3), frame = frame_like(w, h);
  for (const Rgb8Image* image : {&frame, &noisy})
    for (int level : {-1, 0, 1, 9})
      for (PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::avg, PngFilter::paeth})
        for (PngStrategy s : {PngStrategy::library_default, PngStrategy::default_strategy, PngStrategy::filtered,
                              PngStrategy::rle, PngStrategy::huffman_only}) {
          if (image == &noisy && level != 1 && level != 9) continue;  // the frame covers the rest
          const Rgb8Image& img = *image;
          const int threads = 3;
          const std::string what = std::string("level ") + std::to_string(level) + " filter " + to_string(f) +
                                   " strategy " + to_string(s) + " threads " + std::to_string(threads);
          const PngEncodeResult enc = encode_png(img, {{"Cycle", "3"}}, PngOptions{level, f, s, threads});
          ASSERT_TRUE(enc.ok()) << enc.error << " (" << what << ")";
          const PngReadResult dec = decode_png(enc.bytes.data(), enc.bytes.size());
          ASSERT_TRUE(dec.ok()) << dec.error << " (" << what << ")";
          EXPECT_EQ(dec.image.pixels, img.pixels) << what;
          ASSERT_EQ(dec.image.text.size(), 1u);
          const Decoded mine = independent_decode(enc.bytes);
          EXPECT_EQ(mine.pixels, img.pixels) << mine.error << " (" << what << ")";
          EXPECT_EQ(mine.idat_chunks, strips) << what;  // one IDAT chunk per strip
        }
}

TEST(PngWriter, StripBytesDoNotDependOnTheThreadCount) {
  const Rgb8Image img = frame_like(300, 257);
  const PngEncodeResult two = encode_png(img, {}, PngOptions{6, PngFilter::paeth, PngStrategy::default_strategy, 2});
  ASSERT_TRUE(two.ok()) << two.error;
  for (int threads : {3, 4, 16, 64}) {
    const PngEncodeResult more =
        encode_png(img, {}, PngOptions{6, PngFilter::paeth, PngStrategy::default_strategy, threads});
    ASSERT_TRUE(more.ok()) << more.error;
    EXPECT_EQ(more.bytes, two.bytes) << threads << " threads";
  }
}

TEST(PngWriter, OneThreadOrAnAdaptiveFilterLetsLibpngWriteOneStream) {
  const Rgb8Image img = frame_like(200, 180);
  for (const PngOptions& o : {PngOptions{1, PngFilter::up, PngStrategy::rle, 1},
                              PngOptions{1, PngFilter::all, PngStrategy::rle, 4},
                              PngOptions{-1, PngFilter::library_default, PngStrategy::library_default, 4}}) {
    const PngEncodeResult enc = encode_png(img, {}, o);
    ASSERT_TRUE(enc.ok()) << enc.error;
    const Decoded mine = independent_decode(enc.bytes);
    EXPECT_EQ(mine.pixels, img.pixels) << mine.error;
    EXPECT_EQ(mine.idat_chunks, 1) << "filter " << to_string(o.filter) << ", " << o.threads << " thread(s)";
  }
}

TEST(PngWriter, StripsCostLittleSizeAgainstOneStream) {
  // Level 9 loses the most from a strip's fresh history; RLE (the default) loses nothing.
  // A frame with +-1 LSB of compositing noise inside the disc, so there is data to lose on.
  Rgb8Image img = frame_like(256, 256);
  unsigned seed = 5;
  for (std::uint8_t& v : img.pixels)
    if (v) {
      seed = seed * 1664525u + 1013904223u;
      v = static_cast<std::uint8_t>(v + (seed >> 31));
    }
  for (PngStrategy s : {PngStrategy::default_strategy, PngStrategy::rle}) {
    const auto one = encode_png(img, {}, PngOptions{9, PngFilter::up, s, 1});
    const auto cut = encode_png(img, {}, PngOptions{9, PngFilter::up, s, 4});
    ASSERT_TRUE(one.ok() && cut.ok());
    EXPECT_LT(static_cast<double>(cut.bytes.size()), 1.15 * static_cast<double>(one.bytes.size())) << to_string(s);
  }
}

TEST(PngWriter, StripsHandleImagesSmallerThanAStrip) {
  for (int w : {1, 2, 7})
    for (int h : {1, 2, 15, 16, 17, 33}) {
      const Rgb8Image img = pattern(w + 1, h, static_cast<unsigned>(w * 100 + h));
      const PngEncodeResult enc = encode_png(img, {}, PngOptions{1, PngFilter::paeth, PngStrategy::rle, 8});
      ASSERT_TRUE(enc.ok()) << enc.error;
      const Decoded mine = independent_decode(enc.bytes);
      EXPECT_EQ(mine.pixels, img.pixels) << mine.error << " " << w + 1 << "x" << h;
      const PngReadResult dec = decode_png(enc.bytes.data(), enc.bytes.size());
      ASSERT_TRUE(dec.ok()) << dec.error;
      EXPECT_EQ(dec.image.pixels, img.pixels);
    }
}

TEST(PngWriter, RoundTripsPixelsForEveryFilterAndStrategy) {
  const Rgb8Image img = pattern(97, 61);
  const PngFilter filters[] = {PngFilter::library_default, PngFilter::none, PngFilter::sub, PngFilter::up,
                               PngFilter::avg, PngFilter::paeth, PngFilter::all};
  const PngStrategy strategies[] = {PngStrategy::library_default, PngStrategy::default_strategy,
                                    PngStrategy::filtered, PngStrategy::rle, PngStrategy::huffman_only};
  for (int level : {-1, 0, 1, 6, 9})
    for (PngFilter f : filters)
      for (PngStrategy s : strategies) {
        const PngEncodeResult enc = encode_png(img, {}, PngOptions{level, f, s});
        ASSERT_TRUE(enc.ok()) << enc.error;
        const PngReadResult dec = decode_png(enc.bytes.data(), enc.bytes.size());
        ASSERT_TRUE(dec.ok()) << dec.error;
        EXPECT_EQ(dec.image.width, 97);
        EXPECT_EQ(dec.image.height, 61);
        EXPECT_EQ(dec.image.channels, 3);
        EXPECT_EQ(dec.image.pixels, img.pixels)
            << "level " << level << " filter " << to_string(f) << " strategy " << to_string(s);
      }
}

TEST(PngWriter, LevelZeroStoresAndHigherLevelsCompress) {
  Rgb8Image flat{128, 128, std::vector<std::uint8_t>(3 * 128 * 128, 17)};
  const auto stored = encode_png(flat, {}, PngOptions{0, PngFilter::none, PngStrategy::default_strategy});
  const auto packed = encode_png(flat, {}, PngOptions{9, PngFilter::none, PngStrategy::default_strategy});
  ASSERT_TRUE(stored.ok() && packed.ok());
  EXPECT_GT(stored.bytes.size(), 3u * 128 * 128);  // raw rows plus a filter byte each
  EXPECT_LT(packed.bytes.size(), 1000u);
}

TEST(PngWriter, WritesMetadataAsTextChunks) {
  const std::vector<PngText> meta = {{"Simulation time", "12.5"}, {"Cycle", "400"},
                                     {"Field", "N_1"},            {"Min", "0.1"},
                                     {"Max", "100"},              {"Log", "true"},
                                     {"Colormap", "viridis"},     {"Label", "θ / π"}};
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string path = dir.file("meta.png");
  const PngWriteResult w = write_png(path, pattern(16, 16), meta);
  ASSERT_TRUE(w.ok()) << w.error;

  const PngReadResult r = read_png(path);
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.image.text.size(), meta.size());
  for (std::size_t i = 0; i < meta.size(); ++i) {
    EXPECT_EQ(r.image.text[i].key, meta[i].key);
    EXPECT_EQ(r.image.text[i].value, meta[i].value);
  }
  // ASCII values are plain tEXt "key\0value"; the UTF-8 one needs iTXt.
  int text = 0, itxt = 0;
  for (const Chunk& c : chunks(slurp(path))) {
    if (c.type == "tEXt") {
      ++text;
      if (c.data.rfind("Cycle", 0) == 0) {
        EXPECT_EQ(c.data, std::string("Cycle") + '\0' + "400");
      }
    }
    if (c.type == "iTXt") {
      ++itxt;
      EXPECT_EQ(c.data.rfind("Label", 0), 0u);
    }
  }
  EXPECT_EQ(text, 7);
  EXPECT_EQ(itxt, 1);
}

TEST(PngWriter, MemoryEncodingEqualsTheFileWritten) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  const Rgb8Image img = pattern(40, 30);
  const PngOptions opt{};
  const auto enc = encode_png(img, {{"Cycle", "7"}}, opt);
  ASSERT_TRUE(enc.ok()) << enc.error;
  ASSERT_TRUE(write_png(dir.file("a.png"), img, {{"Cycle", "7"}}, opt).ok());
  EXPECT_EQ(slurp(dir.file("a.png")), enc.bytes);
  const auto c = chunks(enc.bytes);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front().type, "IHDR");
  EXPECT_EQ(c.back().type, "IEND");
}

TEST(PngWriter, FloatFramesAreRoundedNotTruncated) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  RgbImage f(2, 1);
  f.pixel(0, 0)[0] = 0.999f;               // 254.7 -> 255
  f.pixel(1, 0)[1] = 100.6f / 255.0f;      // -> 101
  f.pixel(1, 0)[2] = 100.4f / 255.0f;      // -> 100
  ASSERT_TRUE(write_png(dir.file("f.png"), f).ok());
  const auto r = read_png(dir.file("f.png"));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.image.pixel(0, 0)[0], 255);
  EXPECT_EQ(r.image.pixel(1, 0)[1], 101);
  EXPECT_EQ(r.image.pixel(1, 0)[2], 100);
}

TEST(PngWriter, RejectsBadInputWithAMessage) {
  Rgb8Image empty{0, 5, {}};
  auto r = encode_png(empty);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("0x5"), std::string::npos) << r.error;
  EXPECT_TRUE(r.bytes.empty());

  Rgb8Image short_buffer{4, 4, std::vector<std::uint8_t>(10)};
  r = encode_png(short_buffer);
  EXPECT_NE(r.error.find("needs 48"), std::string::npos) << r.error;

  r = encode_png(pattern(4, 4), {}, PngOptions{12, PngFilter::up, PngStrategy::rle});
  EXPECT_NE(r.error.find("zlib level 12"), std::string::npos) << r.error;
}

TEST(PngWriter, LibpngErrorsComeBackAsMessages) {
  // libpng itself rejects an empty keyword (png_error -> our handler -> longjmp).
  const auto r = encode_png(pattern(8, 8), {{"", "value"}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("keyword"), std::string::npos) << r.error;
  // The encoder stays usable afterwards.
  EXPECT_TRUE(encode_png(pattern(8, 8), {{"Key", "value"}}).ok());
}

TEST(PngWriter, ReportsAFullDiskThroughTheStream) {
  std::FILE* full = std::fopen("/dev/full", "wb");
  ASSERT_NE(full, nullptr);
  // Level 0 on noise: far more bytes than the stdio buffer, so writes reach the device.
  const std::string err = encode_png(full, pattern(256, 256, 7), {}, PngOptions{0, PngFilter::none, PngStrategy::default_strategy});
  std::fclose(full);
  EXPECT_NE(err.find(std::strerror(ENOSPC)), std::string::npos) << err;
}

}  // namespace
}  // namespace helio
