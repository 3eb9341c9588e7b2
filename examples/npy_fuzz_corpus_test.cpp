// Replays the .npy fuzzer's committed corpus (examples/fuzz/corpus) through the invariants the
// fuzzer checks (examples/fuzz/npy_invariants.hpp), in the normal build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "examples/fuzz/npy_invariants.hpp"

namespace helio::demo {
namespace {

namespace fs = std::filesystem;

TEST(NpyFuzzCorpus, ReplaysThroughTheInvariants) {
  const fs::path dir = fs::path(HELIO_SOURCE_DIR) / "examples" / "fuzz" / "corpus";
  std::size_t n = 0, accepted = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string b = bytes.str();
    EXPECT_EQ(fuzz::npy_invariant_violation(b), "") << entry.path();
    accepted += parse_npy_header(b, b.size(), "x").header.has_value();
    ++n;
  }
  EXPECT_GE(n, 10u);
  EXPECT_GE(accepted, 4u);  // the valid seeds reach the read-back comparison
}

}  // namespace
}  // namespace helio::demo
