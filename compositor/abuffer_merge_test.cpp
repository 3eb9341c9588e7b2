#include "compositor/abuffer_merge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "proto/abuffer_codec.hpp"
#include "proto/routing.hpp"
#include "proto/tile_crop.hpp"

namespace helio {
namespace {

struct Frag {
  float r, g, b, a, depth;
};

// A tile of fragments over `box` on a 16 x 16 canvas; `frags` row-major over the box.
proto::Tile abuffer_tile(proto::PixelBox box, const std::vector<Frag>& frags, std::uint32_t rank = 0,
                         proto::PixelEncoding encoding = proto::PixelEncoding::abuffer) {
  proto::Tile t;
  t.canvas_width = t.canvas_height = 16;
  t.box = box;
  t.encoding = encoding;
  t.sim_rank = rank;
  t.order_position = rank;
  std::vector<float> rgba, depth;
  for (const Frag& f : frags) {
    rgba.insert(rgba.end(), {f.r, f.g, f.b, f.a});
    depth.push_back(f.depth);
  }
  EXPECT_TRUE(proto::encode_abuffer_pixels(rgba.data(), depth.data(), frags.size(), encoding, t.pixels));
  return t;
}

FragmentTile decoded(const proto::Tile& t) {
  DecodedFragments d = decode_fragments(t);
  EXPECT_FALSE(d.error) << d.error.message;
  return std::move(d.tile);
}

// "over" of straight-from-the-wire values, front first, in double.
std::array<double, 4> over_chain(std::vector<Frag> f) {
  std::sort(f.begin(), f.end(), [](const Frag& a, const Frag& b) { return a.depth < b.depth; });
  std::array<double, 4> out{0, 0, 0, 0};
  for (const Frag& x : f) {
    const double w = 1.0 - out[3];
    const double q[4] = {std::round(x.r * 255) / 255, std::round(x.g * 255) / 255, std::round(x.b * 255) / 255,
                         std::round(x.a * 255) / 255};
    for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(c)] += w * q[c];
  }
  return out;
}

TEST(AbufferMerge, SortsByDepthWhateverTheArrivalOrder) {
  const std::vector<Frag> f{{0.2f, 0.0f, 0.0f, 0.4f, 3.0f}, {0.0f, 0.5f, 0.0f, 0.5f, 1.0f}, {0.0f, 0.0f, 0.3f, 0.6f, 2.0f}};
  const std::array<double, 4> want = over_chain(f);
  std::vector<int> perm{0, 1, 2};
  do {
    std::vector<FragmentTile> tiles;
    for (int i : perm) tiles.push_back(decoded(abuffer_tile({5, 6, 1, 1}, {f[static_cast<std::size_t>(i)]},
                                                            static_cast<std::uint32_t>(i))));
    const FloatTile m = merge_abuffer(tiles);
    ASSERT_EQ(m.box, (proto::PixelBox{5, 6, 1, 1}));
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(m.at(5, 6)[c], want[static_cast<std::size_t>(c)], 1e-6);
  } while (std::next_permutation(perm.begin(), perm.end()));
}

TEST(AbufferMerge, DropsWhatLiesBehindAnOpaqueFragmentAndSkipsEmptyOnes) {
  std::vector<FragmentTile> tiles;
  tiles.push_back(decoded(abuffer_tile({0, 0, 1, 1}, {{1.0f, 0.0f, 0.0f, 1.0f, 5.0f}}, 0)));   // opaque red
  tiles.push_back(decoded(abuffer_tile({0, 0, 1, 1}, {{0.0f, 1.0f, 0.0f, 1.0f, 9.0f}}, 1)));   // behind it
  tiles.push_back(decoded(abuffer_tile({0, 0, 1, 1}, {{0, 0, 0, 0, INFINITY}}, 2)));           // empty, any depth
  tiles.push_back(decoded(abuffer_tile({0, 0, 1, 1}, {{0.0f, 0.0f, 0.2f, 0.2f, 1.0f}}, 3)));   // in front
  const FloatTile m = merge_abuffer(tiles);
  const float* p = m.at(0, 0);
  EXPECT_NEAR(p[0], 0.8f * 1.0f, 1e-6);  // red through the blue's transmittance 0.8
  EXPECT_NEAR(p[1], 0.0f, 1e-7);         // green is hidden
  EXPECT_NEAR(p[2], 51.0f / 255, 1e-6);
  EXPECT_NEAR(p[3], 1.0f, 1e-6);
}

TEST(AbufferMerge, NoCapOnFragmentsPerPixel) {
  // 300 faint fragments on one pixel: every one counts.
  std::vector<FragmentTile> tiles;
  std::vector<Frag> all;
  for (int i = 0; i < 300; ++i) {
    const Frag f{1.0f / 255, 0.0f, 0.0f, 1.0f / 255, static_cast<float>(300 - i)};
    all.push_back(f);
    tiles.push_back(decoded(abuffer_tile({2, 2, 1, 1}, {f}, static_cast<std::uint32_t>(i))));
  }
  const FloatTile m = merge_abuffer(tiles);
  const std::array<double, 4> want = over_chain(all);
  EXPECT_NEAR(m.at(2, 2)[3], want[3], 1e-5);
  EXPECT_GT(m.at(2, 2)[3], 0.6f);  // 1 - (254/255)^300 = 0.69
}

TEST(AbufferMerge, CoversTheUnionOfBoxes) {
  std::vector<FragmentTile> tiles;
  tiles.push_back(decoded(abuffer_tile({1, 1, 2, 1}, {{0.1f, 0.1f, 0.1f, 0.5f, 1}, {0.2f, 0.2f, 0.2f, 0.5f, 1}})));
  tiles.push_back(decoded(abuffer_tile({4, 3, 1, 1}, {{0.3f, 0.3f, 0.3f, 0.3f, 2}}, 1)));
  tiles.push_back(decoded(abuffer_tile({}, {}, 2)));  // header only
  const FloatTile m = merge_abuffer(tiles);
  EXPECT_EQ(m.box, (proto::PixelBox{1, 1, 4, 3}));
  EXPECT_NEAR(m.at(2, 1)[0], 51.0f / 255, 1e-6);
  EXPECT_EQ(m.at(1, 3)[3], 0.0f);  // inside the union, covered by no tile
  EXPECT_TRUE(merge_abuffer(std::vector<FragmentTile>{}).empty());
}

TEST(AbufferMerge, SixteenBitFragmentsKeepTheirPrecision) {
  // 0.3 is far from any k / 255; binary16 holds it within 2^-12 relative.
  const FragmentTile a = decoded(abuffer_tile({0, 0, 1, 1}, {{0.1f, 0.2f, 0.3f, 0.3f, 1.0f}}, 0,
                                              proto::PixelEncoding::abuffer16f));
  const FragmentTile b = decoded(abuffer_tile({0, 0, 1, 1}, {{0.5f, 0.0f, 0.0f, 0.5f, 2.0f}}, 1,
                                              proto::PixelEncoding::abuffer16f));
  const FloatTile m = merge_abuffer(std::vector<FragmentTile>{b, a});
  EXPECT_NEAR(m.at(0, 0)[0], 0.1 + 0.7 * 0.5, 1e-4);
  EXPECT_NEAR(m.at(0, 0)[3], 0.3 + 0.7 * 0.5, 1e-4);
  // Out-of-range halves are refused: 2.0 as alpha.
  proto::Tile big = abuffer_tile({0, 0, 1, 1}, {{0.1f, 0.1f, 0.1f, 0.5f, 1.0f}}, 0, proto::PixelEncoding::abuffer16f);
  big.pixels[6] = 0x00;
  big.pixels[7] = 0x40;  // binary16 2.0
  EXPECT_EQ(decode_fragments(big).error.kind, proto::TileErrorKind::bad_pixel);
}

TEST(AbufferMerge, DecodeRejectsWhatCannotBeMerged) {
  proto::Tile colour;
  colour.canvas_width = colour.canvas_height = 4;
  colour.box = {0, 0, 1, 1};
  colour.encoding = proto::PixelEncoding::rgba8;
  colour.pixels = {1, 2, 3, 4};
  EXPECT_EQ(decode_fragments(colour).error.kind, proto::TileErrorKind::unsupported_encoding);

  proto::Tile short_payload = abuffer_tile({0, 0, 2, 1}, {{0, 0, 0, 0, 0}});
  EXPECT_EQ(decode_fragments(short_payload).error.kind, proto::TileErrorKind::payload_size);

  proto::Tile not_premult = abuffer_tile({0, 0, 1, 1}, {{0.5f, 0.0f, 0.0f, 0.5f, 1.0f}});
  not_premult.pixels[0] = 200;  // red 200 above alpha 128
  const DecodedFragments a = decode_fragments(not_premult);
  EXPECT_EQ(a.error.kind, proto::TileErrorKind::bad_pixel);
  EXPECT_NE(a.error.message.find("(0, 0)"), std::string::npos);

  for (float bad : {NAN, -1.0f, INFINITY}) {
    const DecodedFragments d = decode_fragments(abuffer_tile({3, 2, 1, 1}, {{0.1f, 0.1f, 0.1f, 0.2f, bad}}));
    EXPECT_EQ(d.error.kind, proto::TileErrorKind::bad_pixel) << bad;
    EXPECT_NE(d.error.message.find("(3, 2)"), std::string::npos) << d.error.message;
  }
}

TEST(AbufferStrips, EveryRowHasExactlyOneOwner) {
  for (std::uint32_t h : {1u, 7u, 64u, 1000u})
    for (std::uint32_t k : {1u, 2u, 3u, 5u, 8u, 13u}) {
      std::vector<int> owners(h, 0);
      for (std::uint32_t c = 0; c < k; ++c) {
        const proto::RowRange r = proto::strip_rows(h, k, c);
        for (std::uint32_t y = r.y0; y < r.y1; ++y) {
          ++owners[y];
          EXPECT_EQ(proto::strip_of_row(y, h, k), c) << "h " << h << " k " << k << " y " << y;
        }
      }
      for (std::uint32_t y = 0; y < h; ++y) EXPECT_EQ(owners[y], 1) << "h " << h << " k " << k << " y " << y;
    }
  EXPECT_TRUE(proto::strip_rows(10, 3, 3).empty());
}

TEST(AbufferStrips, StripMergesJoinToTheWholeMerge) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  std::vector<proto::Tile> tiles;
  for (std::uint32_t r = 0; r < 5; ++r) {
    const proto::PixelBox box{r, 2 * r, 9, 8};
    std::vector<Frag> f;
    for (std::uint64_t i = 0; i < box.area(); ++i) {
      const float a = U(rng);
      f.push_back({a * U(rng), a * U(rng), a * U(rng), a, 10 * U(rng)});
    }
    tiles.push_back(abuffer_tile(box, f, r));
  }
  std::vector<FragmentTile> all;
  for (const proto::Tile& t : tiles) all.push_back(decoded(t));
  const FloatTile whole = merge_abuffer(all);
  const std::uint32_t K = 3;
  for (std::uint32_t c = 0; c < K; ++c) {
    const proto::RowRange rows = proto::strip_rows(16, K, c);
    std::vector<proto::Tile> mine;
    for (const proto::Tile& t : tiles) mine.push_back(proto::crop_rows(t, rows.y0, rows.y1));
    const StripMerge m = merge_strip(mine, 16, K, c);
    ASSERT_FALSE(m.error) << m.error.message;
    for (std::uint32_t y = rows.y0; y < rows.y1; ++y)
      for (std::uint32_t x = 0; x < 16; ++x) {
        const bool in_whole = !whole.empty() && x >= whole.box.x0 && x < whole.box.x1() && y >= whole.box.y0 &&
                              y < whole.box.y1();
        const bool in_strip = !m.tile.empty() && x >= m.tile.box.x0 && x < m.tile.box.x1() &&
                              y >= m.tile.box.y0 && y < m.tile.box.y1();
        for (int ch = 0; ch < 4; ++ch) {
          const float w = in_whole ? whole.at(x, y)[ch] : 0.0f, s = in_strip ? m.tile.at(x, y)[ch] : 0.0f;
          ASSERT_EQ(w, s) << "(" << x << ", " << y << ") channel " << ch;
        }
      }
  }
  // A tile reaching outside the strip is refused; the rest is still merged.
  const StripMerge bad = merge_strip(tiles, 16, K, 0);
  EXPECT_EQ(bad.error.kind, proto::TileErrorKind::box_outside_canvas);
  EXPECT_NE(bad.error.message.find("strip"), std::string::npos);
}

}  // namespace
}  // namespace helio
