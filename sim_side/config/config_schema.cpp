#include "sim_side/config/config_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <utility>

#include "proto/messages.hpp"
#include "proto/tile.hpp"
#include "sim_side/color/colormap.hpp"

namespace helio::schema {
namespace {

// Accessors: a capture-less lambda returning a reference into the configuration, which converts
// to exactly one Ref<T> alternative of AnyRef.
#define HELIO_CFG(member) [](const Target& t) -> decltype(auto) { return (t.config->member); }
#define HELIO_SCENE(member) [](const Target& t) -> decltype(auto) { return (t.scene->member); }

Range gt(double lo) { return Range{lo, std::nullopt, true, false}; }
Range ge(double lo) { return Range{lo, std::nullopt, false, false}; }
Range closed(double lo, double hi) { return Range{lo, hi, false, false}; }
Range open_closed(double lo, double hi) { return Range{lo, hi, true, false}; }
Range closed_open(double lo, double hi) { return Range{lo, hi, false, true}; }
Range open(double lo, double hi) { return Range{lo, hi, true, true}; }

// The colormaps, from the generated tables (data/colormaps/*.csv is their one source).
std::vector<std::string_view> all_colormaps() {
  std::vector<std::string_view> all;
  for (const Colormap& m : builtin_colormaps()) all.push_back(m.name);
  return all;
}

std::vector<std::string_view> cmasher_colormaps() {
  std::vector<std::string_view> out;
  for (const Colormap& m : builtin_colormaps())
    if (m.cmasher) out.push_back(m.name);
  return out;
}

bool contains(const std::vector<std::string_view>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

std::string join(const std::vector<std::string_view>& list, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i) out += sep;
    out += list[i];
  }
  return out;
}

// Stores the canonical name: the "cmr." prefix is accepted on the CMasher maps only.
std::string check_colormap(std::string& value) {
  std::string_view name = value;
  const bool prefixed = name.substr(0, 4) == "cmr.";
  if (prefixed) name.remove_prefix(4);
  if (prefixed ? contains(cmasher_colormaps(), name) : contains(all_colormaps(), name)) {
    value = std::string(name);
    return {};
  }
  std::string msg = "unknown colormap \"" + value + "\"; valid: " + join(all_colormaps(), ", ");
  if (const auto cm = cmasher_colormaps(); !cm.empty())
    msg += " (the CMasher maps " + std::string(cm.front()) + " ... " + std::string(cm.back()) +
           " also with a \"cmr.\" prefix)";
  return msg;
}

bool all_digits(std::string_view s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string check_device(std::string& value) {
  if (value == "auto" || value == "cpu" || value == "gpu") return {};
  const std::size_t colon = value.find(':');
  if (colon != std::string::npos && all_digits(std::string_view(value).substr(0, colon)) &&
      all_digits(std::string_view(value).substr(colon + 1)))
    return {};
  return "unknown device \"" + value +
         "\"; valid: \"auto\", \"cpu\", \"gpu\" or \"<platform>:<device>\" with OpenCL indices "
         "(e.g. \"0:1\")";
}

// The wire format's limits, so that a configuration that loads can always be sent. A frame
// side gets half the canvas limit: the colorbar and axis margins go around it.
constexpr double kMaxFrameSide = proto::kMaxCanvasSide / 2;

// Text the compositor receives: bounded and without NUL (TOML can spell one as \u0000).
std::string check_wire_text(const std::string& value) {
  if (value.size() > proto::kMaxStringBytes)
    return "is " + std::to_string(value.size()) + " bytes long; at most " + std::to_string(proto::kMaxStringBytes);
  if (value.find('\0') != std::string::npos) return "contains a NUL character";
  return {};
}

std::string check_text(std::string& value) { return check_wire_text(value); }

// The run name is a folder of the compositor's output: one plain name.
std::string check_folder_name(std::string& value) {
  if (std::string e = check_wire_text(value); !e.empty()) return e;
  if (value.empty()) return "is empty; frames go to <name>/renders/, so it must name a folder";
  if (value == "." || value == ".." || value.find_first_of("/\\") != std::string::npos)
    return "\"" + value + "\" cannot be a folder name (frames go to <name>/renders/): no '/', '\\', '.' or '..'";
  return {};
}

// The prefix starts a file name in the renders folder.
std::string check_file_prefix(std::string& value) {
  if (std::string e = check_wire_text(value); !e.empty()) return e;
  if (value.find_first_of("/\\") != std::string::npos)
    return "\"" + value + "\" contains a path separator; the prefix starts a file name in the renders folder";
  return {};
}

bool compositor_mode_unset(const Target& t) { return !t.config->render.compositor.mode_set; }
// An automatic end has no value to write: to_toml leaves it out, so the file reads back alike.
bool scene_min_auto(const Target& t) { return t.scene->auto_min; }
bool scene_max_auto(const Target& t) { return t.scene->auto_max; }
bool scene_range_unset(const Target& t) { return t.scene->range.empty(); }
bool scene_range_fixed(const Target& t) { return !t.scene->auto_min && !t.scene->auto_max; }
// The loader folds the peaks into alpha, which to_toml writes: written too, they would fold
// again on reading (the same ramp, but not always to the last bit).
bool folded_into_alpha(const Target&) { return true; }

std::string check_range_word(std::string& value) {
  if (value == "auto" || value == "fixed") return {};
  return "\"" + value + "\" is not a range; valid: \"auto\" (both ends from the data) or \"fixed\" (min and max "
         "as given)";
}

std::vector<Key> make_keys() {
  const std::vector<std::string_view> colormaps = all_colormaps();
  return {
      // [simulation]
      {.table = "simulation", .name = "name", .ref = HELIO_CFG(simulation.name),
       .meaning = "run name; frames go to <name>/renders/", .check = check_folder_name},
      {.table = "simulation", .name = "engine", .ref = HELIO_CFG(simulation.engine),
       .meaning = "special- or general-relativistic PIC; decides which moments exist (Vt only in "
                  "grpic) and what the E slot holds (D in grpic)",
       .choices = {"srpic", "grpic"}},
      // [grid]
      {.table = "grid", .name = "resolution", .ref = HELIO_CFG(simulation.grid.resolution),
       .meaning = "cells per axis; the number of entries is the dimension of the run",
       .range = gt(0), .sizes = {1, 2, 3}, .default_text = "(from the simulation)"},
      {.table = "grid", .name = "extent", .ref = HELIO_CFG(simulation.grid.extent),
       .meaning = "physical [lo, hi] per axis; spherical metrics may give r only (theta is then "
                  "[0, pi], phi [0, 2 pi])",
       .default_text = "(from the simulation)", .increasing = true},
      // [grid.metric]
      {.table = "grid.metric", .name = "metric", .ref = HELIO_CFG(simulation.grid.metric),
       .meaning = "coordinate system; with the dimension it selects volume, flat slice or "
                  "meridional slice rendering",
       .choices = {kMetricNames.begin(), kMetricNames.end()}},
      {.table = "grid.metric", .name = "qsph_r0", .ref = HELIO_CFG(simulation.grid.qsph_r0),
       .meaning = "quasi-spherical radial offset r0"},
      {.table = "grid.metric", .name = "qsph_h", .ref = HELIO_CFG(simulation.grid.qsph_h),
       .meaning = "quasi-spherical polar stretching h"},
      {.table = "grid.metric", .name = "ks_a", .ref = HELIO_CFG(simulation.grid.ks_a),
       .meaning = "Kerr spin parameter a", .range = closed_open(0, 1)},
      // [output]
      {.table = "output", .name = "interval", .ref = HELIO_CFG(simulation.output_interval),
       .meaning = "field-output step cadence; the render cadence when [render] sets none"},
      {.table = "output", .name = "interval_time",
       .ref = HELIO_CFG(simulation.output_interval_time),
       .meaning = "field-output time cadence; the render cadence when [render] sets none"},

      // [render]
      {.table = "render", .name = "enable", .ref = HELIO_CFG(render.enable),
       .meaning = "turns in-situ rendering on"},
      {.table = "render", .name = "interval", .ref = HELIO_CFG(render.interval),
       .meaning = "render every this many steps; 0 leaves the cadence to interval_time"},
      {.table = "render", .name = "interval_time", .ref = HELIO_CFG(render.interval_time),
       .meaning = "render every this much simulation time; < 0 leaves the cadence to interval "
                  "(neither set: [output] cadence)"},
      {.table = "render", .name = "width", .ref = HELIO_CFG(render.width),
       .meaning = "frame width in pixels (the data region; an outside colorbar adds a margin)",
       .range = closed(1, kMaxFrameSide)},
      {.table = "render", .name = "height", .ref = HELIO_CFG(render.height),
       .meaning = "frame height in pixels", .range = closed(1, kMaxFrameSide)},
      {.table = "render", .name = "resolution", .ref = HELIO_CFG(render.resolution),
       .meaning = "when > 0, a square frame of this size replacing width and height",
       .range = closed(0, kMaxFrameSide)},
      {.table = "render", .name = "background", .ref = HELIO_CFG(render.background),
       .meaning = "opaque RGB behind the data, each channel in 0..1", .range = closed(0, 1),
       .sizes = {3}},
      {.table = "render", .name = "colorbar", .ref = HELIO_CFG(render.colorbar),
       .meaning = "draw a colorbar with ticks and the scene label"},
      {.table = "render", .name = "colorbar_outside", .ref = HELIO_CFG(render.colorbar_outside),
       .meaning = "place the colorbar in an extra right margin rather than over the data"},
      {.table = "render", .name = "colorbar_nice_ticks", .ref = HELIO_CFG(render.colorbar_nice_ticks),
       .meaning = "linear colorbars: ticks at round 1-2-5 values within the range instead of five "
                  "evenly spaced ones from min to max"},
      {.table = "render", .name = "n_lut", .ref = HELIO_CFG(render.n_lut),
       .meaning = "entries of the color and opacity lookup tables",
       .range = closed(2, proto::kMaxLutEntries)},
      {.table = "render", .name = "mirror", .ref = HELIO_CFG(render.mirror),
       .meaning = "meridional slices: reflect the half plane into a full disk"},
      {.table = "render", .name = "fit_frame", .ref = HELIO_CFG(render.fit_frame),
       .meaning = "2D slices: shrink the frame to the data's aspect (within width x height) rather than widen the view"},
      {.table = "render", .name = "axes", .ref = HELIO_CFG(render.axes),
       .meaning = "draw a frame with ticks and axis names around the region"},
      {.table = "render", .name = "axis_labels", .ref = HELIO_CFG(render.axis_labels),
       .meaning = "axis names (2D Cartesian slices use the first two)", .sizes = {2, 3}},
      {.table = "render", .name = "axis_ticks", .ref = HELIO_CFG(render.axis_ticks),
       .meaning = "wanted ticks per axis, rounded to nice values", .range = ge(2)},
      {.table = "render", .name = "spine_width", .ref = HELIO_CFG(render.spine_width),
       .meaning = "line width of the 3D box wireframe in pixels", .range = gt(0)},
      {.table = "render", .name = "time_label", .ref = HELIO_CFG(render.time_label),
       .meaning = "print the simulation time of the frame in its top-right corner"},
      {.table = "render", .name = "device", .ref = HELIO_CFG(render.device),
       .meaning = "OpenCL device: auto picks a GPU when there is one, else the CPU",
       .check = check_device, .range_text = "auto | cpu | gpu | <platform>:<device>"},
      {.table = "render", .name = "device_threads", .ref = HELIO_CFG(render.device_threads),
       .meaning = "compute units (on a CPU device: threads) each rank's renderer may use, as an "
                  "OpenCL sub-device, so the simulation keeps the other cores; 0: the whole device",
       .range = closed(0, 65536)},
      {.table = "render", .name = "wire", .ref = HELIO_CFG(render.wire),
       .meaning = "pixel format of tiles sent to the compositor (rgba8: half the bytes, but "
                  "its rounding adds up past 1 LSB once a ray crosses a few subdomains)",
       .choices = {"rgba8", "rgba16f"}},

      // [render.extent]
      {.table = "render.extent", .name = "x1", .ref = HELIO_CFG(render.extent.axis[0]),
       .meaning = "crop along axis 1 (r for meridional slices), world units, clamped to the "
                  "domain",
       .default_text = "unset (full extent)", .increasing = true},
      {.table = "render.extent", .name = "x2", .ref = HELIO_CFG(render.extent.axis[1]),
       .meaning = "crop along axis 2 (theta for meridional slices)",
       .default_text = "unset (full extent)", .increasing = true},
      {.table = "render.extent", .name = "x3", .ref = HELIO_CFG(render.extent.axis[2]),
       .meaning = "crop along axis 3", .default_text = "unset (full extent)", .increasing = true},

      // [render.moving_view]
      {.table = "render.moving_view", .name = "velocity",
       .ref = HELIO_CFG(render.moving_view.velocity),
       .meaning = "world units per unit time by which the region (and 3D camera) slides; empty "
                  "= fixed view",
       .sizes = {0, 2, 3}},
      {.table = "render.moving_view", .name = "start_time",
       .ref = HELIO_CFG(render.moving_view.start_time),
       .meaning = "time before which the view stays put"},

      // [render.volume]
      {.table = "render.volume", .name = "samples", .ref = HELIO_CFG(render.volume.samples),
       .meaning = "ray steps across the diagonal of the rendered box", .range = gt(0)},
      {.table = "render.volume", .name = "step_size", .ref = HELIO_CFG(render.volume.step_size),
       .meaning = "fixed world-space step; 0 derives it from samples", .range = ge(0)},
      {.table = "render.volume", .name = "early_term_alpha",
       .ref = HELIO_CFG(render.volume.early_term_alpha),
       .meaning = "a ray stops once this opaque and within half an 8-bit step of opaque (1 - 1/510), so the image does not change: speed only", .range = closed(0, 1)},
      {.table = "render.volume", .name = "preintegrate", .ref = HELIO_CFG(render.volume.preintegrate),
       .meaning = "composite each step as a segment from a pre-integrated transfer function table (3D "
                  "cameras): steep transfer functions need fewer samples"},
      {.table = "render.volume", .name = "shading", .ref = HELIO_CFG(render.volume.shading),
       .meaning = "light the volume from the camera (Blinn-Phong on the field's gradient, from central "
                  "differences): surfaces and shells get depth; orthographic and perspective cameras "
                  "(ignored by the dome and with preintegrate)"},
      {.table = "render.volume", .name = "ambient", .ref = HELIO_CFG(render.volume.ambient),
       .meaning = "shading: light every sample gets", .range = closed(0, 1)},
      {.table = "render.volume", .name = "diffuse", .ref = HELIO_CFG(render.volume.diffuse),
       .meaning = "shading: light a sample gets as its gradient faces the camera", .range = closed(0, 1)},
      {.table = "render.volume", .name = "specular", .ref = HELIO_CFG(render.volume.specular),
       .meaning = "shading: white highlight where the gradient faces the camera", .range = closed(0, 1)},
      {.table = "render.volume", .name = "shininess", .ref = HELIO_CFG(render.volume.shininess),
       .meaning = "shading: exponent of the highlight (larger: smaller highlights)", .range = closed(1, 128)},

      // [render.camera]
      {.table = "render.camera", .name = "mode", .ref = HELIO_CFG(render.camera.mode),
       .meaning = "3D projection; dome is a fisheye dome master from an eye inside the box",
       .choices = {"orthographic", "perspective", "dome"}},
      {.table = "render.camera", .name = "position", .ref = HELIO_CFG(render.camera.position),
       .meaning = "eye in world coordinates",
       .default_text = "unset: about 1.7 box diagonals out from the center along (1,1,1); dome: "
                       "the box center"},
      {.table = "render.camera", .name = "look_at", .ref = HELIO_CFG(render.camera.look_at),
       .meaning = "point the eye looks at (dome: the zenith direction from the eye)",
       .default_text = "unset: the box center; dome: straight up +z"},
      {.table = "render.camera", .name = "up", .ref = HELIO_CFG(render.camera.up),
       .meaning = "screen-up direction", .default_text = "unset: [0, 0, 1]; dome: [0, 1, 0]"},
      {.table = "render.camera", .name = "fov", .ref = HELIO_CFG(render.camera.fov),
       .meaning = "perspective: vertical field of view in degrees", .range = open(0, 180)},
      {.table = "render.camera", .name = "ortho_height",
       .ref = HELIO_CFG(render.camera.ortho_height),
       .meaning = "orthographic: world height of the view", .range = gt(0),
       .default_text = "unset: the box diagonal"},
      {.table = "render.camera", .name = "dome_fov", .ref = HELIO_CFG(render.camera.dome_fov),
       .meaning = "dome: full field of view in degrees (180 reaches the horizon)",
       .range = open_closed(0, 360)},
      {.table = "render.camera", .name = "dome_radius",
       .ref = HELIO_CFG(render.camera.dome_radius),
       .meaning = "dome: rays end this far from the eye (samples then span it); 0 = no clip",
       .range = ge(0), .default_text = "unset: half the shortest box side"},

      // [render.fieldlines]
      {.table = "render.fieldlines", .name = "enable", .ref = HELIO_CFG(render.fieldlines.enable),
       .meaning = "build field-line geometry (also on when a scene uses field lines)"},
      {.table = "render.fieldlines", .name = "field", .ref = HELIO_CFG(render.fieldlines.field),
       .meaning = "vector field whose lines are drawn", .choices = {"B", "E", "J"}},
      {.table = "render.fieldlines", .name = "bin", .ref = HELIO_CFG(render.fieldlines.bin),
       .meaning = "cells per coarse cell and axis of the replicated tracing grid",
       .range = closed(1, 16)},
      {.table = "render.fieldlines", .name = "seed_px", .ref = HELIO_CFG(render.fieldlines.seed_px),
       .meaning = "spacing of seed points on screen, pixels", .range = gt(0)},
      {.table = "render.fieldlines", .name = "tube_px", .ref = HELIO_CFG(render.fieldlines.tube_px),
       .meaning = "tube radius / line width, pixels", .range = gt(0)},
      {.table = "render.fieldlines", .name = "colormap",
       .ref = HELIO_CFG(render.fieldlines.colormap),
       .meaning = "colors the lines by field strength", .choices = colormaps,
       .check = check_colormap},
      {.table = "render.fieldlines", .name = "color", .ref = HELIO_CFG(render.fieldlines.color),
       .meaning = "one RGB color (0..1) for all lines instead of the colormap",
       .range = closed(0, 1), .default_text = "unset (colormap)"},
      {.table = "render.fieldlines", .name = "log", .ref = HELIO_CFG(render.fieldlines.log),
       .meaning = "logarithmic color range (needs min > 0 when min < max)"},
      {.table = "render.fieldlines", .name = "min", .ref = HELIO_CFG(render.fieldlines.min),
       .meaning = "low end of the color range; min >= max means automatic"},
      {.table = "render.fieldlines", .name = "max", .ref = HELIO_CFG(render.fieldlines.max),
       .meaning = "high end of the color range"},
      {.table = "render.fieldlines", .name = "range_policy", .ref = HELIO_CFG(render.fieldlines.range_policy),
       .meaning = "how the automatic color range follows the frames: frame, grow (only widens) or first",
       .choices = {"frame", "grow", "first"}},
      {.table = "render.fieldlines", .name = "step_frac",
       .ref = HELIO_CFG(render.fieldlines.step_frac),
       .meaning = "integration step in coarse cells", .range = gt(0)},
      {.table = "render.fieldlines", .name = "max_steps",
       .ref = HELIO_CFG(render.fieldlines.max_steps),
       .meaning = "step limit per direction of a traced line", .range = gt(0)},
      {.table = "render.fieldlines", .name = "max_length",
       .ref = HELIO_CFG(render.fieldlines.max_length),
       .meaning = "length limit per direction, in box diagonals", .range = gt(0)},
      {.table = "render.fieldlines", .name = "seed_max",
       .ref = HELIO_CFG(render.fieldlines.seed_max),
       .meaning = "most seeds; the spacing widens to stay below", .range = gt(0)},
      {.table = "render.fieldlines", .name = "levels", .ref = HELIO_CFG(render.fieldlines.levels),
       .meaning = "2D Cartesian: number of equally spaced flux contours", .range = gt(0)},

      // [render.dome]
      {.table = "render.dome", .name = "enable", .ref = HELIO_CFG(render.dome.enable),
       .meaning = "2D: turn the slice into a circular dome master (needs a square frame)"},
      {.table = "render.dome", .name = "fov", .ref = HELIO_CFG(render.dome.fov),
       .meaning = "Cartesian: full field of view in degrees", .range = open_closed(0, 180)},
      {.table = "render.dome", .name = "radius", .ref = HELIO_CFG(render.dome.radius),
       .meaning = "Cartesian: world radius of the disk mapped onto the dome", .range = gt(0),
       .default_text = "unset: half the shorter domain side"},
      {.table = "render.dome", .name = "center", .ref = HELIO_CFG(render.dome.center),
       .meaning = "Cartesian: world center of that disk", .default_text = "unset: domain center"},
      {.table = "render.dome", .name = "projection", .ref = HELIO_CFG(render.dome.projection),
       .meaning = "Cartesian: how the zenith angle maps to a slice radius",
       .choices = {"equidistant", "gnomonic", "stereographic", "orthographic"}},

      // [render.compositor]
      {.table = "render.compositor", .name = "endpoint",
       .ref = HELIO_CFG(render.compositor.endpoint),
       .meaning = "the compositor's ZeroMQ address (tcp://, ipc://) or its contact file; the "
                  "HELIO_COMPOSITOR variable overrides it; both empty: embedded where the program "
                  "links it, else ./compositor.contact"},
      {.table = "render.compositor", .name = "mode", .ref = HELIO_CFG(render.compositor.mode),
       .meaning = "external daemon job or a thread of rank 0",
       .choices = {"external", "embedded"},
       .default_text = "unset: external when an endpoint is known, else embedded",
       .omit = compositor_mode_unset},
      {.table = "render.compositor", .name = "frame_timeout",
       .ref = HELIO_CFG(render.compositor.frame_timeout),
       .meaning = "seconds the compositor waits for a frame's tiles before dropping it",
       .range = open_closed(0, proto::kMaxFrameTimeout)},
      {.table = "render.compositor", .name = "server_key",
       .ref = HELIO_CFG(render.compositor.server_key),
       .meaning = "file with the compositor's CURVE public key (server.pub of helio-compositor "
                  "--keygen); empty: from the contact file"},
      {.table = "render.compositor", .name = "client_key",
       .ref = HELIO_CFG(render.compositor.client_key),
       .meaning = "file with this simulation's CURVE key pair (client.key, mode 0600); empty: "
                  "no encryption"},

      // [[render.scene]]
      {.table = "render.scene", .name = "field", .ref = HELIO_SCENE(field),
       .meaning = "quantity to render (field grammar: N, Txy_1, Bmag, fieldlines, ...)",
       .default_text = "(required)", .required = true},
      {.table = "render.scene", .name = "prefix", .ref = HELIO_SCENE(prefix),
       .meaning = "PNG names are <prefix><8-digit step>.png", .check = check_file_prefix,
       .default_text = "\"<field>_\""},
      {.table = "render.scene", .name = "label", .ref = HELIO_SCENE(label),
       .meaning = "colorbar title", .check = check_text, .default_text = "\"<field>\""},
      {.table = "render.scene", .name = "min", .ref = HELIO_SCENE(min),
       .meaning = "value mapped to the low end of the colormap",
       .default_text = "unset: from the data", .omit = scene_min_auto},
      {.table = "render.scene", .name = "max", .ref = HELIO_SCENE(max),
       .meaning = "value mapped to the high end (must exceed min)",
       .default_text = "unset: from the data", .omit = scene_max_auto},
      {.table = "render.scene", .name = "range", .ref = HELIO_SCENE(range),
       .meaning = "auto: both ends from the data, even where min or max is given; fixed: min and "
                  "max as given, 0 and 1 where not",
       .choices = {"auto", "fixed"}, .check = check_range_word,
       .default_text = "unset: from the data where min or max is not given",
       .omit = scene_range_unset},
      {.table = "render.scene", .name = "range_policy", .ref = HELIO_SCENE(range_policy),
       .meaning = "how an automatic range follows the data: frame (each frame its own), grow (only "
                  "widens, so colours keep their meaning through a movie), first (set by the first frame)",
       .choices = {"frame", "grow", "first"}, .default_text = "\"grow\"", .omit = scene_range_fixed},
      {.table = "render.scene", .name = "range_percentiles", .ref = HELIO_SCENE(range_percentiles),
       .meaning = "automatic ends at these percentiles of the data (e.g. [0.5, 99.5]) rather than "
                  "at its extremes, from a global histogram",
       .range = closed(0, 100), .default_text = "unset: [0, 100]", .increasing = true},
      {.table = "render.scene", .name = "log", .ref = HELIO_SCENE(log),
       .meaning = "map min..max logarithmically (needs min > 0)"},
      {.table = "render.scene", .name = "colormap", .ref = HELIO_SCENE(colormap),
       .meaning = "colors of the value range", .choices = colormaps, .check = check_colormap},
      {.table = "render.scene", .name = "alpha", .ref = HELIO_SCENE(alpha),
       .meaning = "3D opacity ramp: [position, alpha] points in 0..1, positions non-decreasing; "
                  "alpha is the opacity of one reference step (box diagonal / 400)",
       .range = closed(0, 1)},
      {.table = "render.scene", .name = "alpha_peaks", .ref = HELIO_SCENE(alpha_peaks),
       .meaning = "3D bands of opacity: [position, width, opacity] each, opacity at position (0..1 "
                  "along the range) falling to 0 at position +- width; taken with the alpha ramp "
                  "(their maximum), and alone when alpha is not given",
       .range = closed(0, 1), .default_text = "[] (none)", .omit = folded_into_alpha},
      {.table = "render.scene", .name = "colorbar_ticks", .ref = HELIO_SCENE(colorbar_ticks),
       .meaning = "explicit colorbar ticks; empty = automatic"},
      {.table = "render.scene", .name = "fieldlines", .ref = HELIO_SCENE(fieldlines),
       .meaning = "draw the field lines over this scene"},
  };
}

#undef HELIO_CFG
#undef HELIO_SCENE

std::string number_text(double v) {
  // Integral bounds print without a fraction: "> 0", "[1, 16]".
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  return toml_float(v);
}

// Text of one stored value, per storage type.
std::string text_of(bool v, const Key&) { return v ? "true" : "false"; }
std::string text_of(int v, const Key&) { return std::to_string(v); }
std::string text_of(std::uint64_t v, const Key&) { return std::to_string(v); }
std::string text_of(double v, const Key&) { return toml_float(v); }
std::string text_of(const std::string& v, const Key&) { return toml_string(v); }
template <std::size_t N>
std::string text_of(const std::array<double, N>& v, const Key&) {
  std::string s = "[";
  for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + toml_float(v[i]);
  return s + "]";
}
std::string text_of(const std::array<std::string, 3>& v, const Key&) {
  std::string s(1, '[');
  for (std::size_t i = 0; i < 3; ++i) {
    if (i) s.append(", ");
    s.append(toml_string(v[i]));
  }
  return s + "]";
}
std::string text_of(const std::vector<double>& v, const Key&) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_float(v[i]);
  return s + "]";
}
std::string text_of(const std::vector<std::int64_t>& v, const Key&) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}
std::string text_of(const std::vector<AlphaPoint>& v, const Key&) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    s += (i ? ", [" : "[") + toml_float(v[i].position) + ", " + toml_float(v[i].alpha) + "]";
  return s + "]";
}
std::string text_of(const std::vector<AlphaPeak>& v, const Key&) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    s += (i ? ", [" : "[") + toml_float(v[i].position) + ", " + toml_float(v[i].width) + ", " +
         toml_float(v[i].opacity) + "]";
  return s + "]";
}
std::string text_of(const std::vector<Float2>& v, const Key& k) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text_of(v[i], k);
  return s + "]";
}
template <class E>
  requires std::is_enum_v<E>
