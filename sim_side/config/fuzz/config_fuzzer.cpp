// libFuzzer entry point for the configuration loader (CMake option HELIO_FUZZ, clang only):
// any bytes as TOML text; sim_side/config/fuzz/config_invariants.hpp says what must hold.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim_side/config/fuzz/config_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string broken = helio::fuzz::config_invariant_violation(text);
  if (!broken.empty()) {
    std::fprintf(stderr, "config invariant broken: %s\n", broken.c_str());
    std::abort();
  }
  return 0;
}
