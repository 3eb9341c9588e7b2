#include "compositor/tree_reduce.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

// The tree itself runs across real ranks in tests/mpi/tree_reduce_mpi.cpp (both encodings);
// here: the header and the bookkeeping merge.

TreePart sample_part() {
  TreePart p;
  p.tile = transparent_tile({3, 2, 4, 5});
  p.sim_ranks = {0, 4, 9};
  p.bytes = 12345;
  return p;
}

TEST(TreeReduce, HeaderRoundTripsAndSizesThePixels) {
  for (TreeEncoding e : {TreeEncoding::float32, TreeEncoding::half}) {
    const std::vector<std::uint8_t> bytes = pack_header(sample_part(), e);
    EXPECT_EQ(bytes.size(), 32u + 3 * 4) << "fixed fields, then one word per simulation rank";
    PartHeader h;
    ASSERT_EQ(unpack_header(bytes.data(), bytes.size(), h), "");
    EXPECT_EQ(h.box, (proto::PixelBox{3, 2, 4, 5}));
    EXPECT_EQ(h.encoding, e);
    EXPECT_EQ(h.sim_ranks, (std::vector<std::uint32_t>{0, 4, 9}));
    EXPECT_EQ(h.bytes, 12345u);
    // 20 pixels of 4 channels: 4 bytes per value in float32, 2 in half.
    EXPECT_EQ(payload_bytes(h), e == TreeEncoding::half ? 160u : 320u);
  }
}

TEST(TreeReduce, EmptyPartHasNoPixels) {
  TreePart p;
  p.sim_ranks = {2};
  const std::vector<std::uint8_t> bytes = pack_header(p, TreeEncoding::float32);
  PartHeader h;
  ASSERT_EQ(unpack_header(bytes.data(), bytes.size(), h), "");
  EXPECT_TRUE(h.box.empty());
  EXPECT_EQ(payload_bytes(h), 0u);
  EXPECT_EQ(h.sim_ranks, std::vector<std::uint32_t>{2});
}

TEST(TreeReduce, TruncatedOrInconsistentHeadersAreRefused) {
  std::vector<std::uint8_t> bytes = pack_header(sample_part(), TreeEncoding::float32);
  PartHeader h;
  EXPECT_NE(unpack_header(bytes.data(), 10, h), "");
  EXPECT_NE(unpack_header(bytes.data(), bytes.size() - 1, h), "");
  bytes[16] = 7;  // encoding field
  EXPECT_NE(unpack_header(bytes.data(), bytes.size(), h).find("encoding"), std::string::npos);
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
