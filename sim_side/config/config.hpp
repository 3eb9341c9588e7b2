#pragma once
// The resolved `[render]` configuration: every key of the reference with its default filled
// in, validated, plus what the renderer needs from the simulation's own tables
// (`[simulation]`, `[grid]`, `[grid.metric]`, `[output]`, `[[particles.species]]`).
// Loading never throws for user mistakes: it returns diagnostics naming the key and line.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim_side/config/field_request.hpp"

namespace helio {

enum class Metric { minkowski, spherical, qspherical, kerr_schild, qkerr_schild, kerr_schild_0 };
// The metrics as written in [grid.metric], in enumerator order: the one list of their names.
inline constexpr std::array<const char*, 6> kMetricNames = {"minkowski",   "spherical",    "qspherical",
                                                            "kerr_schild", "qkerr_schild", "kerr_schild_0"};
inline const char* metric_name(Metric m) { return kMetricNames[static_cast<std::size_t>(m)]; }
// Every metric but minkowski has axes r, theta (, phi).
inline bool is_spherical_type(Metric m) { return m != Metric::minkowski; }
enum class CameraMode { orthographic, perspective, dome };
enum class DomeProjection { equidistant, gnomonic, stereographic, orthographic };
enum class CompositorMode { external, embedded };
enum class WireFormat { rgba8, rgba16f };
enum class VectorField { B, E, J };
// How a scene's automatic range follows the data from frame to frame (frame/auto_range.hpp).
enum class RangePolicy { frame, grow, first };

struct AlphaPoint {
  double position = 0;  // in [0, 1] along the mapped value range
  double alpha = 0;     // opacity of one reference step ds0, in [0, 1]
  bool operator==(const AlphaPoint&) const = default;
};

// A band of opacity around one value, for shells and filaments that show through each other:
// `opacity` at `position` (on the same [0, 1] scale as the ramp), falling linearly to 0 at
// position ± width. The loader folds the bands into the scene's ramp (their upper envelope).
struct AlphaPeak {
  double position = 0, width = 0, opacity = 0;
  bool operator==(const AlphaPeak&) const = default;
};

enum class Severity { info, warning, error };

// What a finding under [render] does to a run (frame/startup_check.hpp): helio-config check
// fails every finding that has an impact, and the renderer refuses to start on `refuses`;
// on `skips` it warns and goes on, as the spec rules (a scene with an unknown species id is
// skipped, a grid that cannot be rendered draws nothing).
enum class RenderImpact { none, refuses, skips };

struct Diagnostic {
  Severity severity = Severity::error;
  std::string key;  // full key path, e.g. "render.scene[1].colormap"
  int line = 0;     // 1-based TOML line, 0 when unknown
  std::string message;
  int column = 0;   // 1-based, for syntax errors; 0 when unknown
  RenderImpact impact = RenderImpact::none;
  bool operator==(const Diagnostic&) const = default;
};

// The loader's findings that keep a run from drawing what its [render] table asks for (an
// unknown key, a scene skipped, no cadence), carried with the configuration so the renderer
// can refuse to start on them wherever the file was read. Not part of the configuration's
// value: two configurations that read alike compare equal whatever their files' mistakes.
struct RenderFindings {
  std::vector<Diagnostic> list;
  bool operator==(const RenderFindings&) const { return true; }
};

struct SceneConfig {
  std::string field;     // as written
  FieldRequest request;  // parsed
  std::string prefix;    // default "<field>_"
  std::string label;     // default "<field>"
  double min = 0.0;
  double max = 1.0;
  // The ends the file leaves out (or all, with range = "auto") come from the data each frame,
  // reduced over every rank; min / max above hold the fixed ends only.
  bool auto_min = false, auto_max = false;
  std::string range;  // as written: "", "auto" or "fixed"
  RangePolicy range_policy = RangePolicy::grow;
  std::optional<std::array<double, 2>> range_percentiles;  // unset: the whole range [0, 100]
  bool log = false;
  std::string colormap = "viridis";  // canonical name, without the "cmr." prefix
  std::vector<AlphaPoint> alpha;     // default ramp when absent; the peaks folded in
  std::vector<AlphaPeak> alpha_peaks;  // as written
  std::vector<double> colorbar_ticks;  // empty = automatic
  bool fieldlines = false;
  int line = 0;  // TOML line of the [[render.scene]] table, for later messages
  int index = -1;  // its place among the file's [[render.scene]] tables, for later messages
  bool operator==(const SceneConfig&) const = default;
};

struct ExtentConfig {
  std::array<std::optional<std::array<double, 2>>, 3> axis;  // x1, x2, x3; unset = full extent
  bool operator==(const ExtentConfig&) const = default;
};

struct MovingViewConfig {
  std::vector<double> velocity;  // empty = static; else size 2 or 3
  double start_time = 0.0;
  bool operator==(const MovingViewConfig&) const = default;
};

struct VolumeConfig {
  int samples = 400;
  double step_size = 0.0;  // 0 = derived from samples
  double early_term_alpha = 0.99;
  bool preintegrate = false;
  // Headlight Blinn-Phong shading from the field's gradient (kernels/shade.cl).
  bool shading = false;
  double ambient = 0.1, diffuse = 0.7, specular = 0.2, shininess = 10.0;
  bool operator==(const VolumeConfig&) const = default;
};

struct CameraConfig {
  CameraMode mode = CameraMode::orthographic;
  std::optional<std::array<double, 3>> position;  // unset = mode's default
  std::optional<std::array<double, 3>> look_at;
  std::optional<std::array<double, 3>> up;
  double fov = 35.0;
  std::optional<double> ortho_height;
  double dome_fov = 180.0;
  std::optional<double> dome_radius;  // unset = half the shortest box side; 0 = no clip
  bool operator==(const CameraConfig&) const = default;
};

struct FieldLinesConfig {
  bool enable = false;  // also implied by any scene using field lines
  VectorField field = VectorField::B;
  int bin = 4;
  double seed_px = 8.0;
  double tube_px = 2.0;
  std::string colormap = "inferno";
  std::optional<std::array<double, 3>> color;  // monochrome lines when set
  bool log = false;
  double min = 0.0, max = 0.0;  // min >= max: automatic from the lines
  RangePolicy range_policy = RangePolicy::grow;  // how that automatic range follows the frames
  double step_frac = 0.5;
  int max_steps = 4000;
  double max_length = 3.0;
  int seed_max = 4096;
  int levels = 16;  // 2D Cartesian flux contours
  bool operator==(const FieldLinesConfig&) const = default;
};

struct DomeConfig {
  bool enable = false;
  double fov = 180.0;
  std::optional<double> radius;
  std::optional<std::array<double, 2>> center;
  DomeProjection projection = DomeProjection::equidistant;
  bool operator==(const DomeConfig&) const = default;
};

struct CompositorConfig {
  std::string endpoint;  // empty = contact file / HELIO_COMPOSITOR / embedded
  CompositorMode mode = CompositorMode::embedded;
  bool mode_set = false;  // mode given explicitly (otherwise embedded only without endpoint)
  double frame_timeout = 30.0;  // seconds
  std::string server_key, client_key;
  bool operator==(const CompositorConfig&) const = default;
};

struct RenderConfig {
  bool enable = false;
  std::uint64_t interval = 0;   // steps; 0 = use interval_time
  double interval_time = -1.0;  // < 0 = use interval
  int width = 1024, height = 1024;  // after `resolution` is applied
  int resolution = 0;
  std::array<double, 3> background{0.0, 0.0, 0.0};
  bool colorbar = true;
  bool colorbar_outside = true;
  bool colorbar_nice_ticks = false;  // linear colorbars: round 1-2-5 ticks instead of five even ones
  int n_lut = 256;
  bool mirror = true;
  // 2D slices: shrink the frame to the data window's aspect (within width x height) instead
  // of widening the window to the frame's, so no canvas is left empty.
  bool fit_frame = false;
  bool axes = false;
  std::array<std::string, 3> axis_labels{"x", "y", "z"};
  int axis_ticks = 5;
  double spine_width = 2.0;
  bool time_label = false;
  std::string device = "auto";
  int device_threads = 0;  // compute units the device may use (a sub-device); 0: all
  // rgba16f: rgba8 tiles add up to more than 1 LSB from 4 subdomains along a ray
  // (docs/PERFORMANCE.md, "Speed against accuracy: volume").
  WireFormat wire = WireFormat::rgba16f;
  ExtentConfig extent;
  MovingViewConfig moving_view;
  VolumeConfig volume;
  CameraConfig camera;
  FieldLinesConfig fieldlines;
  DomeConfig dome;
  CompositorConfig compositor;
  std::vector<SceneConfig> scenes;
  RenderFindings findings;

