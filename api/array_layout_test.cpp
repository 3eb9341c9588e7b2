#include "api/array_layout.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace helio::api {
namespace {

// A 3D block of 4 x 3 x 2 cells at global (10, 20, 30), held by an array with `g` ghosts.
const CellBox kBox{{10, 20, 30}, {4, 3, 2}};

double value(std::int64_t i, std::int64_t j, std::int64_t k) { return 1.0 + i + 10.0 * j + 100.0 * k + 0.1; }

// The view's value at local (i, j, k) of a zero-initialized x1-fastest buffer.
struct Staging {
  std::vector<float> data = std::vector<float>(4 * 3 * 2, 0.0f);
  BlockView view() { return BlockView{data.data(), kBox, {1, 4, 12}}; }
  float at(int i, int j, int k) const { return data[static_cast<std::size_t>(i + 4 * (j + 3 * k))]; }
};

TEST(ArrayLayout, FortranOrderWithGhostsCopiesTheActiveCells) {
  const std::int64_t g = 2, d0 = 4 + 2 * g, d1 = 3 + 2 * g, d2 = 2 + 2 * g;
  std::vector<double> a(static_cast<std::size_t>(d0 * d1 * d2), -99.0);  // ghosts hold -99
  for (std::int64_t k = 0; k < 2; ++k)
    for (std::int64_t j = 0; j < 3; ++j)
      for (std::int64_t i = 0; i < 4; ++i) a[static_cast<std::size_t>((i + g) + d0 * ((j + g) + d1 * (k + g)))] = value(i, j, k);
  const helio_array h{a.data(), HELIO_FLOAT64, HELIO_ORDER_FORTRAN, {d0, d1, d2}, {g, g, g}, {0, 0, 0}};
  ArrayLayout l;
  ASSERT_EQ(resolve_layout(h, kBox, 3, &l), "");
  Staging s;
  copy_block(l, kBox, s.view(), false);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) EXPECT_EQ(s.at(i, j, k), static_cast<float>(value(i, j, k))) << i << " " << j << " " << k;
}

TEST(ArrayLayout, COrderIsX3Fastest) {
  // a[i][j][k] with one ghost on every side, float32.
  const std::int64_t d0 = 6, d1 = 5, d2 = 4;
  std::vector<float> a(static_cast<std::size_t>(d0 * d1 * d2), -99.0f);
  for (std::int64_t i = 0; i < 4; ++i)
    for (std::int64_t j = 0; j < 3; ++j)
      for (std::int64_t k = 0; k < 2; ++k)
        a[static_cast<std::size_t>(((i + 1) * d1 + (j + 1)) * d2 + (k + 1))] = static_cast<float>(value(i, j, k));
  const helio_array h{a.data(), HELIO_FLOAT32, HELIO_ORDER_C, {d0, d1, d2}, {1, 1, 1}, {0, 0, 0}};
  ArrayLayout l;
  ASSERT_EQ(resolve_layout(h, kBox, 3, &l), "");
  Staging s;
  copy_block(l, kBox, s.view(), false);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) EXPECT_EQ(s.at(i, j, k), static_cast<float>(value(i, j, k)));
}

TEST(ArrayLayout, ExplicitStridesAddAndASubBox) {
  // Every other element of a padded array (stride 2 along x1), no ghosts; copy only the
  // cells from local (1, 1, 1) on, and add twice.
  const std::int64_t s0 = 2, s1 = 2 * 4 + 3, s2 = s1 * 3;
  std::vector<double> a(static_cast<std::size_t>(s2 * 2), 0.0);
  for (std::int64_t k = 0; k < 2; ++k)
    for (std::int64_t j = 0; j < 3; ++j)
      for (std::int64_t i = 0; i < 4; ++i) a[static_cast<std::size_t>(i * s0 + j * s1 + k * s2)] = value(i, j, k);
  const helio_array h{a.data(), HELIO_FLOAT64, HELIO_ORDER_FORTRAN, {8, 3, 2}, {0, 0, 0}, {s0, s1, s2}};
  ArrayLayout l;
  ASSERT_EQ(resolve_layout(h, kBox, 3, &l), "");
  const CellBox part{{11, 21, 31}, {3, 2, 1}};
  std::vector<float> out(6, 0.5f);
  const BlockView v{out.data(), part, {1, 3, 6}};
  copy_block(l, kBox, v, true);
  copy_block(l, kBox, v, true);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(out[static_cast<std::size_t>(i + 3 * j)], 0.5f + 2.0f * static_cast<float>(value(i + 1, j + 1, 1)));
}

TEST(ArrayLayout, TwoDimensionalCOrderIsX2Fastest) {
  const CellBox box{{0, 0, 0}, {3, 2, 1}};
  const float a[3][2] = {{1, 2}, {3, 4}, {5, 6}};  // a[i][j]
  const helio_array h{a, HELIO_FLOAT32, HELIO_ORDER_C, {3, 2, 1}, {0, 0, 0}, {0, 0, 0}};
  ArrayLayout l;
  ASSERT_EQ(resolve_layout(h, box, 2, &l), "");
  std::vector<float> out(6, 0.0f);
  copy_block(l, box, BlockView{out.data(), box, {1, 3, 6}}, false);
  EXPECT_EQ(out, (std::vector<float>{1, 3, 5, 2, 4, 6}));
}

TEST(ArrayLayout, MistakesAreNamed) {
  const double d = 0;
  ArrayLayout l;
  auto why = [&](helio_array h, int dim = 3) { return resolve_layout(h, kBox, dim, &l); };
  EXPECT_EQ(why({nullptr, HELIO_FLOAT64, 0, {4, 3, 2}, {}, {}}), "data is NULL");
  EXPECT_NE(why({&d, 7, 0, {4, 3, 2}, {}, {}}).find("type is 7"), std::string::npos);
  EXPECT_NE(why({&d, HELIO_FLOAT64, 5, {4, 3, 2}, {}, {}}).find("order is 5"), std::string::npos);
  EXPECT_EQ(why({&d, HELIO_FLOAT64, 0, {5, 3, 2}, {1, 0, 0}, {}}), "");  // exactly enough
  EXPECT_EQ(why({&d, HELIO_FLOAT64, 0, {5, 3, 2}, {2, 0, 0}, {}}),
            "dims[0] = 5 is smaller than ghost[0] + the block's 4 cells = 6");
  EXPECT_NE(why({&d, HELIO_FLOAT64, 0, {4, 3, 2}, {0, 0, 1}, {}}, 2).find("ghost[2] is 1 on an axis a 2D grid"),
            std::string::npos);
  EXPECT_NE(why({&d, HELIO_FLOAT64, 0, {4, 3, 0}, {}, {}}).find("dims[2] is 0"), std::string::npos);
  EXPECT_NE(why({&d, HELIO_FLOAT64, 0, {4, 3, 2}, {-1, 0, 0}, {}}).find("ghost[0] is -1"), std::string::npos);
  EXPECT_NE(why({&d, HELIO_FLOAT64, 0, {4, 3, 2}, {}, {1, 0, 4}}).find("stride[1] is 0"), std::string::npos);
}

}  // namespace
}  // namespace helio::api
