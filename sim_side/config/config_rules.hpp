#pragma once
// Rules that span several keys (log needs min > 0, the dome needs a square frame, ...) and the
// resolution of scenes (field grammar, species, per-field defaults). They run after every key
// has been read, so the order of keys in the file does not matter. Internal to sim_side.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sim_side/config/config.hpp"

namespace helio {

// What the reader saw: the line of every key path it read ("render.scene[0].min"), and the
// paths whose value was rejected (rules skip those so one mistake gives one message).
struct KeyLines {
  std::map<std::string, int> line;
  std::set<std::string> rejected;

  bool given(const std::string& path) const { return line.count(path) > 0; }
  bool bad(const std::string& path) const { return rejected.count(path) > 0; }
  int at(const std::string& path, int fallback = 0) const {
    auto it = line.find(path);
    return it == line.end() ? fallback : it->second;
  }
};

// Fills the grid defaults that depend on the metric and checks the grid against itself.
void resolve_simulation(SimulationConfig& sim, const KeyLines& lines,
                        std::vector<Diagnostic>& diagnostics);

// Applies `resolution`, resolves and filters the scenes, and checks the cross-key rules.
void resolve_render(Config& config, const KeyLines& lines, std::vector<Diagnostic>& diagnostics);

}  // namespace helio
