#include "examples/npy_reader.hpp"

#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"
#include "examples/npy_test_files.hpp"

namespace helio::demo {
namespace {

using testing::NpySpec;
using testing::write_npy;

// value(i, j, k): distinct for every cell and exact in float32.
double value(std::int64_t i, std::int64_t j, std::int64_t k) { return 10000.0 * i + 100.0 * j + k + 0.25; }

std::vector<double> c_order(const std::vector<std::int64_t>& shape) {
  std::vector<double> v;
  const std::int64_t n0 = shape[0], n1 = shape[1], n2 = shape.size() > 2 ? shape[2] : 1;
  for (std::int64_t i = 0; i < n0; ++i)
    for (std::int64_t j = 0; j < n1; ++j)
      for (std::int64_t k = 0; k < n2; ++k) v.push_back(value(i, j, shape.size() > 2 ? k : 0));
  return v;
}

CellBox box(std::array<std::int64_t, 3> lo, std::array<std::int64_t, 3> n) {
  CellBox b;
  b.lo = lo;
  b.n = n;
  return b;
}

// Reads `b` and checks every cell against value(), x1 fastest.
void expect_block(NpyFile& f, const CellBox& b) {
  std::vector<float> out;
  ASSERT_TRUE(f.read_block(b, out)) << f.error();
  ASSERT_EQ(out.size(), static_cast<std::size_t>(b.cells()));
  std::size_t n = 0;
  for (std::int64_t k = b.lo[2]; k < b.lo[2] + b.n[2]; ++k)
    for (std::int64_t j = b.lo[1]; j < b.lo[1] + b.n[1]; ++j)
      for (std::int64_t i = b.lo[0]; i < b.lo[0] + b.n[0]; ++i, ++n)
        ASSERT_EQ(out[n], static_cast<float>(value(i, j, k))) << "cell " << i << "," << j << "," << k;
}

class NpyReader : public ::testing::Test {
 protected:
  helio::testing::TempDir dir;
  std::string path(const std::string& name) { return dir.file(name); }
  // The error of opening a file written from `s`.
  std::string error_of(const NpySpec& s, const std::vector<double>& values, const std::string& name = "bad.npy") {
    write_npy(path(name), s, values);
    NpyFile f(path(name));
    EXPECT_FALSE(f.error().empty());
    EXPECT_NE(f.error().find(path(name)), std::string::npos) << "the message names the file: " << f.error();
    return f.error();
  }
};

TEST_F(NpyReader, Version1Float32In2D) {
  NpySpec s;
  s.shape = {5, 7};
  write_npy(path("a.npy"), s, c_order(s.shape));
  NpyFile f(path("a.npy"));
  ASSERT_TRUE(f.error().empty()) << f.error();
  EXPECT_EQ(f.header().major, 1);
  EXPECT_EQ(f.header().type, NpyType::float32);
  EXPECT_EQ(f.header().shape, (std::vector<std::int64_t>{5, 7}));
  EXPECT_EQ(f.header().data_offset % 64, 0u);
  expect_block(f, box({0, 0, 0}, {5, 7, 1}));
  expect_block(f, box({1, 2, 0}, {3, 4, 1}));  // x1 = i1 (the slow index), x2 = i2
  expect_block(f, box({4, 6, 0}, {1, 1, 1}));
}

TEST_F(NpyReader, Version2Float64In3D) {
  NpySpec s;
  s.major = 2;
  s.descr = "<f8";
  s.shape = {4, 5, 6};
  write_npy(path("b.npy"), s, c_order(s.shape));
  NpyFile f(path("b.npy"));
  ASSERT_TRUE(f.error().empty()) << f.error();
  EXPECT_EQ(f.header().major, 2);
  EXPECT_EQ(f.header().type, NpyType::float64);
  expect_block(f, box({0, 0, 0}, {4, 5, 6}));
  expect_block(f, box({1, 2, 1}, {3, 2, 4}));
  expect_block(f, box({3, 0, 5}, {1, 5, 1}));
}

TEST_F(NpyReader, Version3AndAnyKeyOrderOrQuoting) {
  NpySpec s;
  s.major = 3;
  s.shape = {3, 4, 2};
  s.dict = "{\"shape\": (3,4,2),\"fortran_order\":False,  'descr':\"<f4\"}";
  write_npy(path("c.npy"), s, c_order(s.shape));
  NpyFile f(path("c.npy"));
  ASSERT_TRUE(f.error().empty()) << f.error();
  EXPECT_EQ(f.header().major, 3);
  expect_block(f, box({0, 1, 0}, {3, 3, 2}));
}

TEST_F(NpyReader, RejectsBadMagicAndVersions) {
  NpySpec s;
  s.shape = {2, 2};
  s.magic = "\x93NUMPX";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("not a .npy file"), std::string::npos);
  s.magic = "\x93NUMPY";
  s.major = 4;
  EXPECT_NE(error_of(s, c_order(s.shape)).find("unsupported .npy format version 4.0"), std::string::npos);
  s.major = 1;
  s.minor = 1;
  EXPECT_NE(error_of(s, c_order(s.shape)).find("version 1.1"), std::string::npos);
}

TEST_F(NpyReader, RejectsFortranOrderBigEndianAndOtherDtypes) {
  NpySpec s;
  s.shape = {2, 3};
  s.fortran_order = true;
  EXPECT_NE(error_of(s, c_order(s.shape)).find("fortran_order is True"), std::string::npos);
  s.fortran_order = false;
  s.descr = ">f4";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("'>f4' is big-endian"), std::string::npos);
  s.descr = ">f8";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("big-endian"), std::string::npos);
  s.descr = "<i4";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("'<i4' is not float32 or float64"), std::string::npos);
}

