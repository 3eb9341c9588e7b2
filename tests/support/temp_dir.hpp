#pragma once
// Test-only helper (header, so no library picks it up): a fresh folder under HELIO_TEST_TMP
// (set by ctest) or <build>/test-tmp, removed with everything in it when the test ends. It is
// under tests/ because tests of every folder use it, proto's included, and proto may depend
// on no other library folder.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace helio::testing {

class TempDir {
 public:
  TempDir() {
    const char* env = std::getenv("HELIO_TEST_TMP");
    const std::filesystem::path base = env && *env ? env : HELIO_BINARY_DIR "/test-tmp";
    std::filesystem::create_directories(base);
    std::string templ = (base / "helio-XXXXXX").string();
    if (::mkdtemp(templ.data())) path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  bool ok() const { return !path_.empty(); }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Names of everything in the folder, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::string path_;
};

}  // namespace helio::testing
