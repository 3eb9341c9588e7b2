#pragma once
// What must hold for any text given to the configuration loader, shared by the libFuzzer
// target (config_fuzzer.cpp) and the corpus replay in the normal build
// (sim_side/config/config_fuzz_corpus_test.cpp), so the replay checks exactly what the fuzzer did:
//  - loading never throws, and every diagnostic says something;
//  - a configuration that loads writes out (to_toml) as one that loads to the same text;
//  - what a loaded configuration puts in the session message is accepted by the wire format,
//    so no run can start that the compositor would refuse.
#include <string>

#include "proto/messages.hpp"
#include "sim_side/config/config.hpp"

namespace helio::fuzz {

// "" when every invariant holds, else what broke.
inline std::string config_invariant_violation(const std::string& text) {
  const LoadResult r = load_config_string(text, "fuzz.toml");
  for (const Diagnostic& d : r.diagnostics)
    if (d.message.empty()) return "a diagnostic without a message (key \"" + d.key + "\")";
  if (!r.ok()) return {};
  const std::string written = to_toml(r.config);
  const LoadResult back = load_config_string(written, "written.toml");
  if (!back.ok()) {
    std::string first;
    for (const Diagnostic& d : back.diagnostics)
      if (d.severity == Severity::error && first.empty()) first = format(d, "written.toml");
    return "the written configuration does not load: " + first;
  }
  if (to_toml(back.config) != written) return "to_toml of the reloaded configuration differs";

  const RenderConfig& rc = r.config.render;
  proto::SessionBegin s;
  s.session_id = 1;
  s.simulation_name = r.config.simulation.name;
  s.output_folder.assign(1, '.');  // not = ".": GCC 12 warns falsely (-Wrestrict) on that
  s.region_width = s.canvas_width = static_cast<std::uint32_t>(rc.width);
  s.region_height = s.canvas_height = static_cast<std::uint32_t>(rc.height);
  s.background = {static_cast<float>(rc.background[0]), static_cast<float>(rc.background[1]),
                  static_cast<float>(rc.background[2])};
  s.frame_timeout_s = rc.compositor.frame_timeout;
  for (const SceneConfig& sc : rc.scenes) {
    proto::SceneInfo info;
    info.prefix = sc.prefix;
    info.label = sc.label;
    info.field = sc.field;
    info.min = sc.min;
    info.max = sc.max;
    info.log = sc.log;
    info.colormap = sc.colormap;
    s.scenes.push_back(std::move(info));
  }
  const proto::EncodeResult e = proto::encode(s, proto::SessionToken{});
  if (!e.ok()) return "a loaded configuration makes a session the wire refuses: " + e.error;
  return {};
}

}  // namespace helio::fuzz