std::string text_of(E v, const Key& k) {
  const auto i = static_cast<std::size_t>(v);
  return i < k.choices.size() ? toml_string(k.choices[i]) : toml_string("?");
}

template <class T>
std::optional<std::string> optional_text(const T& v, const Key& k) {
  return text_of(v, k);
}
template <class T>
std::optional<std::string> optional_text(const std::optional<T>& v, const Key& k) {
  if (!v) return std::nullopt;
  return text_of(*v, k);
}

std::string sizes_text(const std::vector<int>& sizes) {
  if (sizes.empty()) return "";
  std::string s = " [size ";
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (i) s += i + 1 == sizes.size() ? " or " : ", ";
    s += std::to_string(sizes[i]);
  }
  return s + "]";
}

// Type column of the reference, from the storage type.
template <class V>
std::string_view base_type() {
  if constexpr (std::is_same_v<V, bool>) return "bool";
  else if constexpr (std::is_same_v<V, int>) return "int";
  else if constexpr (std::is_same_v<V, std::uint64_t>) return "uint";
  else if constexpr (std::is_same_v<V, double> || std::is_same_v<V, std::optional<double>>)
    return "float";
  else if constexpr (std::is_same_v<V, std::string> || std::is_enum_v<V>) return "string";
  else if constexpr (std::is_same_v<V, Float3> || std::is_same_v<V, std::optional<Float3>>)
    return "array<float> [size 3]";
  else if constexpr (std::is_same_v<V, std::optional<Float2>>) return "array<float> [size 2]";
  else if constexpr (std::is_same_v<V, std::array<std::string, 3>>) return "array<string>";
  else if constexpr (std::is_same_v<V, std::vector<double>>) return "array<float>";
  else if constexpr (std::is_same_v<V, std::vector<std::int64_t>>) return "array<int>";
  else if constexpr (std::is_same_v<V, std::vector<AlphaPeak>>) return "array<[float, float, float]>";
  else return "array<[float, float]>";  // alpha points and [lo, hi] pairs
}

}  // namespace

