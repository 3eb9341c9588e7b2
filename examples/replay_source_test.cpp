#include "examples/replay_source.hpp"

#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"
#include "examples/npy_test_files.hpp"

namespace helio::demo {
namespace {

using testing::NpySpec;
using testing::write_npy;

// A 2D array [i1, i2] of shape (6, 4) whose values tell the file and the cell apart.
void write_frame(const std::string& path, double offset, std::vector<std::int64_t> shape = {6, 4}) {
  NpySpec s;
  s.shape = shape;
  std::vector<double> v;
  for (std::int64_t i = 0; i < shape[0]; ++i)
    for (std::int64_t j = 0; j < shape[1]; ++j) v.push_back(offset + 10.0 * i + j);
  write_npy(path, s, v);
}

GridConfig grid() {
  GridConfig g;
  g.resolution = {6, 4};
  g.extent = {{0.0, 1.0}, {0.0, 1.0}};
  return g;
}

// The block (lo, n) of a fresh ScalarBlock filled by `fill`.
struct Fetched {
  bool ok;
  ScalarBlock block;
};
template <class F>
Fetched fetch(F&& fill) {
  CellBox b;
  b.lo = {2, 1, 0};
  b.n = {3, 2, 1};
  Fetched f{false, ScalarBlock(b, 2)};
  f.ok = fill(f.block.active());
  return f;
}

class Replay : public ::testing::Test {
 protected:
  helio::testing::TempDir dir;
};

TEST_F(Replay, GlobIsOneFilePerStepSortedAndServedForEveryScalar) {
  for (int s : {2, 0, 1}) write_frame(dir.file("frame_" + std::to_string(s) + ".npy"), 1000.0 * s);
  DemoOptions o;
  o.replay = dir.file("frame_*.npy");
  std::optional<Diagnostic> err;
  auto src = ReplaySource::open(o, grid(), &err);
  ASSERT_TRUE(src) << err->message;
  EXPECT_EQ(src->files_per_run(), 3u);
  for (std::uint64_t step : {0u, 1u, 2u, 7u}) {
    src->set_step(step);
    FieldRequest any;
    any.quantity = Quantity::Rho;  // any scalar gets the array
    const Fetched f = fetch([&](const BlockView& v) { return src->moment(any, v); });
    ASSERT_TRUE(f.ok);
    const double file = 1000.0 * static_cast<double>(std::min<std::uint64_t>(step, 2));  // the last file holds
    for (std::int64_t j = 1; j < 3; ++j)
      for (std::int64_t i = 2; i < 5; ++i) EXPECT_EQ(f.block.at({i, j, 0}), file + 10.0 * i + j) << step;
  }
  const Fetched b = fetch([&](const BlockView& v) { return src->vector_component(VectorField::B, 1, v); });
  EXPECT_FALSE(b.ok);  // no replay_vector: vector scenes are skipped
}

TEST_F(Replay, VectorFilesServeB) {
  for (int c = 1; c <= 3; ++c) write_frame(dir.file("b" + std::to_string(c) + ".npy"), 100.0 * c);
  DemoOptions o;
  o.replay_vector = {dir.file("b1.npy"), dir.file("b2.npy"), dir.file("b3.npy")};
  std::optional<Diagnostic> err;
  auto src = ReplaySource::open(o, grid(), &err);
  ASSERT_TRUE(src) << err->message;
  src->set_step(0);
  const Fetched b2 = fetch([&](const BlockView& v) { return src->vector_component(VectorField::B, 2, v); });
  ASSERT_TRUE(b2.ok);
  EXPECT_EQ(b2.block.at({4, 2, 0}), 200.0 + 42.0);
  EXPECT_FALSE(fetch([&](const BlockView& v) { return src->vector_component(VectorField::E, 1, v); }).ok);
  FieldRequest n;
  EXPECT_FALSE(fetch([&](const BlockView& v) { return src->moment(n, v); }).ok);  // no scalar replay
}

TEST_F(Replay, ErrorsNameTheKeyAndTheFile) {
  std::optional<Diagnostic> err;
  DemoOptions none;
  none.replay = dir.file("missing_*.npy");
  EXPECT_FALSE(ReplaySource::open(none, grid(), &err));
  ASSERT_TRUE(err);
  EXPECT_EQ(err->key, "demo.replay");
  EXPECT_NE(err->message.find("no file matches"), std::string::npos) << err->message;

  write_frame(dir.file("small.npy"), 0.0, {4, 4});
  DemoOptions shape;
  shape.replay = dir.file("small.npy");
  err.reset();
  EXPECT_FALSE(ReplaySource::open(shape, grid(), &err));
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find(dir.file("small.npy") + ": shape (4, 4) does not match [grid] resolution [6, 4]"),
            std::string::npos)
      << err->message;

  write_frame(dir.file("ok.npy"), 0.0);
  NpySpec big_endian;
  big_endian.descr = ">f4";
  big_endian.shape = {6, 4};
  write_npy(dir.file("be.npy"), big_endian, std::vector<double>(24, 1.0));
  DemoOptions vec;
  vec.replay_vector = {dir.file("ok.npy"), dir.file("be.npy"), dir.file("ok.npy")};
  err.reset();
  EXPECT_FALSE(ReplaySource::open(vec, grid(), &err));
  ASSERT_TRUE(err);
  EXPECT_EQ(err->key, "demo.replay_vector[1]");
  EXPECT_NE(err->message.find("be.npy: dtype '>f4' is big-endian"), std::string::npos) << err->message;
}

TEST(ExpandPattern, LiteralPathsStayAsTheyAre) {
  const FileList l = expand_pattern("/no/such/file.npy");
  EXPECT_TRUE(l.error.empty());
  ASSERT_EQ(l.files.size(), 1u);  // the open reports it later, naming the file
  EXPECT_EQ(l.files[0], "/no/such/file.npy");
}

}  // namespace
}  // namespace helio::demo
