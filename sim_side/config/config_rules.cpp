#include "sim_side/config/config_rules.hpp"

#include <numbers>

#include "proto/messages.hpp"
#include "sim_side/config/alpha_peaks.hpp"
#include "sim_side/config/cadence.hpp"
#include "sim_side/config/config_schema.hpp"

namespace helio {
namespace {

std::string num(double v) { return schema::toml_float(v); }

struct Sink {
  std::vector<Diagnostic>& out;
  void error(std::string key, int line, std::string msg) {
    out.push_back({Severity::error, std::move(key), line, std::move(msg)});
  }
  void warning(std::string key, int line, std::string msg) {
    out.push_back({Severity::warning, std::move(key), line, std::move(msg)});
  }
  // A warning the run cannot ignore: see RenderImpact.
  void finding(std::string key, int line, std::string msg, RenderImpact impact) {
    warning(std::move(key), line, std::move(msg));
    out.back().impact = impact;
  }
};

// Returns false (with a warning) when the scene cannot be rendered in this run.
bool resolve_scene(SceneConfig& s, const std::string& path, const SimulationConfig& sim,
                   const KeyLines& lines, Sink& sink) {
  const std::string field = path + ".field";
  // Missing or mistyped: the reader has already said so.
  if (!lines.given(field)) return false;
  const int field_line = lines.at(field, s.line);
  const FieldParse parsed = parse_field(s.field, sim.engine);
  if (!parsed.request) {
    sink.finding(field, field_line, "cannot be drawn: " + parsed.error, RenderImpact::refuses);
    return false;
  }
  s.request = *parsed.request;
  // Without [[particles.species]] tables the file does not say which ids exist.
  if (sim.n_species > 0)
    for (int id : s.request.species)
      if (id > sim.n_species) {
        sink.finding(field, field_line,
                     "scene skipped: species " + std::to_string(id) + " does not exist (the file "
                     "declares " + std::to_string(sim.n_species) + " [[particles.species]])",
                     RenderImpact::skips);
        return false;
      }
  if (!lines.given(path + ".prefix")) s.prefix = s.field + "_";
  if (!lines.given(path + ".label")) s.label = s.field;

  // The bands join the ramp here, once, so every reader of the ramp sees them; without an
  // alpha of its own the scene is transparent but for them.
  if (!s.alpha_peaks.empty() && !lines.bad(path + ".alpha") && !lines.bad(path + ".alpha_peaks")) {
    const std::vector<AlphaPoint> base = lines.given(path + ".alpha") ? s.alpha : std::vector<AlphaPoint>{};
    s.alpha = alpha_envelope(base, s.alpha_peaks);
  }

  // A field-lines-only scene samples no scalar, so its value range is unused.
  if (s.request.quantity == Quantity::FieldLines) return true;
  const std::string min = path + ".min", max = path + ".max", log = path + ".log", range = path + ".range";
  if (lines.bad(min) || lines.bad(max) || lines.bad(log) || lines.bad(range)) return true;
  // Each end the file leaves out comes from the data; range = "auto" takes both from it and
  // "fixed" neither (the old defaults 0 and 1 for an end not given).
  s.auto_min = s.range == "auto" || (s.range.empty() && !lines.given(min));
  s.auto_max = s.range == "auto" || (s.range.empty() && !lines.given(max));
  if (s.range == "auto")
    for (const std::string& end : {min, max})
      if (lines.given(end))
        sink.warning(end, lines.at(end), "ignored: range = \"auto\" takes both ends from the data");
  if (!s.auto_min && !s.auto_max)
    for (const char* k : {".range_policy", ".range_percentiles"})
      if (lines.given(path + k))
        sink.warning(path + k, lines.at(path + k), "ignored: min and max are both fixed");
  if (s.log && s.auto_min && !s.auto_max && s.max <= 0)
    sink.error(max, lines.at(max, lines.at(log, s.line)),
               "log = true needs max > 0, got " + num(s.max) + " (min comes from the positive values)");
  // What an automatic end or an unused policy holds is no setting: the defaults, so that a
  // configuration reads alike however it was written (and to_toml, which leaves them out).
  const SceneConfig defaults = schema::default_scene();
  if (s.auto_min) s.min = defaults.min;
  if (s.auto_max) s.max = defaults.max;
  if (!s.auto_min && !s.auto_max) {
    s.range_policy = defaults.range_policy;
    s.range_percentiles.reset();
  }
  if (s.log && !s.auto_min && s.min <= 0)
    sink.error(min, lines.at(min, lines.at(log, s.line)),
               "log = true needs min > 0, got " + num(s.min));
  if (!s.auto_min && !s.auto_max && s.min >= s.max)
    sink.error(max, lines.at(max, lines.at(min, s.line)),
               "min (" + num(s.min) + ") must be less than max (" + num(s.max) + ")");
  return true;
}

void check_square(const RenderConfig& r, const std::string& key, int line, Sink& sink) {
  if (r.width == r.height) return;
  sink.error(key, line,
             "needs a square frame, but render.width = " + std::to_string(r.width) +
                 " and render.height = " + std::to_string(r.height) +
                 "; set render.resolution or make them equal");
}

}  // namespace

void resolve_simulation(SimulationConfig& sim, const KeyLines& lines,
                        std::vector<Diagnostic>& diagnostics) {
  Sink sink{diagnostics};
  GridConfig& g = sim.grid;
  if (lines.bad("grid.extent") || lines.bad("grid.resolution")) return;
  if (g.extent.empty()) return;
  // Spherical grids may give the radial range only: the polar (and azimuthal) range is the
  // whole sphere.
  if (is_spherical_type(g.metric) && g.extent.size() == 1 && g.dim() >= 2) {
    g.extent.push_back({0.0, std::numbers::pi});
    if (g.dim() == 3) g.extent.push_back({0.0, 2.0 * std::numbers::pi});
  }
  const int line = lines.at("grid.extent");
  if (g.dim() == 0)
    sink.error("grid.extent", line, "is given without grid.resolution");
  else if (static_cast<int>(g.extent.size()) != g.dim())
    sink.error("grid.extent", line,
               "has " + std::to_string(g.extent.size()) + " [lo, hi] pairs but grid.resolution " +
                   "has " + std::to_string(g.dim()) + " axes" +
                   (is_spherical_type(g.metric) ? " (a spherical grid may also give r alone)" : ""));
}

void resolve_render(Config& config, const KeyLines& lines, std::vector<Diagnostic>& diagnostics) {
  Sink sink{diagnostics};
  RenderConfig& r = config.render;
  const SimulationConfig& sim = config.simulation;
  const int dim = sim.grid.dim();

  if (r.resolution > 0) r.width = r.height = r.resolution;
  r.compositor.mode_set = lines.given("render.compositor.mode");

  // The wire carries at most kMaxScenes per session; more could never be sent.
  if (r.scenes.size() > proto::kMaxScenes)
    sink.error("render.scene[" + std::to_string(proto::kMaxScenes) + "]", r.scenes[proto::kMaxScenes].line,
               "one scene too many: a run renders at most " + std::to_string(proto::kMaxScenes) + " scenes (" +
                   std::to_string(r.scenes.size()) + " given)");
  if (r.enable && r.scenes.empty())
    sink.finding("render.enable", lines.at("render.enable"),
                 "is true but the file has no [[render.scene]]: nothing will be rendered", RenderImpact::refuses);
  // Either cadence, not both: the step interval wins, so the time interval would be ignored.
  if (r.interval > 0 && r.interval_time > 0)
    sink.warning("render.interval_time", lines.at("render.interval_time"),
                 "ignored: render.interval = " + std::to_string(r.interval) +
                     " sets the cadence (give one of render.interval and render.interval_time)");

  if (r.volume.shading && r.volume.preintegrate)
    sink.warning("render.volume.shading", lines.at("render.volume.shading"),
                 "ignored with render.volume.preintegrate = true: pre-integrated segments are not shaded");
  else if (r.volume.shading && r.camera.mode == CameraMode::dome)
    sink.warning("render.volume.shading", lines.at("render.volume.shading"),
                 "ignored by the dome camera: its march is not shaded");

  std::vector<SceneConfig> kept;
  for (std::size_t i = 0; i < r.scenes.size(); ++i) {
    SceneConfig& s = r.scenes[i];
    if (resolve_scene(s, "render.scene[" + std::to_string(i) + "]", sim, lines, sink))
      kept.push_back(std::move(s));
  }
  r.scenes = std::move(kept);

  const FieldLinesConfig& fl = r.fieldlines;
  if (fl.log && fl.min < fl.max && fl.min <= 0 && !lines.bad("render.fieldlines.min"))
    sink.error("render.fieldlines.min",
               lines.at("render.fieldlines.min", lines.at("render.fieldlines.log")),
               "log = true with a fixed range (min < max) needs min > 0, got " + num(fl.min));

  // The 2D dome is ignored in 3D and the camera in 2D, so each is checked where it applies
  // (both when the grid is not known).
  if (r.dome.enable) {
    const int line = lines.at("render.dome.enable");
    if (dim == 3)
      sink.warning("render.dome.enable", line,
                   "the 2D dome is ignored in 3D; use render.camera.mode = \"dome\"");
    else
      check_square(r, "render.dome.enable", line, sink);
  }
  if (r.camera.mode == CameraMode::dome && (dim == 0 || dim == 3))
    check_square(r, "render.camera.mode", lines.at("render.camera.mode"), sink);
  if (r.fit_frame && (dim == 3 || (dim == 2 && r.dome.enable)))
    sink.warning("render.fit_frame", lines.at("render.fit_frame"),
                 dim == 3 ? "applies to 2D slices only; a 3D frame is render.width x height"
                          : "is ignored with render.dome.enable: a dome master stays square");

  const auto& velocity = r.moving_view.velocity;
  if (!velocity.empty() && dim >= 2 && static_cast<int>(velocity.size()) != dim)
    sink.error("render.moving_view.velocity", lines.at("render.moving_view.velocity"),
               "has " + std::to_string(velocity.size()) + " components but the grid is " +
                   std::to_string(dim) + "D");

  if (r.enable && (dim == 1 || (dim == 3 && is_spherical_type(sim.grid.metric))))
    sink.finding("render.enable", lines.at("render.enable"),
                 "nothing is rendered for a " + std::to_string(dim) + "D " +
                     (dim == 1 ? "grid" : "non-Cartesian grid") + " (volumes need 3D Minkowski, slices 2D)",
                 RenderImpact::skips);

  std::string cadence_warning;
  resolve_cadence(config, &cadence_warning);
  if (!cadence_warning.empty())
    sink.finding("render.interval", lines.at("render.enable"), cadence_warning, RenderImpact::refuses);
}

}  // namespace helio
