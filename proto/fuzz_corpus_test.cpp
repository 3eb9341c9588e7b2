// Replays the committed fuzz corpus (proto/fuzz/corpus) through the decoder in the normal
// build: every file must decode without crashing; the seed files must match the samples
// they were made from (a wire change without a regenerated corpus fails here).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "proto/fuzz/sample_messages.hpp"
#include "proto/messages.hpp"

namespace helio::proto {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzCorpus, ReplaysThroughTheDecoder) {
  const fs::path dir = fs::path(HELIO_SOURCE_DIR) / "proto" / "fuzz" / "corpus";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  std::map<std::string, Message> seeds;
  for (auto& [name, msg] : samples::all()) seeds.emplace(name + ".bin", msg);
  std::set<std::string> seen;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const auto bytes = read_file(entry.path());
    const DecodeResult r = decode(bytes, samples::token());
    const auto seed = seeds.find(name);
    if (seed == seeds.end()) {  // a reproducer or other kept input: must only not crash
      if (const auto* e = std::get_if<DecodeError>(&r)) {
        EXPECT_FALSE(e->message.empty()) << name;
      }
      continue;
    }
    seen.insert(name);
    const auto* e = std::get_if<DecodeError>(&r);
    ASSERT_EQ(e, nullptr) << name << ": " << e->message;
    EXPECT_EQ(encode(seed->second, samples::token()).bytes, bytes)
        << name << " is stale: regenerate with proto_make_corpus proto/fuzz/corpus";
  }
  for (const auto& [name, msg] : seeds) EXPECT_TRUE(seen.count(name)) << name << " missing from " << dir;
}

}  // namespace
}  // namespace helio::proto
