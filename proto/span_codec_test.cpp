// Row-span payloads: the layout pinned against bytes written by hand from proto/README.md,
// round trips over random holes, the checks a decoder relies on, and the choice of layout.
#include "proto/span_codec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace helio::proto {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A dense box, one string per row: pixel (x, y) is non-zero (16 y + x + 1 + channel) at 'A'.
Bytes dense_of(const std::vector<std::string>& rows, std::size_t bpp) {
  Bytes d;
  for (std::size_t y = 0; y < rows.size(); ++y)
    for (std::size_t x = 0; x < rows[y].size(); ++x)
      for (std::size_t c = 0; c < bpp; ++c)
        d.push_back(rows[y][x] == 'A' ? static_cast<std::uint8_t>(16 * y + x + 1 + c) : 0);
  return d;
}

TEST(SpanCodec, LayoutIsPinned) {
  const PixelBox box{3, 4, 5, 3};
  const Bytes dense = dense_of({".AA.A", ".....", "AAAAA"}, 4);
  Bytes want = {
      2, 0, 1, 0, 1, 0, 1, 0, 0, 0,  // row 0: two runs, (skip 1, length 2), (skip 1, length 1)
      0, 0,                          // row 1: none
      1, 0, 0, 0, 4, 0,              // row 2: one run, (skip 0, length 5)
  };
  const std::vector<std::pair<int, int>> order{{0, 1}, {0, 2}, {0, 4}, {2, 0}, {2, 1}, {2, 2}, {2, 3}, {2, 4}};
  for (auto [y, x] : order)
    for (int c = 0; c < 4; ++c) want.push_back(static_cast<std::uint8_t>(16 * y + x + 1 + c));
  EXPECT_EQ(to_spans(dense, box, 4), want);
  EXPECT_EQ(span_payload_size(dense, box, 4), want.size());
  EXPECT_EQ(check_spans(want, box, 4), "");
  EXPECT_EQ(from_spans(want, box, 4), dense);
  std::vector<Span> seen;
  for_each_span(want, box, 4, [&](const Span& s, const std::uint8_t* px) {
    seen.push_back(s);
    EXPECT_EQ(px[0], 16 * s.row + s.x + 1);
  });
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[1].x, 4u);
  EXPECT_EQ(seen[2].length, 5u);
}

TEST(SpanCodec, RoundTripsOverRandomHoles) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t bpp = trial % 2 ? 8 : 4;
    const PixelBox box{0, 0, 1 + static_cast<std::uint32_t>(rng() % 40), 1 + static_cast<std::uint32_t>(rng() % 9)};
    const double fill = (trial % 11) / 10.0;
    std::uniform_real_distribution<double> u(0, 1);
    Bytes dense(static_cast<std::size_t>(box.area()) * bpp, 0);
    for (std::size_t i = 0; i < box.area(); ++i)
      if (u(rng) < fill) dense[bpp * i + rng() % bpp] = static_cast<std::uint8_t>(1 + rng() % 255);
    const Bytes spans = to_spans(dense, box, bpp);
    // Nearly full boxes come out larger than dense, which the check refuses (compact() never sends them).
    if (spans.size() <= dense.size()) ASSERT_EQ(check_spans(spans, box, bpp), "") << trial;
    else ASSERT_NE(check_spans(spans, box, bpp).find("more than the dense box"), std::string::npos) << trial;
    EXPECT_EQ(span_payload_size(dense, box, bpp), spans.size());
    EXPECT_EQ(from_spans(spans, box, bpp), dense) << trial;
  }
}

TEST(SpanCodec, AFullRowOfTheWidestBoxIsOneRun) {
  const PixelBox box{0, 0, kMaxCanvasSide, 2};  // the second row empty
  Bytes dense(static_cast<std::size_t>(box.area()) * 4, 0);
  std::fill_n(dense.begin(), kMaxCanvasSide * 4, std::uint8_t{7});
  const Bytes spans = to_spans(dense, box, 4);
  EXPECT_EQ(Bytes(spans.begin(), spans.begin() + 6), (Bytes{1, 0, 0, 0, 0xFF, 0xFF}));  // length 65536
  EXPECT_EQ(check_spans(spans, box, 4), "");
  EXPECT_EQ(from_spans(spans, box, 4), dense);
}

