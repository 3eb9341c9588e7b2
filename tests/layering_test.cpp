// The layering of docs/ARCHITECTURE.md, checked on the source tree: every #include "<folder>/..."
// must follow an allowed edge. proto depends on nothing, sim_side and compositor on proto and
// never on each other, no library on a program, and so on. The include roots of the build
// (cmake/HelioTargets.cmake, helio_include_root) already make most forbidden includes fail to
// compile; this test also names the file and line, and covers headers no target compiles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// What each top-level folder's library or program code may include besides itself. Test code
// (*_test.cpp, fuzz/, tests/) may include anything but a program's own files.
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"proto", {}},
    {"kernels", {}},
    {"io", {}},
    {"sim_side", {"proto", "kernels"}},
    {"compositor", {"proto", "io"}},
    {"tap", {"proto", "io"}},
    {"embedded", {"proto", "io", "kernels", "sim_side", "compositor"}},
    {"api", {"proto", "kernels", "sim_side", "embedded"}},
    {"examples", {"proto", "kernels", "sim_side", "embedded"}},
    {"cmd", {"proto", "io", "kernels", "sim_side", "compositor", "tap", "embedded", "api", "examples"}},
    {"bench", {"proto", "io", "kernels", "sim_side", "compositor", "tap", "embedded", "api", "examples", "tests"}},
    {"tests", {"proto", "io", "kernels", "sim_side", "compositor", "tap", "embedded", "api", "examples"}},
};
const std::set<std::string> kPrograms = {"cmd", "bench"};

bool is_test_code(const fs::path& rel) {
  const std::string s = rel.generic_string();
  return s.rfind("tests/", 0) == 0 || s.find("/fuzz/") != std::string::npos ||
         rel.filename().string().ends_with("_test.cpp");
}

struct Violation {
  std::string where, include;
};

// The forbidden includes in the tree under `root`.
std::vector<Violation> violations(const fs::path& root) {
  static const std::regex include_line(R"re(^\s*#\s*include\s*"([a-z_]+)/[^"]*")re");
  std::vector<Violation> out;
  for (const auto& [folder, allowed] : kAllowed) {
    if (!fs::is_directory(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".cl")) continue;
      const fs::path rel = fs::relative(entry.path(), root);
      const bool test = is_test_code(rel);
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        std::smatch m;
        if (!std::regex_search(line, m, include_line)) continue;
        const std::string target = m[1];
        if (target == folder || !kAllowed.count(target)) continue;  // own folder, or not a project folder
        const bool ok = test ? !kPrograms.count(target) : allowed.count(target) > 0;
        if (!ok) out.push_back({rel.generic_string() + ":" + std::to_string(n), line});
      }
    }
  }
  return out;
}

TEST(Layering, NoIncludeCrossesAForbiddenEdge) {
  const fs::path root = HELIO_SOURCE_DIR;
  ASSERT_TRUE(fs::is_directory(root / "proto")) << root;
  for (const Violation& v : violations(root))
    ADD_FAILURE() << v.where << ": " << v.include << " crosses a forbidden edge (docs/ARCHITECTURE.md, Layering)";
}

// The checker itself finds a bad include: a proto header that includes the compositor.
TEST(Layering, TheCheckFindsABadInclude) {
  const fs::path root = fs::path(HELIO_BINARY_DIR) / "test-tmp" / "layering-probe";
  fs::remove_all(root);
  fs::create_directories(root / "proto");
  fs::create_directories(root / "sim_side" / "render");
  std::ofstream(root / "proto" / "bad.hpp") << "#pragma once\n#include \"compositor/over.hpp\"\n";
  std::ofstream(root / "sim_side" / "render" / "ok.cpp") << "#include \"proto/tile.hpp\"\n#include \"kernels/x.h\"\n";
  std::ofstream(root / "sim_side" / "render" / "bad.cpp") << "  #  include \"compositor/daemon.hpp\"\n";
  std::ofstream(root / "sim_side" / "render" / "over_test.cpp") << "#include \"compositor/over.hpp\"\n";
  const std::vector<Violation> v = violations(root);
  ASSERT_EQ(v.size(), 2u);
  std::set<std::string> where;
  for (const Violation& x : v) where.insert(x.where);
  EXPECT_TRUE(where.count("proto/bad.hpp:2"));
  EXPECT_TRUE(where.count("sim_side/render/bad.cpp:1"));
  fs::remove_all(root);
}

}  // namespace
