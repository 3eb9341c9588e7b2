#include "tests/render_harness.hpp"

#include <gtest/gtest.h>

#include "proto/pixel_codec.hpp"

namespace helio::test {
namespace {

TEST(RenderHarness, SplitsCoverTheGridExactlyOnce) {
  CellBox g;
  g.n = {10, 7, 5};
  for (const auto& parts : {std::array<int, 3>{3, 3, 3}, std::array<int, 3>{2, 1, 4}, std::array<int, 3>{1, 1, 1}}) {
    const auto boxes = split_even(g, parts);
    EXPECT_EQ(boxes.size(), static_cast<std::size_t>(parts[0] * parts[1] * parts[2]));
    std::int64_t cells = 0;
    for (const auto& b : boxes) cells += b.cells();
    EXPECT_EQ(cells, g.cells());
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j) EXPECT_EQ(intersect(boxes[i], boxes[j]).cells(), 0);
  }
}

TEST(RenderHarness, BlocksCarryTheFieldAndItsNeighboursInTheHalo) {
  CellBox g;
  g.n = {6, 4, 1};
  const auto field = make_field(g, 2, [](double x, double y, double) { return 10 * x + y; });
  const auto blocks = make_blocks(field, split_at(g, {{{2}, {}, {}}}));
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_FLOAT_EQ(blocks[0].at({2, 1, 0}), 10 * 2.5f + 1.5f);  // ghost from the right block
  EXPECT_FLOAT_EQ(blocks[1].at({1, 3, 0}), 10 * 1.5f + 3.5f);  // ghost from the left block
}

TEST(RenderHarness, CompositeOrdersByPositionAndAppliesTheBackgroundOnce) {
  auto tile = [](std::uint32_t pos, float a, float c) {
    proto::Tile t;
    t.order_position = pos;
    t.canvas_width = 2;
    t.canvas_height = 1;
    t.box = {0, 0, 1, 1};
    const float px[4] = {c * a, 0, 0, a};
    proto::encode_pixels(px, 1, proto::PixelEncoding::rgba16f, t.pixels);
    t.encoding = proto::PixelEncoding::rgba16f;
    return t;
  };
  // Listed back first: the harness must sort. Front: half-transparent red; back: opaque black.
  const Rgb8Image f = composite({tile(1, 1.0f, 0.0f), tile(0, 0.5f, 1.0f)}, 2, 1, {0.0f, 0.0f, 1.0f});
  EXPECT_EQ(f.pixels[0], 128);  // 0.5 red over black
  EXPECT_EQ(f.pixels[2], 0);    // the opaque back hides the blue background
  EXPECT_EQ(f.pixels[5], 255);  // uncovered pixel: background
}

TEST(RenderHarness, CompareCountsLsbDifferences) {
  Rgb8Image a{2, 1, {10, 10, 10, 20, 20, 20}}, b{2, 1, {11, 10, 10, 20, 23, 20}};
  const ImageDiff d = compare(a, b);
  EXPECT_EQ(d.max_lsb, 3);
  EXPECT_EQ(d.pixels_differing, 2);
  EXPECT_EQ(d.pixels_over_1, 1);
}

}  // namespace
}  // namespace helio::test
