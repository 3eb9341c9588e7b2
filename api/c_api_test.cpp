// The C API as a C program uses it, in one MPI process (the environment below starts MPI).
#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>
#include <string>
#include <vector>

#include "heliograph.h"
#include "tests/support/temp_dir.hpp"

namespace {

class MpiEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  void TearDown() override { MPI_Finalize(); }
};
const auto* const kMpi = ::testing::AddGlobalTestEnvironment(new MpiEnvironment);

// A handle's text, asked for its length first as a caller sizing its buffer would.
template <class H, class F>
std::string text(const H* h, F message) {
  std::size_t n = 0;
  EXPECT_EQ(message(h, nullptr, 0, &n), HELIO_OK);
  std::vector<char> buf(n + 1, 'x');
  EXPECT_EQ(message(h, buf.data(), buf.size(), &n), HELIO_OK);
  return buf.data();
}
std::string config_text(const helio_config* c) { return text(c, helio_config_message); }

const char* const kSlice = R"(
[simulation]
name = "capi"
[grid]
resolution = [16, 12]
extent = [[0.0, 4.0], [0.0, 3.0]]
[render]
enable = true
interval = 1
width = 64
height = 48
[[render.scene]]
field = "N"
min = 0.0
max = 2.0
)";

TEST(CApi, ConfigMistakesComeWithKeyAndLine) {
  helio_config* c = nullptr;
  const std::string bad = std::string(kSlice).replace(std::string(kSlice).find("width = 64"), 10, "width = -3");
  EXPECT_EQ(helio_config_load_string(bad.c_str(), "run.toml", &c), HELIO_ERROR_CONFIG);
  ASSERT_NE(c, nullptr);
  int count = 0;
  ASSERT_EQ(helio_config_diagnostic_count(c, &count), HELIO_OK);
  ASSERT_GE(count, 1);
  int severity = -1, line = -1;
  char key[64], message[256];
  ASSERT_EQ(helio_config_diagnostic(c, 0, &severity, &line, key, sizeof key, message, sizeof message), HELIO_OK);
  EXPECT_EQ(severity, HELIO_ERROR);
  EXPECT_EQ(line, 10);
  EXPECT_STREQ(key, "render.width");
  EXPECT_NE(config_text(c).find("run.toml:10: error: render.width"), std::string::npos) << config_text(c);
  EXPECT_EQ(helio_config_diagnostic(c, count, nullptr, nullptr, nullptr, 0, nullptr, 0), HELIO_ERROR_ARGUMENT);
  // A renderer is not made from it, and says why.
  helio_box box{{0, 0, 0}, {16, 12, 1}};
  helio_renderer* r = nullptr;
  EXPECT_EQ(helio_renderer_create(c, MPI_COMM_WORLD, &box, 1, nullptr, &r), HELIO_ERROR_CONFIG);
  EXPECT_NE(text(r, helio_renderer_message).find("configuration has errors"), std::string::npos);
  int active = 1;
  EXPECT_EQ(helio_active(r, &active), HELIO_OK);
  EXPECT_EQ(active, 0);
  helio_renderer_destroy(r);
  helio_config_destroy(c);

  helio_config* missing = nullptr;
  EXPECT_EQ(helio_config_load_file("/nonexistent/run.toml", &missing), HELIO_ERROR_CONFIG);
  EXPECT_NE(config_text(missing).find("/nonexistent/run.toml"), std::string::npos) << config_text(missing);
  helio_config_destroy(missing);
}

