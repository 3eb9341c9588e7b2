// libFuzzer entry point for the demo's .npy reader (CMake option HELIO_FUZZ, clang only): any
// bytes as a .npy file; examples/fuzz/npy_invariants.hpp says what must hold.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "examples/fuzz/npy_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string broken =
      helio::fuzz::npy_invariant_violation(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!broken.empty()) {
    std::fprintf(stderr, "npy invariant broken: %s\n", broken.c_str());
    std::abort();
  }
  return 0;
}
