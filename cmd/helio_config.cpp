// helio-config: checks a simulation TOML the way the renderer will read it, prints the resolved
// configuration, and prints the key reference (also as Markdown for docs/CONFIG.md).
#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "sim_side/config/cadence.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/frame/startup_check.hpp"

namespace {

constexpr const char* kUsage =
    "usage: helio-config check FILE.toml      report problems (exit 1 on any error)\n"
    "       helio-config show FILE.toml       print the resolved configuration as TOML\n"
    "       helio-config reference [--markdown]  list every key with type, default, range\n";

int usage() {
  std::fputs(kUsage, stderr);
  return 2;
}

struct Counts {
  int errors = 0, warnings = 0;
};

Counts print_diagnostics(const std::vector<helio::Diagnostic>& diagnostics, const std::string& file, FILE* out) {
  Counts c;
  for (const helio::Diagnostic& d : diagnostics) {
    std::fprintf(out, "%s\n", helio::format(d, file).c_str());
    if (d.severity == helio::Severity::error) ++c.errors;
    if (d.severity == helio::Severity::warning) ++c.warnings;
  }
  return c;
}

std::string plural(int n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// The loader's diagnostics and what the renderer would refuse or skip at its start, in file
// order. Whatever would make a run draw less than the file asks for is an error here, even
// where the run itself only warns (a scene skipped by the spec's rule).
std::vector<helio::Diagnostic> check_diagnostics(const helio::LoadResult& result) {
  std::vector<helio::Diagnostic> all;
  for (const helio::Diagnostic& d : result.diagnostics)
    if (d.impact == helio::RenderImpact::none || !result.ok()) all.push_back(d);
  if (result.ok())
    for (const helio::Diagnostic& d : helio::startup_problems(helio::with_fitted_frame(result.config)))
      all.push_back(d);  // as the renderer checks it
  for (helio::Diagnostic& d : all)
    if (d.impact != helio::RenderImpact::none) d.severity = helio::Severity::error;
  helio::sort_by_line(all);
  return all;
}

int check(const std::string& file) {
  const helio::LoadResult result = helio::load_config_file(file);
  const Counts c = print_diagnostics(check_diagnostics(result), file, stdout);
  const helio::RenderConfig& r = result.config.render;
  if (c.errors > 0)
    std::printf("%s: %s, %s\n", file.c_str(), plural(c.errors, "error").c_str(),
                plural(c.warnings, "warning").c_str());
  else {
    // What a run will do, as the warnings above say it: on only with a cadence and a scene.
    const bool cadence = helio::resolve_cadence(result.config, nullptr).active();
    const std::string state = !r.enable       ? "rendering off"
                              : !cadence      ? "rendering off (no cadence)"
                              : r.scenes.empty() ? "rendering on, but no scene to draw"
                                                 : "rendering on, " + plural(static_cast<int>(r.scenes.size()), "scene");
    std::printf("%s: ok, %s; %s\n", file.c_str(), plural(c.warnings, "warning").c_str(), state.c_str());
  }
  return c.errors > 0 ? 1 : 0;
}

int show(const std::string& file) {
  const helio::LoadResult result = helio::load_config_file(file);
  print_diagnostics(result.diagnostics, file, stderr);
  if (!result.ok()) return 1;
  std::fputs(helio::to_toml(result.config).c_str(), stdout);
  return 0;
}

// Markdown cells must not break the table; outside code spans, <name> would read as HTML.
std::string cell(const std::string& s, bool code) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else if (!code && c == '<') out += "&lt;";
    else if (!code && c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

void print_reference_table(const std::vector<helio::KeyInfo>& rows) {
  // Plain text: the keys of one table aligned under its header, named relative to it.
  std::size_t width[4] = {0, 0, 0, 0};
  std::vector<std::string> names;
  for (const helio::KeyInfo& k : rows) {
    names.push_back(k.key.substr(k.key.rfind('.') + 1));
    const std::size_t sizes[4] = {names.back().size(), k.type.size(), k.default_value.size(),
                                  k.range.size()};
    for (int i = 0; i < 4; ++i) width[i] = std::max(width[i], std::min<std::size_t>(sizes[i], 26));
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const helio::KeyInfo& k = rows[i];
    std::printf("  %-*s  %-*s  %-*s  %-*s  %s\n", static_cast<int>(width[0]), names[i].c_str(),
                static_cast<int>(width[1]), k.type.c_str(), static_cast<int>(width[2]),
                k.default_value.c_str(), static_cast<int>(width[3]), k.range.c_str(),
                k.meaning.c_str());
  }
}

int reference(bool markdown) {
  const auto& keys = helio::key_reference();
  if (markdown) {
    std::puts("| key | type | default | range | meaning |");
    std::puts("|---|---|---|---|---|");
    for (const helio::KeyInfo& k : keys) {
      std::string def = cell(k.default_value, true);
      if (!def.empty()) def.insert(def.begin(), '`'), def.push_back('`');
      std::printf("| `%s` | %s | %s | %s | %s |\n", cell(k.key, true).c_str(),
                  cell(k.type, false).c_str(), def.c_str(), cell(k.range, false).c_str(),
                  cell(k.meaning, false).c_str());
    }
    return 0;
  }
  std::puts("columns: key, type, default, range, meaning");
  std::vector<helio::KeyInfo> rows;
  for (const helio::KeyInfo& k : keys) {
    const bool table = k.type == "table", array = k.type == "array of tables";
    if (!table && !array) {
      rows.push_back(k);
      continue;
    }
    print_reference_table(rows);
    rows.clear();
    std::printf("\n%s%s%s  %s\n", array ? "[[" : "[", k.key.c_str(), array ? "]]" : "]",
                k.meaning.c_str());
  }
  print_reference_table(rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "check") return check(args[1]);
  if (args.size() == 2 && args[0] == "show") return show(args[1]);
  if (!args.empty() && args[0] == "reference") {
    if (args.size() == 1) return reference(false);
    if (args.size() == 2 && args[1] == "--markdown") return reference(true);
  }
  return usage();
}
