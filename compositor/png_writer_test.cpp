#include "compositor/png_writer.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "compositor/png_reader.hpp"
#include "compositor/temp_dir_for_tests.hpp"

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