bool Range::contains(double v) const {
  if (std::isnan(v)) return !lo && !hi;
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return true;
}

std::string Range::text() const {
  if (lo && hi)
    return std::string(lo_open ? "(" : "[") + number_text(*lo) + ", " + number_text(*hi) +
           (hi_open ? ")" : "]");
  if (lo) return std::string(lo_open ? "> " : ">= ") + number_text(*lo);
  if (hi) return std::string(hi_open ? "< " : "<= ") + number_text(*hi);
  return "";
}

const std::vector<Table>& tables() {
  static const std::vector<Table> list = {
      {"simulation", false, false, "the simulation's own table: name and engine"},
      {"grid", false, false, "the simulation's grid: resolution (its size is the dimension) and "
                             "extent"},
      {"grid.metric", false, false, "the simulation's coordinate system"},
      {"output", false, false, "the simulation's field-output cadence (render fall-back)"},
      {"particles", false, false, "the simulation's particle tables"},
      {"particles.species", true, false, "one table per species; only their count is read "
                                         "(species ids are 1..count)"},
      {"render", false, true, "in-situ rendering; absent = rendering off"},
      {"render.extent", false, true, "sub-region to render, one [lo, hi] per axis"},
      {"render.moving_view", false, true, "region sliding at a constant velocity"},
      {"render.volume", false, true, "3D ray-march sampling"},
      {"render.camera", false, true, "3D camera"},
      {"render.fieldlines", false, true, "field lines: 3D tubes, 2D contours or streamlines"},
      {"render.dome", false, true, "2D fisheye dome master"},
      {"render.compositor", false, true, "where frames are composited"},
      {"render.scene", true, true, "one table per rendered quantity, one PNG stream each"},
  };
  return list;
}