  bool fieldlines_needed() const;  // enable, or any scene asks for them
  bool operator==(const RenderConfig&) const = default;
};

struct GridConfig {
  std::vector<std::int64_t> resolution;        // cells per axis; its size is the dimension
  std::vector<std::array<double, 2>> extent;   // physical [lo, hi] per axis (r, theta for spherical)
  Metric metric = Metric::minkowski;
  double qsph_r0 = 0.0, qsph_h = 0.0;  // quasi-spherical parameters
  double ks_a = 0.0;                   // Kerr spin
  int dim() const { return static_cast<int>(resolution.size()); }
  bool operator==(const GridConfig&) const = default;
};

struct SimulationConfig {
  std::string name = "heliograph";
  Engine engine = Engine::srpic;
  GridConfig grid;
  int n_species = 0;  // [[particles.species]] count; species suffixes must be in 1..n_species
  // [output] cadence, the fall-back when [render] sets neither interval nor interval_time.
  std::uint64_t output_interval = 0;
  double output_interval_time = -1.0;
  bool operator==(const SimulationConfig&) const = default;
};


// A diagnostic naming `key`, its line unknown (the checks after loading see values, not text).
inline Diagnostic make_diagnostic(Severity severity, std::string key, std::string message) {
  return Diagnostic{severity, std::move(key), 0, std::move(message)};
}
inline Diagnostic error_at(std::string key, std::string message) {
  return make_diagnostic(Severity::error, std::move(key), std::move(message));
}

struct Config {
  SimulationConfig simulation;
  RenderConfig render;
  bool operator==(const Config&) const = default;
};

struct LoadResult {
  Config config;
  std::vector<Diagnostic> diagnostics;
  bool ok() const;  // no error-severity diagnostic
};

// Parses a whole simulation TOML (file or text). Never throws on bad input: syntax errors,
// wrong types, ranges and enums all end up in diagnostics. Scenes that cannot be rendered
// (unknown field, bad species) are dropped with a warning rather than failing the run.
LoadResult load_config_file(const std::string& path);
LoadResult load_config_string(const std::string& toml_text, const std::string& source_name = "<string>");

// "file.toml:12: error: render.width: ..." in the usual compiler style.
std::string format(const Diagnostic& d, const std::string& source_name);

// File order, which reads best; diagnostics without a line (cross-key summaries) go last.
void sort_by_line(std::vector<Diagnostic>& diagnostics);

// The resolved configuration as TOML, every default filled in (helio-config show).
std::string to_toml(const Config& config);

// One entry of the key reference (helio-config reference, docs/CONFIG.md).
struct KeyInfo {
  std::string key;          // "render.volume.samples"
  std::string type;         // "int", "float", "bool", "string", "array<float> [size 3]", ...
  std::string default_value;
  std::string range;        // "> 0", "[0, 1]", enum list, or empty
  std::string meaning;
};
const std::vector<KeyInfo>& key_reference();

}  // namespace helio