TEST_F(NpyReader, RejectsMalformedHeaders) {
  NpySpec s;
  s.shape = {2, 2};
  s.dict = "{'descr': '<f4', 'fortran_order': False}";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("no 'shape'"), std::string::npos);
  s.dict = "{'descr': '<f4', 'shape': (2, 2)}";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("no 'fortran_order'"), std::string::npos);
  s.dict = "['descr', '<f4']";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("header dict"), std::string::npos);
  s.dict = "{'descr': [('x', '<f4')], 'fortran_order': False, 'shape': (2, 2)}";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("structured"), std::string::npos);
  s.dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, two)}";
  EXPECT_NE(error_of(s, c_order(s.shape)).find("non-integer"), std::string::npos);
}

TEST_F(NpyReader, RejectsTruncatedHeaderAndData) {
  NpySpec s;
  s.shape = {5, 7};
  s.cut = 1;  // one byte short of 35 floats
  const std::string data = error_of(s, c_order(s.shape));
  EXPECT_NE(data.find("truncated data"), std::string::npos) << data;
  EXPECT_NE(data.find("needs 140 bytes"), std::string::npos) << data;
  EXPECT_NE(data.find("the file has 139"), std::string::npos) << data;
  // Cut inside the header: all 35 floats and 40 header bytes gone.
  s.cut = 140 + 40;
  const std::string head = error_of(s, c_order(s.shape));
  EXPECT_NE(head.find("truncated header"), std::string::npos) << head;
  s.cut = 140 + 64 - 8;  // 8 bytes left: not even the fixed prefix
  EXPECT_NE(error_of(s, c_order(s.shape)).find("truncated header"), std::string::npos);
}

// A grid has at most three axes; a fourth would also overrun the reader's strides.
TEST_F(NpyReader, RejectsMoreThanThreeAxes) {
  NpySpec s;
  s.shape = {2, 1, 2, 2};
  const std::string e = error_of(s, std::vector<double>(8, 1.0));
  EXPECT_NE(e.find("shape (2, 1, 2, 2) has 4 axes; at most 3 are read"), std::string::npos) << e;
}

TEST_F(NpyReader, ShapeMustMatchTheGrid) {
  NpySpec s;
  s.shape = {5, 7};
  write_npy(path("s.npy"), s, c_order(s.shape));
  NpyFile f(path("s.npy"));
  ASSERT_TRUE(f.error().empty());
  EXPECT_EQ(check_npy_shape(f.header(), {5, 7}, "s.npy"), "");
  const std::string wrong = check_npy_shape(f.header(), {7, 5}, "s.npy");
  EXPECT_NE(wrong.find("s.npy: shape (5, 7) does not match [grid] resolution [7, 5]"), std::string::npos) << wrong;
  EXPECT_NE(check_npy_shape(f.header(), {5, 7, 1}, "s.npy"), "");
}

TEST_F(NpyReader, MissingFileAndBlocksOutsideTheArray) {
  NpyFile missing(path("none.npy"));
  EXPECT_NE(missing.error().find("none.npy: cannot open"), std::string::npos) << missing.error();
  NpySpec s;
  s.shape = {4, 4};
  write_npy(path("o.npy"), s, c_order(s.shape));
  NpyFile f(path("o.npy"));
  std::vector<float> out;
  EXPECT_FALSE(f.read_block(box({2, 0, 0}, {3, 4, 1}), out));
  EXPECT_NE(f.error().find("outside the array along axis 1"), std::string::npos) << f.error();
}

}  // namespace
}  // namespace helio::demo
