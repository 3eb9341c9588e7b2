#include "sim_side/color/colormap.hpp"

#include <algorithm>
#include <cstddef>

namespace helio {

const Colormap* find_colormap(std::string_view name) {
  constexpr std::string_view prefix = "cmr.";
  const bool prefixed = name.starts_with(prefix);
  if (prefixed) name.remove_prefix(prefix.size());
  for (const Colormap& map : builtin_colormaps()) {
    if (map.name != name) continue;
    // "cmr." names CMasher's maps only; "cmr.viridis" is not a CMasher map.
    if (prefixed && !map.cmasher) return nullptr;
    return &map;
  }
  return nullptr;
}

std::vector<std::string> colormap_names() {
  std::vector<std::string> names;
  for (const Colormap& map : builtin_colormaps()) names.emplace_back(map.name);
  return names;
}

std::string colormap_names_joined() {
  std::string joined;
  for (const Colormap& map : builtin_colormaps()) {
    if (!joined.empty()) joined += ", ";
    joined += map.name;
  }
  return joined;
}

Rgb evaluate(const Colormap& map, double t) {
  const std::span<const Rgb> e = map.entries;
  if (e.empty()) return {};
  if (e.size() == 1) return e[0];
  // Written so that NaN fails both tests and lands on 0.
  if (!(t > 0.0)) return e.front();
  if (!(t < 1.0)) return e.back();
  const double x = t * static_cast<double>(e.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), e.size() - 2);
  const double f = x - static_cast<double>(i);
  const Rgb& a = e[i];
  const Rgb& b = e[i + 1];
  auto lerp = [f](float u, float v) { return static_cast<float>(u + (v - u) * f); };
  return {lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b)};
}

}  // namespace helio