TEST(SpanCodec, ChecksEveryWayAPayloadCanBeWrong) {
  const PixelBox box{0, 0, 5, 3};
  const Bytes good = to_spans(dense_of({".AA.A", ".....", "AAAAA"}, 8), box, 8);
  ASSERT_EQ(check_spans(good, box, 8), "");
  for (std::size_t n = 0; n < good.size(); ++n)  // cut anywhere: table or pixels
    EXPECT_NE(check_spans(Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n)), box, 8), "") << n;
  Bytes longer = good;
  longer.push_back(0);
  EXPECT_NE(check_spans(longer, box, 8).find("pixel bytes"), std::string::npos);
  Bytes past = good;
  past[6] = 3;  // second run of row 0 skips 3: it would end at column 7 of 5
  EXPECT_NE(check_spans(past, box, 8).find("past the box width"), std::string::npos) << check_spans(past, box, 8);
  Bytes many = good;
  many[0] = 0xFF;  // 255 runs announced in row 0
  EXPECT_NE(check_spans(many, box, 8), "");
  EXPECT_NE(check_spans(good, {0, 0, 5, 4}, 8), "");  // one more row than the table has
  EXPECT_NE(check_spans(good, box, 4), "");           // pixels of another size
  EXPECT_EQ(check_spans({}, {0, 0, 0, 0}, 8), "");
  EXPECT_NE(check_spans(Bytes{0, 0}, {0, 0, 0, 0}, 8), "");
  // Well formed, but larger than the dense box: single-pixel runs cost more than they save.
  const PixelBox row{0, 0, 3, 1};
  const Bytes dear = {3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_NE(check_spans(dear, row, 4).find("more than the dense box"), std::string::npos) << check_spans(dear, row, 4);
  EXPECT_EQ(span_payload_size(Bytes(12, 1), row, 4), 18u);  // and the encoder would not pick it
}

Tile dense_tile(const std::vector<std::string>& rows, PixelEncoding e) {
  Tile t;
  t.canvas_width = 64;
  t.canvas_height = 64;
  t.box = {10, 20, static_cast<std::uint32_t>(rows[0].size()), static_cast<std::uint32_t>(rows.size())};
  t.encoding = e;
  t.pixels = dense_of(rows, bytes_per_pixel(e));
  return t;
}

TEST(SpanCodec, CompactTakesTheSmallerLayout) {
  const Tile holes = dense_tile({"A...A", ".....", "AA..."}, PixelEncoding::rgba16f);
  Tile c = holes;
  compact(c);
  EXPECT_EQ(c.encoding, PixelEncoding::rgba16f_spans);
  EXPECT_LT(c.pixels.size(), holes.pixels.size());
  EXPECT_FALSE(validate(c));
  EXPECT_EQ(expanded(c), holes);
  const Tile full = dense_tile({"AAAA", "AAAA"}, PixelEncoding::rgba8);  // the table would only add
  Tile f = full;
  compact(f);
  EXPECT_EQ(f, full);
  Tile depth = dense_tile({"A..", "..."}, PixelEncoding::abuffer);  // fragments keep their layout
  compact(depth);
  EXPECT_EQ(depth.encoding, PixelEncoding::abuffer);
  Tile broken = holes;
  broken.pixels.pop_back();
  compact(broken);
  EXPECT_EQ(broken.encoding, PixelEncoding::rgba16f);  // an invalid tile is left for validate to report
  EXPECT_EQ(dense_encoding(PixelEncoding::rgba8_spans), PixelEncoding::rgba8);
  EXPECT_TRUE(is_span_encoding(PixelEncoding::rgba16f_spans));
  EXPECT_FALSE(is_span_encoding(PixelEncoding::rgba16f));
}

TEST(SpanCodec, ValidateChecksTheRunTable) {
  Tile t = dense_tile({"A...A", ".....", "AA..."}, PixelEncoding::rgba8);
  compact(t);
  ASSERT_EQ(t.encoding, PixelEncoding::rgba8_spans);
  EXPECT_FALSE(validate(t));
  t.pixels[2] = 9;  // the first run skips 9 of a 5-pixel row
  const TileError e = validate(t);
  EXPECT_EQ(e.kind, TileErrorKind::payload_size);
  EXPECT_NE(e.message.find("rgba8_spans payload"), std::string::npos) << e.message;
}

}  // namespace
}  // namespace helio::proto
