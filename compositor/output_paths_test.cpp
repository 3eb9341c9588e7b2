#include "compositor/output_paths.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

TEST(OutputPaths, FileNamesPadTheCycleToEightDigits) {
  EXPECT_EQ(frame_file_name("N_", 42), "N_00000042.png");
  EXPECT_EQ(frame_file_name("", 0), "00000000.png");
  EXPECT_EQ(frame_file_name("B_", 123456789012ull), "B_123456789012.png");
}

TEST(OutputPaths, UnconfinedFoldersAreUsedAsGiven) {
  EXPECT_EQ(renders_folder("", "runs", "sim").path, "runs/sim/renders");
  EXPECT_EQ(renders_folder("", "/data/x", "sim").path, "/data/x/sim/renders");
}

TEST(OutputPaths, AnOutputRootConfinesEverySession) {
  EXPECT_EQ(renders_folder("/out", "a/b", "sim").path, "/out/a/b/sim/renders");
  EXPECT_EQ(renders_folder("/out", "/out/c", "sim").path, "/out/c/sim/renders");
  EXPECT_EQ(renders_folder("/out", ".", "sim").path, "/out/sim/renders");
  for (const char* escape : {"/etc", "../x", "a/../../x", "/outside"}) {
    const RendersFolder r = renders_folder("/out", escape, "sim");
    EXPECT_FALSE(r.ok()) << escape;
    EXPECT_NE(r.error.find("outside the output root"), std::string::npos) << r.error;
  }
}

TEST(OutputPaths, SimulationNameMustBeOneFolderName) {
  for (const char* bad : {"", ".", "..", "a/b", "..\\x"}) {
    const RendersFolder r = renders_folder("", "out", bad);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error.find("simulation name"), std::string::npos) << r.error;
  }
}

}  // namespace
}  // namespace helio
