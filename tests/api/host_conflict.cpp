// A host program with a toml11 of its own, as Entity has (it bundles toml11 4.1; heliograph
// uses Debian's 3.7): here the host defines, under the very names heliograph's toml11
// parser uses, functions that end the program. Linked against libheliograph.so, whose toml11
// is private, heliograph must parse with its own copy and load the configuration; linked
// against the static libraries, the host's definitions win and the run ends with exit 3
// (tests/api/symbols_test.sh runs both, so the check can fail).
#include <unistd.h>

#include <cstdio>

#include "sim_side/config/config.hpp"

#define HOST_TOML(name, mangled)                                                                 \
  extern "C" [[noreturn]] void name() __asm__(mangled);                                          \
  extern "C" void name() {                                                                       \
    std::fputs("host_conflict: the host's " #name " ran inside heliograph's parser\n", stderr);  \
    _exit(3);                                                                                    \
  }

// toml::detail::parse_integer / parse_boolean / parse_string (toml11 3.7's mangled names;
// symbols_test.sh checks heliograph's library still holds them).
HOST_TOML(host_parse_integer, "_ZN4toml6detail13parse_integerB5cxx11ERNS0_8locationE")
HOST_TOML(host_parse_boolean, "_ZN4toml6detail13parse_booleanB5cxx11ERNS0_8locationE")
HOST_TOML(host_parse_string, "_ZN4toml6detail12parse_stringB5cxx11ERNS0_8locationE")

int main() {
  const helio::LoadResult r = helio::load_config_string(
      "[simulation]\nname = \"host\"\n[grid]\nresolution = [8, 6]\nextent = [[0.0, 1.0], [0.0, 1.0]]\n"
      "[render]\nenable = true\ninterval = 3\n[[render.scene]]\nfield = \"Bmag\"\nmin = 0.0\nmax = 1.0\n",
      "host");
  const bool ok = r.ok() && r.config.simulation.name == "host" && r.config.simulation.grid.resolution.size() == 2 &&
                  r.config.simulation.grid.resolution[1] == 6 && r.config.render.enable &&
                  r.config.render.interval == 3 && r.config.render.scenes.size() == 1 &&
                  r.config.render.scenes[0].field == "Bmag";
  for (const helio::Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", helio::format(d, "host").c_str());
  std::printf("host_conflict: configuration %s\n", ok ? "loaded by heliograph's own toml11" : "WRONG");
  return ok ? 0 : 1;
}
