// The device encoder against the host one (tile_builder.cpp) on the values where rounding is
// hardest: every 8-bit half-way point and its float neighbours, values outside [0, 1], NaN
// and infinities, half denormals, half ties; the same tile, byte for byte, on both wires.
#include "sim_side/render/device_tile_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "sim_side/render/tile_builder.hpp"

namespace helio {
namespace {

OpenClRuntime& runtime() {
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  return *rt;
}

// A 67 x 41 footprint whose border (3 pixels) is exactly transparent and whose corners of the
// core are opaque, so the tight box is the core on either path; the core holds the values.
std::vector<float> footprint_values(std::uint32_t w, std::uint32_t h) {
  std::vector<float> v;
  for (int c = 0; c <= 255; ++c) {  // the half-way points and their neighbours
    const float m = (static_cast<float>(c) + 0.5f) / 255.0f;
    for (float x : {m, std::nextafter(m, 0.0f), std::nextafter(m, 2.0f)}) v.push_back(x);
  }
  const float specials[] = {0.0f, -0.0f, 1.0f, -1e-30f, -0.5f, 1.5f, 7.0f, 1e-8f, 6e-8f, 3e-5f, 6.1e-5f,
                            std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                            0.333333f, 0.999999f, 1.0f - 1.0f / 4096.0f};
  for (float s : specials) v.push_back(s);
  for (int e = -24; e <= 0; ++e)  // half ties: the midpoint between two halves at each exponent
    v.push_back(std::ldexp(1.0f + 1.0f / 2048.0f, e));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.05f, 1.05f);
  std::vector<float> out(4 * std::size_t{w} * h, 0.0f);
  std::size_t next = 0;
  for (std::uint32_t y = 3; y + 3 < h; ++y)
    for (std::uint32_t x = 3; x + 3 < w; ++x)
      for (int ch = 0; ch < 4; ++ch) out[4 * (std::size_t{y} * w + x) + ch] = next < v.size() ? v[next++] : u(rng);
  for (std::uint32_t y : {3u, h - 4})
    for (std::uint32_t x : {3u, w - 4})
      for (int ch = 0; ch < 4; ++ch) out[4 * (std::size_t{y} * w + x) + ch] = 0.5f;
  return out;
}

TEST(DeviceTileBuilder, EqualsTheHostEncoderByteForByte) {
  OpenClRuntime& rt = runtime();
  const proto::PixelBox fp{10, 20, 67, 41};
  const std::vector<float> rgba = footprint_values(fp.width, fp.height);
  cl::Buffer in(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, rgba.size() * sizeof(float),
                const_cast<float*>(rgba.data()));
  DeviceBuffer scratch;
  for (const proto::PixelEncoding e : {proto::PixelEncoding::rgba8, proto::PixelEncoding::rgba16f}) {
    const proto::Tile host = build_tile(rgba, fp, 200, 100, e);
    const proto::Tile dev = build_tile_on_device(rt, in, fp, 200, 100, e, scratch);
    EXPECT_EQ(dev.box, host.box) << proto::to_string(e);
    EXPECT_EQ(dev.canvas_width, host.canvas_width);
    EXPECT_EQ(dev.encoding, host.encoding);
    ASSERT_EQ(dev.pixels.size(), host.pixels.size()) << proto::to_string(e);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < dev.pixels.size(); ++i) differ += dev.pixels[i] != host.pixels[i];
    EXPECT_EQ(differ, 0u) << proto::to_string(e) << ": bytes differ";
  }
  // All transparent: a header-only tile, as build_tile gives.
  const std::vector<float> zero(4 * fp.area(), 0.0f);
  cl::Buffer none(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, zero.size() * sizeof(float),
                  const_cast<float*>(zero.data()));
  const proto::Tile empty = build_tile_on_device(rt, none, fp, 200, 100, proto::PixelEncoding::rgba8, scratch);
  EXPECT_TRUE(empty.box.empty());
  EXPECT_TRUE(empty.pixels.empty());
}

}  // namespace
}  // namespace helio
