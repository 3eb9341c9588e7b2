#include "sim_side/frame/startup_check.hpp"

#include <algorithm>
#include <map>

#include "sim_side/frame/frame_setup.hpp"

namespace helio {
namespace {

std::string scene_key(const SceneConfig& s, std::size_t kept_index) {
  return "render.scene[" + std::to_string(s.index >= 0 ? s.index : static_cast<int>(kept_index)) + "]";
}

Diagnostic problem(std::string key, int line, std::string message, RenderImpact impact) {
  Diagnostic d{Severity::error, std::move(key), line, std::move(message)};
  d.impact = impact;
  return d;
}

}  // namespace

std::vector<Diagnostic> startup_problems(const Config& config) {
  const RenderConfig& r = config.render;
  std::vector<Diagnostic> out;
  if (!r.enable) return out;
  for (Diagnostic d : r.findings.list) {
    d.severity = d.impact == RenderImpact::refuses ? Severity::error : Severity::warning;
    out.push_back(std::move(d));
  }
  // Frames are named <prefix><cycle>.png: two scenes with one prefix overwrite each other.
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < r.scenes.size(); ++i) {
    const SceneConfig& s = r.scenes[i];
    const auto [at, fresh] = first.emplace(s.prefix, i);
    if (fresh) continue;
    const SceneConfig& other = r.scenes[at->second];
    out.push_back(problem(scene_key(s, i) + ".prefix", s.line,
                          "writes the same files as " + scene_key(other, at->second) + " (prefix \"" + s.prefix +
                              "\", frames " + s.prefix + "<cycle>.png): give one of them its own prefix",
                          RenderImpact::refuses));
  }
  // The frame set-up every frame runs, at the run's start: what it refuses, every frame would.
  const FrameSetupResult f = resolve_frame_setup(config, r.moving_view.start_time);
  if (f.error) {
    Diagnostic d = *f.error;
    d.severity = Severity::error;
    d.impact = RenderImpact::refuses;
    d.message += " (every frame would fail)";
    out.push_back(std::move(d));
  }
  sort_by_line(out);
  return out;
}

bool refuses_to_start(const std::vector<Diagnostic>& problems) {
  return std::any_of(problems.begin(), problems.end(),
                     [](const Diagnostic& d) { return d.impact == RenderImpact::refuses; });
}

}  // namespace helio
