// to_toml: the resolved configuration written back through the key table, so every key appears
// with the value in effect. Unset optional keys become comments (TOML has no null).
#include <algorithm>

#include "sim_side/config/config.hpp"
#include "sim_side/config/config_schema.hpp"

namespace helio {
namespace {

void write_keys(std::string& out, const std::vector<const schema::Key*>& keys,
                const schema::Target& target) {
  std::size_t width = 0;
  for (const schema::Key* k : keys) width = std::max(width, k->name.size());
  for (const schema::Key* k : keys) {
    const std::string name(k->name);
    const std::string pad(width - name.size(), ' ');
    if (const auto text = schema::value_text(*k, target))
      out += name + pad + " = " + *text + "\n";
    else
      out += "# " + name + pad + " : " + schema::default_text(*k) + "\n";
  }
}

}  // namespace

std::string to_toml(const Config& config) {
  Config copy = config;  // the accessors hand out mutable references
  std::string out = "# heliograph: resolved configuration, every default filled in\n";
  for (const schema::Table& t : schema::tables()) {
    const std::string path(t.path);
    const auto keys = schema::keys_of(t.path);
    if (t.path == "particles.species") {
      for (int i = 0; i < copy.simulation.n_species; ++i) out += "\n[[particles.species]]\n";
    } else if (t.path == "render.scene") {
      for (SceneConfig& s : copy.render.scenes) {
        out += "\n[[render.scene]]\n";
        write_keys(out, keys, schema::Target{&copy, &s});
      }
    } else if (!keys.empty()) {
      out += "\n[" + path + "]\n";
      write_keys(out, keys, schema::Target{&copy, nullptr});
    }
  }
  return out;
}

}  // namespace helio