TEST(CApi, NullHandlesAreArgumentErrors) {
  int flag = 0;
  helio_stats s;
  EXPECT_EQ(helio_config_load_file(nullptr, nullptr), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_config_message(nullptr, nullptr, 0, nullptr), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_renderer_create(nullptr, MPI_COMM_WORLD, nullptr, 0, nullptr, nullptr), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_active(nullptr, &flag), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_due(nullptr, 0, 0.0, &flag), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_render(nullptr, 0, 0.0, nullptr), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_finish(nullptr), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_stats_get(nullptr, &s), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_source_create(nullptr, nullptr), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(helio_source_add_array(nullptr, 0, "N", nullptr), HELIO_ERROR_ARGUMENT);
  helio_config_destroy(nullptr);
  helio_renderer_destroy(nullptr);
  helio_source_destroy(nullptr);
  EXPECT_STREQ(helio_status_name(HELIO_ERROR_STATE), "HELIO_ERROR_STATE");
}

TEST(CApi, BoxesOutsideTheGridAreRefused) {
  helio_config* c = nullptr;
  ASSERT_EQ(helio_config_load_string(kSlice, "run.toml", &c), HELIO_OK);
  helio_box box{{8, 0, 0}, {9, 12, 1}};
  helio_renderer* r = nullptr;
  EXPECT_EQ(helio_renderer_create(c, MPI_COMM_WORLD, &box, 1, nullptr, &r), HELIO_ERROR_ARGUMENT);
  EXPECT_EQ(text(r, helio_renderer_message),
            "box 0 axis 1: cells 8..16 are outside the grid's 0..15 (grid.resolution)");
  helio_renderer_destroy(r);
  helio_box flat{{0, 0, 0}, {16, 12, 2}};
  EXPECT_EQ(helio_renderer_create(c, MPI_COMM_WORLD, &flat, 1, nullptr, &r), HELIO_ERROR_ARGUMENT);
  EXPECT_NE(text(r, helio_renderer_message).find("on an axis a 2D grid does not have"), std::string::npos);
  helio_renderer_destroy(r);
  helio_config_destroy(c);
}

// One rank's grid split into two blocks and back, as a rebalancing code would: arrays for
// the old blocks are not read after it, a relayout that leaves a gap is refused.
TEST(CApi, RelayoutTakesNewBlocksAndRetiresTheirOldArrays) {
  helio::testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  helio_config* c = nullptr;
  ASSERT_EQ(helio_config_load_string(kSlice, "run.toml", &c), HELIO_OK);
  helio_renderer_options opt;
  helio_renderer_options_init(&opt);
  opt.output_folder = dir.path().c_str();
  opt.log = [](void*, int, const char*) {};
  helio_box whole{{0, 0, 0}, {16, 12, 1}};
  helio_renderer* r = nullptr;
  ASSERT_EQ(helio_renderer_create(c, MPI_COMM_WORLD, &whole, 1, &opt, &r), HELIO_OK);
  helio_config_destroy(c);
  helio_source* src = nullptr;
  ASSERT_EQ(helio_source_create(r, &src), HELIO_OK);
  std::vector<float> n(16 * 12, 1.0f);
  const helio_array a{n.data(), HELIO_FLOAT32, HELIO_ORDER_FORTRAN, {16, 12, 1}, {0, 0, 0}, {0, 0, 0}};
  ASSERT_EQ(helio_source_add_array(src, 0, "N", &a), HELIO_OK);
  EXPECT_EQ(helio_render(r, 0, 0.0, src), HELIO_OK);

  const helio_box halves[2] = {{{0, 0, 0}, {16, 5, 1}}, {{0, 5, 0}, {16, 7, 1}}};
  ASSERT_EQ(helio_relayout(r, halves, 2), HELIO_OK) << text(r, helio_renderer_message);
  EXPECT_EQ(helio_render(r, 1, 1.0, src), HELIO_ERROR_ARGUMENT);  // the whole-grid array is retired
  EXPECT_NE(text(src, helio_source_message).find("handed over before helio_relayout"), std::string::npos);
  // The scene was skipped for want of its field; a relayout gives it another try.
  ASSERT_EQ(helio_relayout(r, halves, 2), HELIO_OK) << text(r, helio_renderer_message);
  const helio_array top{n.data(), HELIO_FLOAT32, HELIO_ORDER_FORTRAN, {16, 5, 1}, {0, 0, 0}, {0, 0, 0}};
  const helio_array bottom{n.data(), HELIO_FLOAT32, HELIO_ORDER_FORTRAN, {16, 7, 1}, {0, 0, 0}, {0, 0, 0}};
  // Checked against the new blocks: block 0 has 5 rows now, so a 7-row array is fine too, but
  // the top half's 5-row array would not fit block 1.
  EXPECT_EQ(helio_source_add_array(src, 1, "N", &top), HELIO_ERROR_ARGUMENT);
  ASSERT_EQ(helio_source_add_array(src, 0, "N", &top), HELIO_OK) << text(src, helio_source_message);
  ASSERT_EQ(helio_source_add_array(src, 1, "N", &bottom), HELIO_OK) << text(src, helio_source_message);
  EXPECT_EQ(helio_render(r, 2, 2.0, src), HELIO_OK) << text(src, helio_source_message);

  EXPECT_EQ(helio_relayout(r, halves, 1), HELIO_ERROR_ARGUMENT);  // a gap: refused, the halves stay
  EXPECT_EQ(helio_render(r, 3, 3.0, src), HELIO_OK) << text(src, helio_source_message);
  const helio_box outside{{0, 10, 0}, {16, 5, 1}};
  EXPECT_EQ(helio_relayout(r, &outside, 1), HELIO_ERROR_ARGUMENT);
  EXPECT_NE(text(r, helio_renderer_message).find("box 0 axis 2"), std::string::npos) << text(r, helio_renderer_message);
  ASSERT_EQ(helio_finish(r), HELIO_OK);
  helio_stats s;
  ASSERT_EQ(helio_stats_get(r, &s), HELIO_OK);
  EXPECT_EQ(s.frames_rendered, 3);  // steps 0, 2, 3 (step 1's only scene was skipped)
  EXPECT_EQ(helio_relayout(r, halves, 2), HELIO_ERROR_STATE);
  helio_source_destroy(src);
  helio_renderer_destroy(r);
}

struct Log {
  std::vector<std::string> lines;
};

void log_line(void* user, int, const char* line) { static_cast<Log*>(user)->lines.push_back(line); }

TEST(CApi, RendersFromArraysAndSkipsWhatNoneHolds) {
  helio::testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  std::string text_cfg = kSlice;
  text_cfg += "[[render.scene]]\nfield = \"Rho\"\nmin = 0.0\nmax = 1.0\n";
  helio_config* c = nullptr;
  ASSERT_EQ(helio_config_load_string(text_cfg.c_str(), "run.toml", &c), HELIO_OK) << config_text(c);
  helio_box box{{0, 0, 0}, {16, 12, 1}};
  Log log;
  helio_renderer_options opt;
  helio_renderer_options_init(&opt);
  opt.output_folder = dir.path().c_str();
  opt.log = log_line;
  opt.log_user = &log;
  helio_renderer* r = nullptr;
  ASSERT_EQ(helio_renderer_create(c, MPI_COMM_WORLD, &box, 1, &opt, &r), HELIO_OK) << text(r, helio_renderer_message);
  helio_config_destroy(c);  // the renderer keeps its own copy
  int active = 0, due = 0;
  ASSERT_EQ(helio_active(r, &active), HELIO_OK);
  ASSERT_EQ(active, 1);
  helio_source* src = nullptr;
  ASSERT_EQ(helio_source_create(r, &src), HELIO_OK);
  // Fortran-ordered with one ghost layer, as a Fortran code would hold it.
  std::vector<double> n(18 * 14, -1.0);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 16; ++i) n[static_cast<std::size_t>((i + 1) + 18 * (j + 1))] = 2.0 * (i + j) / 26.0;
  const helio_array a{n.data(), HELIO_FLOAT64, HELIO_ORDER_FORTRAN, {18, 14, 1}, {1, 1, 0}, {0, 0, 0}};
  ASSERT_EQ(helio_source_add_array(src, 0, "N", &a), HELIO_OK) << text(src, helio_source_message);
  ASSERT_EQ(helio_due(r, 0, 0.0, &due), HELIO_OK);
  ASSERT_EQ(due, 1);
  EXPECT_EQ(helio_render(r, 0, 0.0, src), HELIO_ERROR_ARGUMENT);  // Rho: no array, no callback
  EXPECT_EQ(text(src, helio_source_message), "no array or callback provides \"Rho\"\n");
  ASSERT_EQ(helio_finish(r), HELIO_OK);
  EXPECT_EQ(helio_finish(r), HELIO_OK);  // idempotent
  EXPECT_EQ(helio_render(r, 1, 1.0, src), HELIO_ERROR_STATE);
  helio_stats s;
  ASSERT_EQ(helio_stats_get(r, &s), HELIO_OK);
  EXPECT_EQ(s.frames_rendered, 1);
  EXPECT_EQ(s.render_calls, 1);
  helio_source_destroy(src);
  helio_renderer_destroy(r);

  std::vector<std::string> pngs;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    if (e.path().extension() == ".png") pngs.push_back(e.path().filename().string());
  ASSERT_EQ(pngs.size(), 1u) << "the N scene's frame, and no frame for the skipped Rho scene";
  bool told = false;
  for (const std::string& l : log.lines) told = told || l.find("no array or callback provides \"Rho\"") != std::string::npos;
  EXPECT_TRUE(told) << "the log callback hears why the scene was skipped";
}

}  // namespace
