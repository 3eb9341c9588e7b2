// Replays the configuration fuzzer's committed corpus (sim_side/config/fuzz/corpus: the seeds and any
// input a fuzzing run kept or found) and the example configurations through the invariants the
// fuzzer checks (sim_side/config/fuzz/config_invariants.hpp), in the normal build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim_side/config/fuzz/config_invariants.hpp"

namespace helio {
namespace {

namespace fs = std::filesystem;

std::size_t replay(const fs::path& dir, const std::string& extension = "") {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    if (!extension.empty() && entry.path().extension() != extension) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(fuzz::config_invariant_violation(text.str()), "") << entry.path();
    ++n;
  }
  return n;
}

TEST(ConfigFuzzCorpus, ReplaysThroughTheInvariants) {
  EXPECT_GE(replay(fs::path(HELIO_SOURCE_DIR) / "sim_side" / "config" / "fuzz" / "corpus"), 5u);
  EXPECT_GE(replay(fs::path(HELIO_SOURCE_DIR) / "examples", ".toml"), 5u);
}

// The invariants catch what they claim to: text that loads but could not be sent.
TEST(ConfigFuzzCorpus, InvariantsHoldForValidAndBrokenInput) {
  EXPECT_EQ(fuzz::config_invariant_violation("[render]\nenable = true\ninterval = 1\n[[render.scene]]\nfield = \"N\"\n"), "");
  EXPECT_EQ(fuzz::config_invariant_violation("[render\n"), "");      // rejected with a message: fine
  EXPECT_EQ(fuzz::config_invariant_violation("\xff\xfe\x00garbage"), "");
  EXPECT_EQ(fuzz::config_invariant_violation("[[render.scene]]\nfield = \"N\"\nlabel = \"a\\u0000b\"\n"), "");
}

}  // namespace
}  // namespace helio
