#include "compositor/png_reader.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

namespace helio {
namespace {

// Fixtures written with libpng's simplified API, independent of our writer.
std::vector<std::uint8_t> fixture(int w, int h, png_uint_32 format, const void* pixels,
                                  const void* colormap = nullptr, int colormap_entries = 0) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(w);
  image.height = static_cast<png_uint_32>(h);
  image.format = format;
  image.colormap_entries = static_cast<png_uint_32>(colormap_entries);
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels, 0, colormap)) return {};
  std::vector<std::uint8_t> out(size);
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, pixels, 0, colormap)) return {};
  out.resize(size);
  return out;
}

TEST(PngReader, KeepsAlphaAsAFourthChannel) {
  const std::vector<std::uint8_t> rgba = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 10, 20, 30, 40};
  const auto png = fixture(2, 2, PNG_FORMAT_RGBA, rgba.data());
  ASSERT_FALSE(png.empty());
  const PngReadResult r = decode_png(png.data(), png.size());
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.image.channels, 4);
  EXPECT_EQ(r.image.pixels, rgba);
}

TEST(PngReader, ExpandsGreyToRgb) {
  const std::vector<std::uint8_t> grey = {0, 77, 200};
  const auto png = fixture(3, 1, PNG_FORMAT_GRAY, grey.data());
  const PngReadResult r = decode_png(png.data(), png.size());
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.image.channels, 3);
  for (int x = 0; x < 3; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.image.pixel(x, 0)[c], grey[x]);
}

TEST(PngReader, ReducesSixteenBitsToTheHighByte) {
  const std::vector<std::uint16_t> grey = {0x1234, 0xFF00, 0x0080};
  const auto png = fixture(3, 1, PNG_FORMAT_LINEAR_Y, grey.data());
  const PngReadResult r = decode_png(png.data(), png.size());
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.image.pixel(0, 0)[0], 0x12);
  EXPECT_EQ(r.image.pixel(1, 0)[1], 0xFF);
  EXPECT_EQ(r.image.pixel(2, 0)[2], 0x00);
}

TEST(PngReader, ExpandsAPalette) {
  const std::uint8_t palette[] = {250, 10, 20, 5, 6, 7};
  const std::uint8_t index[] = {1, 0, 0, 1};
  const auto png = fixture(2, 2, PNG_FORMAT_RGB_COLORMAP, index, palette, 2);
  ASSERT_FALSE(png.empty());
  const PngReadResult r = decode_png(png.data(), png.size());
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.image.channels, 3);
  EXPECT_EQ(std::vector<std::uint8_t>(r.image.pixel(0, 0), r.image.pixel(0, 0) + 3),
            (std::vector<std::uint8_t>{5, 6, 7}));
  EXPECT_EQ(std::vector<std::uint8_t>(r.image.pixel(1, 0), r.image.pixel(1, 0) + 3),
            (std::vector<std::uint8_t>{250, 10, 20}));
}

TEST(PngReader, ReportsTruncatedAndForeignData) {
  Rgb8Image img{64, 64, std::vector<std::uint8_t>(3 * 64 * 64)};
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<std::uint8_t>(i * 7919 >> 3);
  const auto enc = encode_png(img);
  ASSERT_TRUE(enc.ok());
  const PngReadResult cut = decode_png(enc.bytes.data(), enc.bytes.size() / 2);
  EXPECT_FALSE(cut.ok());
  EXPECT_NE(cut.error.find("truncated"), std::string::npos) << cut.error;
  EXPECT_TRUE(cut.image.pixels.empty());
  // Without IEND the file is incomplete even though every pixel row is there.
  const PngReadResult no_end = decode_png(enc.bytes.data(), enc.bytes.size() - 12);
  EXPECT_FALSE(no_end.ok());

  const std::string text = "this is not a PNG file at all";
  const PngReadResult foreign = decode_png(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  EXPECT_FALSE(foreign.ok());
  EXPECT_NE(foreign.error.find("PNG"), std::string::npos) << foreign.error;
}

TEST(PngReader, NamesAMissingFile) {
  const PngReadResult r = read_png("/nonexistent/heliograph/frame.png");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("/nonexistent/heliograph/frame.png"), std::string::npos);
  EXPECT_NE(r.error.find(std::strerror(ENOENT)), std::string::npos) << r.error;
}

}  // namespace
}  // namespace helio