const std::vector<Key>& keys() {
  static const std::vector<Key> list = make_keys();
  return list;
}

std::vector<const Key*> keys_of(std::string_view table) {
  std::vector<const Key*> out;
  for (const Key& k : keys())
    if (k.table == table) out.push_back(&k);
  return out;
}

const Table* find_table(std::string_view path) {
  for (const Table& t : tables())
    if (t.path == path) return &t;
  return nullptr;
}

SceneConfig default_scene() {
  SceneConfig s;
  s.alpha = {{0.0, 0.0}, {1.0, 0.5}};
  return s;
}

std::optional<std::string> value_text(const Key& key, const Target& target) {
  if (key.omit && key.omit(target)) return std::nullopt;
  return std::visit(
      [&](auto ref) -> std::optional<std::string> {
        const auto& v = ref(target);
        using V = std::decay_t<decltype(v)>;
        // An empty grid array means "not given"; TOML has no null to write instead.
        if constexpr (std::is_same_v<V, std::vector<std::int64_t>> || std::is_same_v<V, std::vector<Float2>> ||
                      std::is_same_v<V, std::vector<AlphaPeak>>) {
          if (v.empty()) return std::nullopt;
        }
        return optional_text(v, key);
      },
      key.ref);
}

std::string type_text(const Key& key) {
  return std::visit(
      [&](auto ref) {
        using V = std::decay_t<decltype(ref(std::declval<const Target&>()))>;
        std::string type(base_type<V>());
        // Arrays of free length say which lengths they take.
        if constexpr (std::is_same_v<V, std::vector<double>> ||
                      std::is_same_v<V, std::vector<std::int64_t>> ||
                      std::is_same_v<V, std::array<std::string, 3>>)
          type += sizes_text(key.sizes);
        return type;
      },
      key.ref);
}

