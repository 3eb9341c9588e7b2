#include "compositor/tree_reduce.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helio {
namespace {

TreePart sample_part() {
  TreePart p;
  p.tile = transparent_tile({3, 2, 4, 5});
  for (std::size_t i = 0; i < p.tile.rgba.size(); i += 4) {
    const float a = 0.05f + 0.9f * static_cast<float>(i) / static_cast<float>(p.tile.rgba.size());
    p.tile.rgba[i + 3] = a;
    p.tile.rgba[i + 0] = a * 0.25f;
    p.tile.rgba[i + 1] = a * 0.5f;
    p.tile.rgba[i + 2] = a / 3.0f;
  }
  p.sim_ranks = {0, 4, 9};
  p.bytes = 12345;
  return p;
}

TEST(TreeReduce, Float32PackingIsExact) {
  const TreePart p = sample_part();
  const std::vector<std::uint8_t> bytes = pack_part(p, TreeEncoding::float32);
  EXPECT_EQ(bytes.size(), 32u + 3 * 4 + 20 * 16) << "header, ranks, 16 bytes per pixel";
  TreePart back;
  ASSERT_EQ(unpack_part(bytes.data(), bytes.size(), back), "");
  EXPECT_EQ(back.tile.box, p.tile.box);
  EXPECT_EQ(back.tile.rgba, p.tile.rgba);
  EXPECT_EQ(back.sim_ranks, p.sim_ranks);
  EXPECT_EQ(back.bytes, p.bytes);
}

// binary16 has an 11-bit significand: each value within half a unit in the last place,
// i.e. a relative error of at most 2^-11, far below one 8-bit step (1/255).
TEST(TreeReduce, HalfPackingHalvesPixelBytesWithinHalfPrecision) {
  const TreePart p = sample_part();
  const std::vector<std::uint8_t> bytes = pack_part(p, TreeEncoding::half);
  EXPECT_EQ(bytes.size(), 32u + 3 * 4 + 20 * 8);
  TreePart back;
  ASSERT_EQ(unpack_part(bytes.data(), bytes.size(), back), "");
  ASSERT_EQ(back.tile.rgba.size(), p.tile.rgba.size());
  for (std::size_t i = 0; i < p.tile.rgba.size(); ++i)
    EXPECT_LE(std::fabs(back.tile.rgba[i] - p.tile.rgba[i]), std::ldexp(p.tile.rgba[i], -11) + 1e-7f) << i;
}

TEST(TreeReduce, EmptyPartCarriesOnlyBookkeeping) {
  TreePart p;
  p.sim_ranks = {2};
  p.bytes = 7;
  const std::vector<std::uint8_t> bytes = pack_part(p, TreeEncoding::float32);
  EXPECT_EQ(bytes.size(), 32u + 4);
  TreePart back;
  ASSERT_EQ(unpack_part(bytes.data(), bytes.size(), back), "");
  EXPECT_TRUE(back.tile.empty());
  EXPECT_EQ(back.sim_ranks, std::vector<std::uint32_t>{2});
}

TEST(TreeReduce, TruncatedOrInconsistentBytesAreRefused) {
  std::vector<std::uint8_t> bytes = pack_part(sample_part(), TreeEncoding::float32);
  TreePart back;
  EXPECT_NE(unpack_part(bytes.data(), 10, back), "");
  EXPECT_NE(unpack_part(bytes.data(), bytes.size() - 1, back), "");
  bytes[16] = 7;  // encoding field
  EXPECT_NE(unpack_part(bytes.data(), bytes.size(), back).find("encoding"), std::string::npos);
}

// combine: pixels by "over" with the front part in front (an opaque front pixel hides the
// back), simulation ranks merged in order, bytes added.
TEST(TreeReduce, CombineMergesPixelsAndBookkeeping) {
  TreePart front, back;
  front.tile = transparent_tile({0, 0, 1, 1});
  front.tile.rgba = {1, 0, 0, 1};
  front.sim_ranks = {1, 5};
  front.bytes = 10;
  back.tile = transparent_tile({0, 0, 2, 1});
  back.tile.rgba = {0, 0.5f, 0, 0.5f, 0, 0, 0.25f, 0.25f};
  back.sim_ranks = {0, 3};
  back.bytes = 20;
  const TreePart c = combine(front, back);
  EXPECT_EQ(c.tile.box, (proto::PixelBox{0, 0, 2, 1}));
  EXPECT_EQ(c.tile.rgba, (std::vector<float>{1, 0, 0, 1, 0, 0, 0.25f, 0.25f}));
  EXPECT_EQ(c.sim_ranks, (std::vector<std::uint32_t>{0, 1, 3, 5}));
  EXPECT_EQ(c.bytes, 30u);
}

}  // namespace
}  // namespace helio