std::string default_text(const Key& key) {
  if (!key.default_text.empty()) return std::string(key.default_text);
  Config config;
  SceneConfig scene = default_scene();
  return value_text(key, Target{&config, &scene}).value_or("unset");
}

std::string range_text(const Key& key) {
  if (!key.range_text.empty()) return std::string(key.range_text);
  if (!key.choices.empty()) return join(key.choices, " | ");
  std::string r = key.range.text();
  if (key.increasing) r += r.empty() ? "lo < hi" : ", lo < hi";
  return r;
}

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string toml_float(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  // TOML needs a fraction or an exponent to read the number back as a float.
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace helio::schema

namespace helio {

const std::vector<KeyInfo>& key_reference() {
  static const std::vector<KeyInfo> list = [] {
    std::vector<KeyInfo> out;
    for (const schema::Table& t : schema::tables()) {
      const std::string path(t.path);
      out.push_back({path, t.array ? "array of tables" : "table", "", "", std::string(t.meaning)});
      const std::string prefix = path + (t.array ? "[]." : ".");
      for (const schema::Key* k : schema::keys_of(t.path))
        out.push_back({prefix + std::string(k->name), schema::type_text(*k),
                       schema::default_text(*k), schema::range_text(*k), std::string(k->meaning)});
    }
    return out;
  }();
  return list;
}

}  // namespace helio
