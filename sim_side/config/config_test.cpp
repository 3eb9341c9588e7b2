#include "sim_side/config/config.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <string>

namespace helio {
namespace {

LoadResult load(const std::string& text) { return load_config_string(text, "test.toml"); }

// The diagnostics about `key` with the given severity.
std::vector<Diagnostic> about(const LoadResult& r, const std::string& key, Severity s) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : r.diagnostics)
    if (d.key == key && d.severity == s) out.push_back(d);
  return out;
}

std::string dump(const LoadResult& r) {
  std::string s;
  for (const Diagnostic& d : r.diagnostics) s += format(d, "test.toml") + "\n";
  return s;
}

// Asserts exactly one error on `key`, at `line`, whose message contains every `parts`.
void expect_error(const LoadResult& r, const std::string& key, int line,
                  std::vector<std::string> parts = {}) {
  const auto found = about(r, key, Severity::error);
  ASSERT_EQ(found.size(), 1u) << "errors on " << key << ":\n" << dump(r);
  EXPECT_EQ(found[0].line, line) << dump(r);
  for (const std::string& p : parts)
    EXPECT_NE(found[0].message.find(p), std::string::npos)
        << key << ": \"" << found[0].message << "\" lacks \"" << p << "\"";
  EXPECT_FALSE(r.ok());
}

void expect_warning(const LoadResult& r, const std::string& key, int line,
                    std::vector<std::string> parts = {}) {
  const auto found = about(r, key, Severity::warning);
  ASSERT_EQ(found.size(), 1u) << "warnings on " << key << ":\n" << dump(r);
  EXPECT_EQ(found[0].line, line) << dump(r);
  for (const std::string& p : parts)
    EXPECT_NE(found[0].message.find(p), std::string::npos)
        << key << ": \"" << found[0].message << "\" lacks \"" << p << "\"";
}

void expect_clean(const LoadResult& r) {
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_TRUE(r.diagnostics.empty()) << dump(r);
}

// ---------------------------------------------------------------------------------------------
// Defaults: a minimal file against the values of the reference, written out here.

TEST(ConfigDefaults, MinimalFileGetsTheReferenceDefaults) {
  const LoadResult res = load(R"(
[render]
enable = true
interval = 10
[[render.scene]]
field = "N"
)");
  expect_clean(res);
  const SimulationConfig& sim = res.config.simulation;
  EXPECT_EQ(sim.name, "heliograph");
  EXPECT_EQ(sim.engine, Engine::srpic);
  EXPECT_EQ(sim.grid.metric, Metric::minkowski);
  EXPECT_EQ(sim.grid.dim(), 0);
  EXPECT_EQ(sim.grid.qsph_r0, 0.0);
  EXPECT_EQ(sim.grid.qsph_h, 0.0);
  EXPECT_EQ(sim.grid.ks_a, 0.0);
  EXPECT_EQ(sim.n_species, 0);
  EXPECT_EQ(sim.output_interval, 0u);
  EXPECT_EQ(sim.output_interval_time, -1.0);

  const RenderConfig& r = res.config.render;
  EXPECT_TRUE(r.enable);
  EXPECT_EQ(r.interval, 10u);
  EXPECT_EQ(r.interval_time, -1.0);
  EXPECT_EQ(r.width, 1024);
  EXPECT_EQ(r.height, 1024);
  EXPECT_EQ(r.resolution, 0);
  EXPECT_EQ(r.background, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_TRUE(r.colorbar);
  EXPECT_TRUE(r.colorbar_outside);
  EXPECT_FALSE(r.colorbar_nice_ticks);
  EXPECT_EQ(r.n_lut, 256);
  EXPECT_TRUE(r.mirror);
  EXPECT_FALSE(r.axes);
  EXPECT_EQ(r.axis_labels, (std::array<std::string, 3>{"x", "y", "z"}));
  EXPECT_EQ(r.axis_ticks, 5);
  EXPECT_EQ(r.spine_width, 2.0);
  EXPECT_FALSE(r.time_label);
  EXPECT_EQ(r.device, "auto");
  EXPECT_EQ(r.wire, WireFormat::rgba16f);

  for (const auto& a : r.extent.axis) EXPECT_FALSE(a.has_value());
  EXPECT_TRUE(r.moving_view.velocity.empty());
  EXPECT_EQ(r.moving_view.start_time, 0.0);

  EXPECT_EQ(r.volume.samples, 400);
  EXPECT_EQ(r.volume.step_size, 0.0);
  EXPECT_EQ(r.volume.early_term_alpha, 0.99);
  EXPECT_FALSE(r.volume.preintegrate);

  EXPECT_EQ(r.camera.mode, CameraMode::orthographic);
  EXPECT_FALSE(r.camera.position.has_value());
  EXPECT_FALSE(r.camera.look_at.has_value());
  EXPECT_FALSE(r.camera.up.has_value());
  EXPECT_EQ(r.camera.fov, 35.0);
  EXPECT_FALSE(r.camera.ortho_height.has_value());
  EXPECT_EQ(r.camera.dome_fov, 180.0);
  EXPECT_FALSE(r.camera.dome_radius.has_value());

  const FieldLinesConfig& fl = r.fieldlines;
  EXPECT_FALSE(fl.enable);
  EXPECT_EQ(fl.field, VectorField::B);
  EXPECT_EQ(fl.bin, 4);
  EXPECT_EQ(fl.seed_px, 8.0);
  EXPECT_EQ(fl.tube_px, 2.0);
  EXPECT_EQ(fl.colormap, "inferno");
  EXPECT_FALSE(fl.color.has_value());
  EXPECT_FALSE(fl.log);
  EXPECT_EQ(fl.min, 0.0);
  EXPECT_EQ(fl.max, 0.0);
  EXPECT_EQ(fl.step_frac, 0.5);
  EXPECT_EQ(fl.max_steps, 4000);
  EXPECT_EQ(fl.max_length, 3.0);
  EXPECT_EQ(fl.seed_max, 4096);
  EXPECT_EQ(fl.levels, 16);

  EXPECT_FALSE(r.dome.enable);
  EXPECT_EQ(r.dome.fov, 180.0);
  EXPECT_FALSE(r.dome.radius.has_value());
  EXPECT_FALSE(r.dome.center.has_value());
  EXPECT_EQ(r.dome.projection, DomeProjection::equidistant);

  EXPECT_EQ(r.compositor.endpoint, "");
  EXPECT_FALSE(r.compositor.mode_set);
  EXPECT_EQ(r.compositor.frame_timeout, 30.0);
  EXPECT_EQ(r.compositor.server_key, "");
  EXPECT_EQ(r.compositor.client_key, "");

  ASSERT_EQ(r.scenes.size(), 1u);
  const SceneConfig& s = r.scenes[0];
  EXPECT_EQ(s.field, "N");
  EXPECT_EQ(s.request.quantity, Quantity::N);
  EXPECT_EQ(s.prefix, "N_");
  EXPECT_EQ(s.label, "N");
  EXPECT_FALSE(s.log);
  EXPECT_EQ(s.colormap, "viridis");
  EXPECT_EQ(s.alpha, (std::vector<AlphaPoint>{{0.0, 0.0}, {1.0, 0.5}}));
  EXPECT_TRUE(s.colorbar_ticks.empty());
  EXPECT_FALSE(s.fieldlines);
  EXPECT_EQ(s.line, 5);
  EXPECT_FALSE(r.fieldlines_needed());
}

TEST(ConfigDefaults, FileWithoutRenderTableIsValidAndOff) {
  const LoadResult res = load(R"(
[simulation]
name = "shock"
engine = "grpic"
[grid]
resolution = [128, 64]
extent = [[1.0, 20.0]]
boundaries = [["ABSORB"]]
[grid.metric]
metric = "qkerr_schild"
qsph_r0 = 0.5
qsph_h = 0.25
ks_a = 0.95
[output]
interval_time = 2.5
[algorithms]
deposit = "zigzag"
[[particles.species]]
label = "e-"
mass = 1.0
[[particles.species]]
label = "e+"
)");
  expect_clean(res);
  EXPECT_FALSE(res.config.render.enable);
  EXPECT_TRUE(res.config.render.scenes.empty());
  const SimulationConfig& sim = res.config.simulation;
  EXPECT_EQ(sim.name, "shock");
  EXPECT_EQ(sim.engine, Engine::grpic);
  EXPECT_EQ(sim.grid.resolution, (std::vector<std::int64_t>{128, 64}));
  EXPECT_EQ(sim.grid.metric, Metric::qkerr_schild);
  EXPECT_EQ(sim.grid.qsph_r0, 0.5);
  EXPECT_EQ(sim.grid.qsph_h, 0.25);
  EXPECT_EQ(sim.grid.ks_a, 0.95);
  EXPECT_EQ(sim.output_interval_time, 2.5);
  EXPECT_EQ(sim.n_species, 2);
  // Extent given for r only: theta spans the whole meridian.
  ASSERT_EQ(sim.grid.extent.size(), 2u);
  EXPECT_EQ(sim.grid.extent[0], (std::array<double, 2>{1.0, 20.0}));
  EXPECT_EQ(sim.grid.extent[1], (std::array<double, 2>{0.0, std::numbers::pi}));
}

TEST(ConfigDefaults, EveryTopLevelKeyIsRead) {
  const LoadResult res = load(R"(
[render]
enable = true
interval_time = 0.25
width = 640
height = 480
background = [0.1, 0.2, 1]
colorbar = false
colorbar_outside = false
colorbar_nice_ticks = true
n_lut = 64
mirror = false
axes = true
axis_labels = ["r", "z"]
axis_ticks = 3
spine_width = 1.5
time_label = true
device = "0:1"
wire = "rgba8"
[render.extent]
x1 = [-64.0, 64]
x3 = [0.0, 128.0]
[render.moving_view]
velocity = [0.9, 0.0, 0.0]
start_time = 200
[render.volume]
samples = 800
step_size = 0.05
early_term_alpha = 1
preintegrate = true
[render.camera]
mode = "perspective"
position = [10, 10, 10]
look_at = [0, 0, 0]
up = [0, 1, 0]
fov = 50
ortho_height = 3
dome_fov = 200
dome_radius = 0
[render.fieldlines]
enable = true
field = "J"
bin = 16
seed_px = 8
tube_px = 1.5
colormap = "cmr.ocean"
color = [1, 1, 1]
log = true
min = 0.5
max = 5
step_frac = 0.25
max_steps = 100
max_length = 2
seed_max = 10
levels = 32
[render.dome]
fov = 120
radius = 4
center = [1, 2]
projection = "stereographic"
[render.compositor]
endpoint = "tcp://127.0.0.1:5700"
mode = "external"
frame_timeout = 2.5
server_key = "S"
client_key = "C"
[[render.scene]]
field = "N"
)");
  expect_clean(res);
  const RenderConfig& r = res.config.render;
  EXPECT_EQ(r.interval_time, 0.25);
  EXPECT_EQ(r.width, 640);
  EXPECT_EQ(r.height, 480);
  EXPECT_EQ(r.background, (std::array<double, 3>{0.1, 0.2, 1.0}));
  EXPECT_FALSE(r.colorbar);
  EXPECT_FALSE(r.colorbar_outside);
  EXPECT_TRUE(r.colorbar_nice_ticks);
  EXPECT_EQ(r.n_lut, 64);
  EXPECT_FALSE(r.mirror);
  EXPECT_TRUE(r.axes);
  EXPECT_EQ(r.axis_labels, (std::array<std::string, 3>{"r", "z", "z"}));
  EXPECT_EQ(r.axis_ticks, 3);
  EXPECT_EQ(r.spine_width, 1.5);
  EXPECT_TRUE(r.time_label);
  EXPECT_EQ(r.device, "0:1");
  EXPECT_EQ(r.wire, WireFormat::rgba8);  // not the default
  EXPECT_EQ(r.extent.axis[0], (std::array<double, 2>{-64.0, 64.0}));
  EXPECT_FALSE(r.extent.axis[1].has_value());
  EXPECT_EQ(r.extent.axis[2], (std::array<double, 2>{0.0, 128.0}));
  EXPECT_EQ(r.moving_view.velocity, (std::vector<double>{0.9, 0.0, 0.0}));
  EXPECT_EQ(r.moving_view.start_time, 200.0);
  EXPECT_EQ(r.volume.samples, 800);
  EXPECT_EQ(r.volume.step_size, 0.05);
  EXPECT_EQ(r.volume.early_term_alpha, 1.0);
  EXPECT_TRUE(r.volume.preintegrate);
  EXPECT_EQ(r.camera.mode, CameraMode::perspective);
  EXPECT_EQ(r.camera.position, (std::array<double, 3>{10, 10, 10}));
  EXPECT_EQ(r.camera.look_at, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(r.camera.up, (std::array<double, 3>{0, 1, 0}));
  EXPECT_EQ(r.camera.fov, 50.0);
  EXPECT_EQ(r.camera.ortho_height, 3.0);
  EXPECT_EQ(r.camera.dome_fov, 200.0);
  EXPECT_EQ(r.camera.dome_radius, 0.0);
  const FieldLinesConfig& fl = r.fieldlines;
  EXPECT_TRUE(fl.enable);
  EXPECT_EQ(fl.field, VectorField::J);
  EXPECT_EQ(fl.bin, 16);
  EXPECT_EQ(fl.seed_px, 8.0);
  EXPECT_EQ(fl.tube_px, 1.5);
  EXPECT_EQ(fl.colormap, "ocean");
  EXPECT_EQ(fl.color, (std::array<double, 3>{1, 1, 1}));
  EXPECT_TRUE(fl.log);
  EXPECT_EQ(fl.min, 0.5);
  EXPECT_EQ(fl.max, 5.0);
  EXPECT_EQ(fl.step_frac, 0.25);
  EXPECT_EQ(fl.max_steps, 100);
  EXPECT_EQ(fl.max_length, 2.0);
  EXPECT_EQ(fl.seed_max, 10);
  EXPECT_EQ(fl.levels, 32);
  EXPECT_TRUE(r.fieldlines_needed());
  EXPECT_EQ(r.dome.fov, 120.0);
  EXPECT_EQ(r.dome.radius, 4.0);
  EXPECT_EQ(r.dome.center, (std::array<double, 2>{1, 2}));
  EXPECT_EQ(r.dome.projection, DomeProjection::stereographic);
  EXPECT_EQ(r.compositor.endpoint, "tcp://127.0.0.1:5700");
  EXPECT_EQ(r.compositor.mode, CompositorMode::external);
  EXPECT_TRUE(r.compositor.mode_set);
  EXPECT_EQ(r.compositor.frame_timeout, 2.5);
  EXPECT_EQ(r.compositor.server_key, "S");
  EXPECT_EQ(r.compositor.client_key, "C");
}

// ---------------------------------------------------------------------------------------------
// Type, range and enum errors: key path and line.

TEST(ConfigErrors, WrongTypesNameKeyLineExpectedAndGot) {
  const LoadResult res = load(R"([render]
enable = 1
width = "wide"
height = 512.0
interval_time = "soon"
background = 0.5
[[render.scene]]
field = "N"
[[render.scene]]
field = "Rho"
log = "yes"
colorbar_ticks = [1, "two"]
)");
  expect_error(res, "render.enable", 2, {"expected bool", "got integer"});
  expect_error(res, "render.width", 3, {"expected integer", "got string"});
  expect_error(res, "render.height", 4, {"expected integer", "got float"});
  expect_error(res, "render.interval_time", 5, {"expected float", "got string"});
  expect_error(res, "render.background", 6, {"got float"});
  expect_error(res, "render.scene[1].log", 11, {"expected bool", "got string"});
  expect_error(res, "render.scene[1].colorbar_ticks[1]", 12, {"expected float", "got string"});
}

TEST(ConfigErrors, WrongTableShapes) {
  const LoadResult res = load(R"([render]
volume = 3
[render.scene]
field = "N"
)");
  expect_error(res, "render.volume", 2, {"expected a table", "got integer"});
  expect_error(res, "render.scene", 3, {"[[render.scene]]"});
}

TEST(ConfigErrors, RangesAreStated) {
  const LoadResult res = load(R"([render]
width = 0
n_lut = 1
axis_ticks = 1
interval = -5
spine_width = 0
background = [0, 1.5, 0]
resolution = -1
[render.volume]
samples = 0
step_size = -0.1
early_term_alpha = 1.5
[render.camera]
fov = 0
dome_fov = 361
dome_radius = -1
ortho_height = 0
[render.fieldlines]
bin = 17
seed_px = 0
max_steps = 0
color = [0, 0, 2]
[render.dome]
fov = 190
[render.compositor]
frame_timeout = 0
[grid.metric]
ks_a = 1.0
)");
  expect_error(res, "render.width", 2, {"0", "[1, 32768]"});
  expect_error(res, "render.n_lut", 3, {"[2, 65536]"});
  expect_error(res, "render.axis_ticks", 4, {">= 2"});
  expect_error(res, "render.interval", 5, {"-5", ">= 0"});
  expect_error(res, "render.spine_width", 6, {"> 0"});
  expect_error(res, "render.background[1]", 7, {"1.5", "[0, 1]"});
  expect_error(res, "render.resolution", 8, {"[0, 32768]"});
  expect_error(res, "render.volume.samples", 10, {"> 0"});
  expect_error(res, "render.volume.step_size", 11, {"-0.1", ">= 0"});
  expect_error(res, "render.volume.early_term_alpha", 12, {"1.5", "[0, 1]"});
  expect_error(res, "render.camera.fov", 14, {"(0, 180)"});
  expect_error(res, "render.camera.dome_fov", 15, {"361", "(0, 360]"});
  expect_error(res, "render.camera.dome_radius", 16, {">= 0"});
  expect_error(res, "render.camera.ortho_height", 17, {"> 0"});
  expect_error(res, "render.fieldlines.bin", 19, {"17", "[1, 16]"});
  expect_error(res, "render.fieldlines.seed_px", 20, {"> 0"});
  expect_error(res, "render.fieldlines.max_steps", 21, {"> 0"});
  expect_error(res, "render.fieldlines.color[2]", 22, {"[0, 1]"});
  expect_error(res, "render.dome.fov", 24, {"190", "(0, 180]"});
  expect_error(res, "render.compositor.frame_timeout", 26, {"(0, 86400]"});
  expect_error(res, "grid.metric.ks_a", 28, {"[0, 1)"});
}

TEST(ConfigErrors, BinBoundsAreInclusive) {
  expect_clean(load("[render.fieldlines]\nbin = 1\n"));
  expect_clean(load("[render.fieldlines]\nbin = 16\n"));
  expect_error(load("[render.fieldlines]\nbin = 0\n"), "render.fieldlines.bin", 2, {"[1, 16]"});
}

TEST(ConfigErrors, UnknownEnumValuesListTheValidOnes) {
  const LoadResult res = load(R"([render]
wire = "rgb8"
[render.camera]
mode = "fisheye"
[render.fieldlines]
field = "A"
colormap = "jet"
[render.dome]
projection = "mercator"
[render.compositor]
mode = "remote"
[[render.scene]]
field = "N"
colormap = "Viridis"
[simulation]
engine = "pic"
[grid.metric]
metric = "cartesian"
)");
  expect_error(res, "render.wire", 2, {"rgb8", "rgba8", "rgba16f"});
  expect_error(res, "render.camera.mode", 4, {"fisheye", "orthographic", "perspective", "dome"});
  expect_error(res, "render.fieldlines.field", 6, {"\"A\"", "B", "E", "J"});
  expect_error(res, "render.fieldlines.colormap", 7, {"jet", "viridis", "prinsenvlag"});
  expect_error(res, "render.dome.projection", 9,
               {"mercator", "equidistant", "gnomonic", "stereographic", "orthographic"});
  expect_error(res, "render.compositor.mode", 11, {"remote", "external", "embedded"});
  expect_error(res, "render.scene[0].colormap", 14,
               {"Viridis", "viridis", "inferno", "plasma", "cool2warm", "gray", "RdBu_r", "dusk",
                "cosmic", "freeze", "apple", "gothic", "sunburst", "voltage", "ocean", "fusion",
                "prinsenvlag"});
  expect_error(res, "simulation.engine", 16, {"pic", "srpic", "grpic"});
  expect_error(res, "grid.metric.metric", 18,
               {"cartesian", "minkowski", "spherical", "qspherical", "kerr_schild",
                "qkerr_schild", "kerr_schild_0"});
}

TEST(ConfigErrors, ArraySizes) {
  const LoadResult res = load(R"([render]
background = [0, 0]
axis_labels = ["x"]
[render.extent]
x1 = [0, 1, 2]
[render.moving_view]
velocity = [1.0]
[render.camera]
up = [0, 1]
[render.dome]
center = [0, 0, 0]
[grid]
resolution = [4, 4, 4, 4]
)");
  expect_error(res, "render.background", 2, {"2", "3"});
  expect_error(res, "render.axis_labels", 3, {"1"});
  expect_error(res, "render.extent.x1", 5, {"3", "2"});
  expect_error(res, "render.moving_view.velocity", 7, {"1", "2 or 3"});
  expect_error(res, "render.camera.up", 9, {"2", "3"});
  expect_error(res, "render.dome.center", 11, {"3", "2"});
  expect_error(res, "grid.resolution", 13, {"4 entries"});
}

TEST(ConfigErrors, ColormapsAcceptEveryNameAndTheCmrPrefixOnCmasherOnly) {
  const char* builtin[] = {"viridis", "inferno", "plasma", "cool2warm", "gray", "RdBu_r"};
  const char* cmasher[] = {"dusk", "cosmic", "freeze", "apple", "gothic",
                           "sunburst", "voltage", "ocean", "fusion", "prinsenvlag"};
  for (const char* name : builtin) {
    const LoadResult r = load("[[render.scene]]\nfield = \"N\"\ncolormap = \"" +
                              std::string(name) + "\"\n");
    expect_clean(r);
    EXPECT_EQ(r.config.render.scenes.at(0).colormap, name);
    expect_error(load("[[render.scene]]\nfield = \"N\"\ncolormap = \"cmr." + std::string(name) +
                      "\"\n"),
                 "render.scene[0].colormap", 3, {"cmr."});
  }
  for (const char* name : cmasher)
    for (const std::string& written : {std::string(name), "cmr." + std::string(name)}) {
      const LoadResult r =
          load("[render.fieldlines]\ncolormap = \"" + written + "\"\n");
      expect_clean(r);
      EXPECT_EQ(r.config.render.fieldlines.colormap, name);
    }
}

TEST(ConfigErrors, DeviceStrings) {
  for (const char* ok : {"auto", "cpu", "gpu", "0:0", "1:12"}) {
    const LoadResult r = load("[render]\ndevice = \"" + std::string(ok) + "\"\n");
    expect_clean(r);
    EXPECT_EQ(r.config.render.device, ok);
  }
  for (const char* bad : {"GPU", "gpu0", "1:", ":1", "a:b", "0:1:2", "-1:0", ""})
    expect_error(load("[render]\ndevice = \"" + std::string(bad) + "\"\n"), "render.device", 2,
                 {"auto", "cpu", "gpu", "<platform>:<device>"});
}

TEST(ConfigErrors, SyntaxErrorSaysWhatIsWrongAndWhere) {
  const LoadResult res = load("[render]\nenable = true\nwidth = \n");
  ASSERT_EQ(res.diagnostics.size(), 1u) << dump(res);
  EXPECT_EQ(res.diagnostics[0].severity, Severity::error);
  EXPECT_EQ(res.diagnostics[0].line, 3);
  EXPECT_GT(res.diagnostics[0].column, 0);
  EXPECT_EQ(res.diagnostics[0].key, "render.width");
  EXPECT_NE(res.diagnostics[0].message.find("no value after"), std::string::npos)
      << res.diagnostics[0].message;
  EXPECT_FALSE(res.ok());

  const LoadResult twice = load("[render]\nwidth = 10\nwidth = 12\n");
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.diagnostics[0].line, 3);
  EXPECT_NE(twice.diagnostics[0].message.find("width"), std::string::npos);

  const LoadResult junk = load("[render\n");
  EXPECT_FALSE(junk.ok());
  EXPECT_EQ(junk.diagnostics[0].line, 1);
}

TEST(ConfigErrors, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/heliograph/run.toml";
  const LoadResult res = load_config_file(path);
  ASSERT_EQ(res.diagnostics.size(), 1u);
  EXPECT_FALSE(res.ok());
  EXPECT_NE(res.diagnostics[0].message.find(path), std::string::npos);
}

TEST(ConfigErrors, DiagnosticsComeInFileOrder) {
  const LoadResult res = load(R"([render]
width = 0
height = 0
[render.volume]
samples = 0
[render.camera]
fov = -1
)");
  ASSERT_EQ(res.diagnostics.size(), 4u);
  for (std::size_t i = 1; i < res.diagnostics.size(); ++i)
    EXPECT_LT(res.diagnostics[i - 1].line, res.diagnostics[i].line);
}

TEST(ConfigFormat, CompilerStyle) {
  EXPECT_EQ(format({Severity::error, "render.width", 12, "0 is out of range (must be > 0)"},
                   "run.toml"),
            "run.toml:12: error: render.width: 0 is out of range (must be > 0)");
  EXPECT_EQ(format({Severity::warning, "render.scene[1].field", 0, "scene skipped"}, "a.toml"),
            "a.toml: warning: render.scene[1].field: scene skipped");
  EXPECT_EQ(format({Severity::error, "", 3, "invalid TOML"}, "a.toml"),
            "a.toml:3: error: invalid TOML");
  EXPECT_EQ(format({Severity::error, "render.width", 3, "invalid TOML: no value", 9}, "a.toml"),
            "a.toml:3:9: error: render.width: invalid TOML: no value");
}

// ---------------------------------------------------------------------------------------------
// Unknown keys.

TEST(ConfigUnknownKeys, WarnWithTheNearestKeyInEveryRenderTable) {
  const LoadResult res = load(R"([render]
intervall_time = 1.0
widht = 10
[render.camra]
mode = "dome"
[render.volume]
sample = 10
[render.fieldlines]
colourmap = "gray"
[[render.scene]]
field = "N"
[[render.scene]]
field = "Rho"
lable = "rho"
)");
  EXPECT_TRUE(res.ok()) << dump(res);
  expect_warning(res, "render.intervall_time", 2, {"did you mean `interval_time`?"});
  expect_warning(res, "render.widht", 3, {"`width`"});
  expect_warning(res, "render.camra", 4, {"`camera`"});
  expect_warning(res, "render.volume.sample", 7, {"`samples`"});
  expect_warning(res, "render.fieldlines.colourmap", 9, {"`colormap`"});
  expect_warning(res, "render.scene[1].lable", 14, {"`label`"});
  // The misspelt value is not used.
  EXPECT_EQ(res.config.render.interval_time, -1.0);
  EXPECT_EQ(res.config.render.camera.mode, CameraMode::orthographic);
}

TEST(ConfigUnknownKeys, FarOffNamesListTheKeysOfTheTable) {
  const LoadResult res = load("[render.dome]\nzzzzzzzzzz = 1\n");
  expect_warning(res, "render.dome.zzzzzzzzzz", 2,
                 {"enable", "fov", "radius", "center", "projection"});
  EXPECT_EQ(about(res, "render.dome.zzzzzzzzzz", Severity::warning)[0].message.find("did you"),
            std::string::npos);
}

TEST(ConfigUnknownKeys, SimulationTablesAreNotChecked) {
  expect_clean(load(R"(
[simulation]
runtime = 100.0
[grid]
resolution = [8]
[grid.boundaries]
fields = [["PERIODIC"]]
[grid.metric]
metric = "minkowski"
extra = 1
[output]
format = "hdf5"
[output.fields]
quantities = ["N"]
[[particles.species]]
label = "e"
)"));
}

// ---------------------------------------------------------------------------------------------
// Cross-key rules.

TEST(ConfigRules, ResolutionOverridesWidthAndHeight) {
  const LoadResult res = load("[render]\nwidth = 800\nheight = 600\nresolution = 512\n");
  expect_clean(res);
  EXPECT_EQ(res.config.render.width, 512);
  EXPECT_EQ(res.config.render.height, 512);
  EXPECT_EQ(res.config.render.resolution, 512);
  const LoadResult off = load("[render]\nwidth = 800\nheight = 600\nresolution = 0\n");
  EXPECT_EQ(off.config.render.width, 800);
  EXPECT_EQ(off.config.render.height, 600);
}

TEST(ConfigRules, LogNeedsPositiveMin) {
  const LoadResult zero = load(R"([[render.scene]]
field = "N"
log = true
min = 0.0
max = 10.0
)");
  expect_error(zero, "render.scene[0].min", 4, {"log", "min > 0"});
  // Without min the low end comes from the positive values: nothing to refuse. With
  // range = "fixed" the old default 0 holds, and the error points at the log key.
  expect_clean(load("[[render.scene]]\nfield = \"N\"\nlog = true\n"));
  expect_error(load("[[render.scene]]\nfield = \"N\"\nrange = \"fixed\"\nlog = true\n"), "render.scene[0].min", 4,
               {"min > 0"});
  expect_error(load("[[render.scene]]\nfield = \"N\"\nlog = true\nmin = -1\n"),
               "render.scene[0].min", 4);
  expect_clean(load("[[render.scene]]\nfield = \"N\"\nlog = true\nmin = 0.1\nmax = 100\n"));
}

TEST(ConfigRules, MinMustBeBelowMax) {
  const LoadResult res = load(R"([[render.scene]]
field = "N"
[[render.scene]]
field = "Rho"
min = 2.0
max = 2.0
)");
  expect_error(res, "render.scene[1].max", 6, {"2.0", "less than"});
  // A fixed min beyond the default max only matters once both ends are fixed.
  expect_clean(load("[[render.scene]]\nfield = \"N\"\nmin = 5\n"));
  expect_error(load("[[render.scene]]\nfield = \"N\"\nrange = \"fixed\"\nmin = 5\n"), "render.scene[0].max", 4);
}

TEST(ConfigRules, EndsNotGivenComeFromTheData) {
  const LoadResult r = load(R"([[render.scene]]
field = "N"
[[render.scene]]
field = "Rho"
min = 0.0
range_policy = "frame"
range_percentiles = [0.5, 99.5]
[[render.scene]]
field = "B3"
min = -1.0
max = 1.0
[[render.scene]]
field = "E3"
range = "auto"
min = -1.0
[[render.scene]]
field = "J3"
range = "fixed"
)");
  ASSERT_EQ(r.config.render.scenes.size(), 5u) << dump(r);
  const auto& s = r.config.render.scenes;
  EXPECT_TRUE(s[0].auto_min && s[0].auto_max);
  EXPECT_EQ(s[0].range_policy, RangePolicy::grow);  // the default: a movie's colours keep their meaning
  EXPECT_FALSE(s[1].auto_min);
  EXPECT_TRUE(s[1].auto_max);
  EXPECT_EQ(s[1].range_policy, RangePolicy::frame);
  ASSERT_TRUE(s[1].range_percentiles.has_value());
  EXPECT_EQ((*s[1].range_percentiles)[1], 99.5);
  EXPECT_FALSE(s[2].auto_min || s[2].auto_max);
  EXPECT_TRUE(s[3].auto_min && s[3].auto_max);  // range = "auto" wins over min, with a warning
  EXPECT_EQ(about(r, "render.scene[3].min", Severity::warning).size(), 1u) << dump(r);
  EXPECT_FALSE(s[4].auto_min || s[4].auto_max);
  EXPECT_EQ(s[4].min, 0.0);
  EXPECT_EQ(s[4].max, 1.0);
  // A log scene whose fixed max is not positive has no range to find below it.
  expect_error(load("[[render.scene]]\nfield = \"N\"\nlog = true\nmax = 0.0\n"), "render.scene[0].max", 4,
               {"max > 0"});
  // What an ignored end holds does not survive: range = "auto" with min = 5 reads as without it.
  const LoadResult a = load("[[render.scene]]\nfield = \"N\"\nrange = \"auto\"\nmin = 5.0\n");
  const LoadResult b = load("[[render.scene]]\nfield = \"N\"\nrange = \"auto\"\n");
  ASSERT_EQ(a.config.render.scenes.size(), 1u);
  EXPECT_EQ(a.config.render.scenes[0].min, b.config.render.scenes[0].min);
  // Policy keys on a scene with both ends fixed do nothing, and say so.
  const LoadResult fixed = load("[[render.scene]]\nfield = \"N\"\nmin = 0\nmax = 2\nrange_policy = \"first\"\n");
  EXPECT_EQ(about(fixed, "render.scene[0].range_policy", Severity::warning).size(), 1u) << dump(fixed);
  expect_error(load("[[render.scene]]\nfield = \"N\"\nrange_percentiles = [99.0, 1.0]\n"),
               "render.scene[0].range_percentiles", 3);
  expect_error(load("[[render.scene]]\nfield = \"N\"\nrange_policy = \"sometimes\"\n"),
               "render.scene[0].range_policy", 3, {"frame", "grow", "first"});
}

TEST(ConfigRules, AlphaControlPoints) {
  const LoadResult ok = load(R"([[render.scene]]
field = "N"
alpha = [[0.0, 0.0], [0.2, 0.15], [0.2, 0.3], [1, 0.6]]
)");
  expect_clean(ok);
  EXPECT_EQ(ok.config.render.scenes.at(0).alpha,
            (std::vector<AlphaPoint>{{0.0, 0.0}, {0.2, 0.15}, {0.2, 0.3}, {1.0, 0.6}}));
  const std::string head = "[[render.scene]]\nfield = \"N\"\nalpha = ";
  expect_error(load(head + "[[0.0, 0.0], [0.5, 1.2]]\n"), "render.scene[0].alpha[1][1]", 3,
               {"[0, 1]"});
  expect_error(load(head + "[[-0.1, 0.0]]\n"), "render.scene[0].alpha[0][0]", 3, {"[0, 1]"});
  expect_error(load(head + "[[0.5, 0.0], [0.4, 0.1]]\n"), "render.scene[0].alpha[1]", 3,
               {"0.4", "0.5", "decrease"});
  expect_error(load(head + "[[0.5, 0.0, 1.0]]\n"), "render.scene[0].alpha[0]", 3, {"3"});
  expect_error(load(head + "[0.5, 0.5]\n"), "render.scene[0].alpha[0]", 3, {"got float"});
  expect_error(load(head + "[]\n"), "render.scene[0].alpha", 3, {"at least one"});
}

TEST(ConfigRules, DomeNeedsASquareFrame) {
  const LoadResult res = load(R"([render]
width = 800
height = 600
[render.dome]
enable = true
)");
  expect_error(res, "render.dome.enable", 5, {"render.width", "render.height", "800", "600"});
  expect_clean(load("[render]\nwidth = 800\nheight = 600\nresolution = 1024\n"
                    "[render.dome]\nenable = true\n"));
  expect_clean(load("[render]\nwidth = 700\nheight = 700\n[render.dome]\nenable = true\n"));

  const LoadResult camera = load(R"([render]
width = 800
[render.camera]
mode = "dome"
[grid]
resolution = [8, 8, 8]
)");
  expect_error(camera, "render.camera.mode", 4, {"render.width", "render.height"});
  // The camera is not used by a 2D run, so its mode does not constrain the frame there.
  expect_clean(load("[render]\nwidth = 800\n[render.camera]\nmode = \"dome\"\n"
                    "[grid]\nresolution = [8, 8]\n"));
  // And the 2D dome does nothing in 3D: a warning, not an error.
  const LoadResult dome3d = load(
      "[render]\nwidth = 800\n[render.dome]\nenable = true\n[grid]\nresolution = [8, 8, 8]\n");
  EXPECT_TRUE(dome3d.ok()) << dump(dome3d);
  expect_warning(dome3d, "render.dome.enable", 4, {"3D"});
  // fit_frame shapes 2D slices only: in 3D and on a dome master it warns that it does nothing.
  expect_warning(load("[render]\nfit_frame = true\n[grid]\nresolution = [8, 8, 8]\n"), "render.fit_frame", 2,
                 {"2D"});
  expect_warning(load("[render]\nresolution = 64\nfit_frame = true\n[render.dome]\nenable = true\n"
                      "[grid]\nresolution = [8, 8]\n"),
                 "render.fit_frame", 3, {"dome"});
  expect_clean(load("[render]\nfit_frame = true\n[grid]\nresolution = [8, 4]\n"));
}

TEST(ConfigRules, MovingViewAndExtent) {
  expect_error(load("[render.extent]\nx2 = [3.0, 1.0]\n"), "render.extent.x2", 2,
               {"less than"});
  expect_error(load("[render.extent]\nx1 = [1.0, 1.0]\n"), "render.extent.x1", 2);
  expect_error(load("[render.moving_view]\nvelocity = [1, 0, 0]\n[grid]\nresolution = [8, 8]\n"),
               "render.moving_view.velocity", 2, {"3", "2D"});
  const LoadResult v2 = load("[render.moving_view]\nvelocity = [0.9, 0]\n");
  expect_clean(v2);
  EXPECT_EQ(v2.config.render.moving_view.velocity, (std::vector<double>{0.9, 0.0}));
  expect_clean(load("[render.moving_view]\nvelocity = []\n"));
}

TEST(ConfigRules, FieldLinesLogRangeRuleOnlyForAFixedRange) {
  expect_clean(load("[render.fieldlines]\nlog = true\n"));  // min = max = 0: automatic range
  expect_clean(load("[render.fieldlines]\nlog = true\nmin = 0\nmax = -1\n"));
  expect_clean(load("[render.fieldlines]\nlog = true\nmin = 0.1\nmax = 5\n"));
  expect_error(load("[render.fieldlines]\nlog = true\nmin = 0\nmax = 5\n"),
               "render.fieldlines.min", 3, {"min > 0"});
}

TEST(ConfigRules, FieldLinesNeeded) {
  EXPECT_FALSE(load("[[render.scene]]\nfield = \"N\"\n").config.render.fieldlines_needed());
  EXPECT_TRUE(load("[render.fieldlines]\nenable = true\n").config.render.fieldlines_needed());
  EXPECT_TRUE(load("[[render.scene]]\nfield = \"N\"\nfieldlines = true\n")
                  .config.render.fieldlines_needed());
  const LoadResult alone = load("[[render.scene]]\nfield = \"fieldlines\"\nprefix = \"Blines_\"\n");
  expect_clean(alone);
  EXPECT_TRUE(alone.config.render.fieldlines_needed());
  EXPECT_EQ(alone.config.render.scenes.at(0).request.quantity, Quantity::FieldLines);
}

TEST(ConfigRules, GridExtent) {
  const LoadResult cart = load("[grid]\nresolution = [16, 8]\nextent = [[0, 2], [-1, 1]]\n");
  expect_clean(cart);
  EXPECT_EQ(cart.config.simulation.grid.extent,
            (std::vector<std::array<double, 2>>{{0.0, 2.0}, {-1.0, 1.0}}));
  expect_error(load("[grid]\nresolution = [16, 8]\nextent = [[0, 2]]\n"), "grid.extent", 3,
               {"1", "2 axes"});
  expect_error(load("[grid]\nresolution = [16]\nextent = [[2, 0]]\n"), "grid.extent[0]", 3,
               {"less than"});
  expect_error(load("[grid]\nresolution = [16, 0]\n"), "grid.resolution[1]", 2, {"> 0"});
  const LoadResult sph = load(
      "[grid]\nresolution = [64, 32, 16]\nextent = [[1, 10]]\n"
      "[grid.metric]\nmetric = \"spherical\"\n");
  expect_clean(sph);
  ASSERT_EQ(sph.config.simulation.grid.extent.size(), 3u);
  EXPECT_EQ(sph.config.simulation.grid.extent[1], (std::array<double, 2>{0, std::numbers::pi}));
  EXPECT_EQ(sph.config.simulation.grid.extent[2],
            (std::array<double, 2>{0, 2 * std::numbers::pi}));
}

TEST(ConfigRules, CompositorModeIsOnlySetWhenWritten) {
  const LoadResult endpoint = load("[render.compositor]\nendpoint = \"tcp://h:1\"\n");
  expect_clean(endpoint);
  EXPECT_FALSE(endpoint.config.render.compositor.mode_set);
  const LoadResult embedded = load("[render.compositor]\nmode = \"embedded\"\n");
  EXPECT_TRUE(embedded.config.render.compositor.mode_set);
  EXPECT_EQ(embedded.config.render.compositor.mode, CompositorMode::embedded);
}

TEST(ConfigRules, EnabledWithoutCadenceWarnsOnce) {
  const LoadResult res = load("[render]\nenable = true\n[[render.scene]]\nfield = \"N\"\n");
  EXPECT_TRUE(res.ok());
  ASSERT_EQ(res.diagnostics.size(), 1u) << dump(res);
  EXPECT_EQ(res.diagnostics[0].severity, Severity::warning);
  EXPECT_EQ(res.diagnostics[0].line, 2);
  expect_clean(load("[render]\nenable = true\n[output]\ninterval = 5\n[[render.scene]]\nfield = \"N\"\n"));
}

// ---------------------------------------------------------------------------------------------
// Scenes.

TEST(ConfigScenes, FieldIsRequired) {
  const LoadResult res = load(R"([[render.scene]]
field = "N"

[[render.scene]]
label = "no field"
)");
  expect_error(res, "render.scene[1].field", 4, {"required"});
  ASSERT_EQ(res.config.render.scenes.size(), 1u);
  EXPECT_EQ(res.config.render.scenes[0].field, "N");
}

TEST(ConfigScenes, UnrenderableScenesAreDroppedWithAWarning) {
  const LoadResult res = load(R"([[render.scene]]
field = "Density"
[[render.scene]]
field = "B"
[[render.scene]]
field = "Bmag_1"
[[render.scene]]
field = "Vt"
[[render.scene]]
field = "Txy"
)");
  EXPECT_TRUE(res.ok()) << dump(res);
  expect_warning(res, "render.scene[0].field", 2, {"cannot be drawn", "Density"});
  expect_warning(res, "render.scene[1].field", 4, {"cannot be drawn", "component", "Bmag"});
  expect_warning(res, "render.scene[2].field", 6, {"cannot be drawn", "species"});
  expect_warning(res, "render.scene[3].field", 8, {"cannot be drawn", "grpic"});
  ASSERT_EQ(res.config.render.scenes.size(), 1u);
  EXPECT_EQ(res.config.render.scenes[0].field, "Txy");
  EXPECT_EQ(res.config.render.scenes[0].request.index, (std::array<int, 2>{1, 2}));
}

TEST(ConfigScenes, TimeVelocityWithGrpic) {
  const LoadResult res =
      load("[simulation]\nengine = \"grpic\"\n[[render.scene]]\nfield = \"Vt\"\n");
  expect_clean(res);
  ASSERT_EQ(res.config.render.scenes.size(), 1u);
  EXPECT_EQ(res.config.render.scenes[0].request.index[0], 0);
}

TEST(ConfigScenes, SpeciesIdsAreCheckedAgainstDeclaredSpecies) {
  const std::string species = "[[particles.species]]\nlabel = \"e-\"\n"
                              "[[particles.species]]\nlabel = \"e+\"\n";
  const LoadResult res = load(species + R"([[render.scene]]
field = "N_3"
[[render.scene]]
field = "Txy_1_2"
[[render.scene]]
field = "Rho_2_5"
)");
  EXPECT_TRUE(res.ok()) << dump(res);
  expect_warning(res, "render.scene[0].field", 6, {"skipped", "3", "2"});
  expect_warning(res, "render.scene[2].field", 10, {"skipped", "5"});
  ASSERT_EQ(res.config.render.scenes.size(), 1u);
  EXPECT_EQ(res.config.render.scenes[0].request.species, (std::vector<int>{1, 2}));

  // Without species tables the ids cannot be checked and are kept.
  const LoadResult unchecked = load("[[render.scene]]\nfield = \"N_7\"\n");
  expect_clean(unchecked);
  EXPECT_EQ(unchecked.config.render.scenes.at(0).request.species, (std::vector<int>{7}));
}

TEST(ConfigScenes, PrefixAndLabelDefaultToTheField) {
  const LoadResult res = load(R"([[render.scene]]
field = "Bmag"
[[render.scene]]
field = "N_1"
prefix = "dens_"
label = "N / n0"
[[render.scene]]
field = "Rho"
prefix = ""
)");
  expect_clean(res);
  const auto& s = res.config.render.scenes;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].prefix, "Bmag_");
  EXPECT_EQ(s[0].label, "Bmag");
  EXPECT_EQ(s[1].prefix, "dens_");
  EXPECT_EQ(s[1].label, "N / n0");
  EXPECT_EQ(s[2].prefix, "");
  EXPECT_EQ(s[2].label, "Rho");
  EXPECT_EQ(s[0].line, 1);
  EXPECT_EQ(s[1].line, 3);
  EXPECT_EQ(s[2].line, 7);
}

TEST(ConfigScenes, SceneKeys) {
  const LoadResult res = load(R"([[render.scene]]
field = "Ex"
min = -2
max = 2.5
colormap = "cmr.fusion"
colorbar_ticks = [-2, 0, 2]
fieldlines = true
)");
  expect_clean(res);
  const SceneConfig& s = res.config.render.scenes.at(0);
  EXPECT_EQ(s.min, -2.0);
  EXPECT_EQ(s.max, 2.5);
  EXPECT_EQ(s.colormap, "fusion");
  EXPECT_EQ(s.colorbar_ticks, (std::vector<double>{-2, 0, 2}));
  EXPECT_TRUE(s.fieldlines);
  EXPECT_EQ(s.request.quantity, Quantity::E);
  EXPECT_EQ(s.request.index[0], 1);
}

// ---------------------------------------------------------------------------------------------
// to_toml and the key reference.

Config without_lines(Config c) {
  for (SceneConfig& s : c.render.scenes) s.line = 0;
  return c;
}

TEST(ConfigToml, RoundTripGivesAnEqualConfig) {
  const LoadResult res = load(R"(
[simulation]
name = "jet \"A\"\twith escapes"
engine = "grpic"
[grid]
resolution = [96, 48]
extent = [[1.0, 30.0]]
[grid.metric]
metric = "kerr_schild"
ks_a = 0.9
[output]
interval = 7
[[particles.species]]
[[particles.species]]
[render]
enable = true
interval_time = 0.1
resolution = 640
background = [0.1, 0.2, 0.30000000000000004]
axis_labels = ["R", "Z"]
device = "gpu"
wire = "rgba8"
[render.extent]
x1 = [1.5, 12.0]
[render.moving_view]
velocity = [0.9, 0.0]
start_time = 1e-3
[render.camera]
mode = "dome"
position = [1, 2, 3]
dome_radius = 4.5
[render.fieldlines]
enable = true
color = [1, 0.5, 0]
min = 1e-7
max = 1e20
[render.dome]
enable = true
center = [0.5, -0.5]
projection = "gnomonic"
[render.compositor]
endpoint = "ipc:///tmp/h"
frame_timeout = 12.5
[[render.scene]]
field = "N_1_2"
log = true
min = 0.01
max = 100
colormap = "cmr.cosmic"
alpha = [[0, 0], [0.3, 0.1], [1, 0.7]]
colorbar_ticks = [0.01, 1, 100]
[[render.scene]]
field = "fieldlines"
label = "|B| \\ \"lines\""
[[render.scene]]
field = "Vt_2"
fieldlines = true
)");
  expect_clean(res);
  const std::string text = to_toml(res.config);
  const LoadResult back = load(text);
  expect_clean(back);
  EXPECT_TRUE(without_lines(back.config) == without_lines(res.config)) << text;
  EXPECT_EQ(to_toml(back.config), text);
  EXPECT_EQ(back.config.simulation.name, "jet \"A\"\twith escapes");
  EXPECT_EQ(back.config.render.scenes.at(1).label, "|B| \\ \"lines\"");
  EXPECT_EQ(back.config.render.background[2], 0.30000000000000004);
}

TEST(ConfigToml, DefaultsAreWrittenOutAndReadBack) {
  const LoadResult res =
      load("[render]\nenable = true\ninterval = 1\n[[render.scene]]\nfield = \"N\"\n");
  const std::string text = to_toml(res.config);
  // Compare with the alignment padding squeezed out.
  std::string squeezed;
  for (char c : text)
    if (c != ' ' || squeezed.empty() || squeezed.back() != ' ') squeezed += c;
  for (const char* line : {"\n[render.volume]\nsamples = 400\nstep_size = 0.0\n"
                           "early_term_alpha = 0.99\n",
                           "\ncolormap = \"inferno\"\n", "\nalpha = [[0.0, 0.0], [1.0, 0.5]]\n",
                           "\nprefix = \"N_\"\n", "\nwire = \"rgba16f\"\n", "\nwidth = 1024\n",
                           "\nengine = \"srpic\"\n", "\n# position : unset"})
    EXPECT_NE(squeezed.find(line), std::string::npos) << line << "\n" << text;
  const LoadResult back = load(text);
  expect_clean(back);
  EXPECT_TRUE(without_lines(back.config) == without_lines(res.config)) << text;
  // An empty configuration round-trips too.
  const LoadResult empty = load("");
  expect_clean(empty);
  const LoadResult empty_back = load(to_toml(empty.config));
  expect_clean(empty_back);
  EXPECT_TRUE(empty_back.config == empty.config);
}

// The wrong-type probe: every documented key, set to a table, must be reported as a type error
// on exactly that path (so the parser knows it) rather than as an unknown key.
TEST(ConfigReference, EveryDocumentedKeyIsParsed) {
  std::size_t keys = 0;
  for (const KeyInfo& k : key_reference()) {
    if (k.type == "table" || k.type == "array of tables") continue;
    ++keys;
    const std::size_t dot = k.key.rfind('.');
    std::string table = k.key.substr(0, dot);
    const std::string name = k.key.substr(dot + 1);
    std::string text, path = k.key;
    if (table == "render.scene[]") {
      text = "[[render.scene]]\n" + std::string(name == "field" ? "" : "field = \"N\"\n");
      path = "render.scene[0]." + name;
    } else {
      text = "[" + table + "]\n";
    }
    text += name + " = { probe = 1 }\n";
    const LoadResult r = load(text);
    EXPECT_EQ(about(r, path, Severity::error).size(), 1u) << k.key << "\n" << dump(r);
    EXPECT_TRUE(about(r, path, Severity::warning).empty()) << k.key;
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    EXPECT_FALSE(k.default_value.empty()) << k.key;
  }
  // The spec's keys (render 16 + extent 3 + moving_view 2 + volume 3 + camera 8 +
  // fieldlines 15 + dome 5 + scene 10), the issues' additions (render.device, render.wire,
  // render.device_threads, render.volume.preintegrate, render.colorbar_nice_ticks, compositor
  // 5, the scene's range, range_policy, range_percentiles and alpha_peaks, the volume's
  // shading and its 4 terms, the field lines' range_policy, render.fit_frame) and the
  // simulation keys read (simulation 2, grid 2, grid.metric 4, output 2).
  EXPECT_EQ(keys, 16u + 3 + 2 + 3 + 8 + 15 + 5 + 10 + 5 + 5 + 4 + 5 + 1 + 1 + 2 + 2 + 4 + 2);
}

TEST(ConfigReference, EntriesCarryTypeDefaultAndRange) {
  auto find = [](const std::string& key) -> const KeyInfo* {
    for (const KeyInfo& k : key_reference())
      if (k.key == key) return &k;
    return nullptr;
  };
  const KeyInfo* samples = find("render.volume.samples");
  ASSERT_NE(samples, nullptr);
  EXPECT_EQ(samples->type, "int");
  EXPECT_EQ(samples->default_value, "400");
  EXPECT_EQ(samples->range, "> 0");
  const KeyInfo* alpha = find("render.scene[].alpha");
  ASSERT_NE(alpha, nullptr);
  EXPECT_EQ(alpha->default_value, "[[0.0, 0.0], [1.0, 0.5]]");
  const KeyInfo* bin = find("render.fieldlines.bin");
  ASSERT_NE(bin, nullptr);
  EXPECT_EQ(bin->range, "[1, 16]");
  const KeyInfo* mode = find("render.camera.mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->range, "orthographic | perspective | dome");
  EXPECT_EQ(mode->default_value, "\"orthographic\"");
  const KeyInfo* bg = find("render.background");
  ASSERT_NE(bg, nullptr);
  EXPECT_EQ(bg->type, "array<float> [size 3]");
  EXPECT_NE(find("particles.species"), nullptr);
  // Keys are unique.
  std::set<std::string> seen;
  for (const KeyInfo& k : key_reference()) EXPECT_TRUE(seen.insert(k.key).second) << k.key;
}

// ---------------------------------------------------------------------------------------------
// The helio-config tool, run as a user would.

int run(const std::string& args) {
  const std::string cmd = "\"" HELIO_BINARY_DIR "/bin/helio-config\" " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = HELIO_BINARY_DIR "/test-tmp";
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(HelioConfigTool, ExitCodes) {
  ASSERT_TRUE(std::filesystem::exists(HELIO_BINARY_DIR "/bin/helio-config"))
      << "build the helio-config target";
  const std::string good = write_temp("config_good.toml",
                                      "[render]\nenable = true\ninterval = 5\ninterval_time = 2.0\n"
                                      "[[render.scene]]\nfield = \"Bmag\"\n");
  const std::string typo = write_temp("config_typo.toml",
                                      "[render]\nenable = true\ninterval = 5\nwidht = 3\n"
                                      "[[render.scene]]\nfield = \"Bmag\"\n");
  const std::string bad = write_temp("config_bad.toml", "[render]\nwidth = -3\n");
  const std::string broken = write_temp("config_broken.toml", "[render\n");
  EXPECT_EQ(run("check \"" + good + "\""), 0);  // a warning does not fail ...
  EXPECT_EQ(run("check \"" + typo + "\""), 1);  // ... a key of ours misspelt does: the run would not start
  EXPECT_EQ(run("show \"" + typo + "\""), 0);   // though the file loads
  EXPECT_EQ(run("check \"" + bad + "\""), 1);
  EXPECT_EQ(run("check \"" + broken + "\""), 1);
  EXPECT_EQ(run("check /nonexistent/x.toml"), 1);
  EXPECT_EQ(run("show \"" + good + "\""), 0);
  EXPECT_EQ(run("show \"" + bad + "\""), 1);
  EXPECT_EQ(run("reference"), 0);
  EXPECT_EQ(run("reference --markdown"), 0);
  EXPECT_EQ(run(""), 2);
  EXPECT_EQ(run("check"), 2);
  EXPECT_EQ(run("frobnicate x.toml"), 2);
}

// The summary line says what a run will do, as the lines above it do: a file that would draw
// nothing fails, and its summary counts errors instead of saying ok.
TEST(HelioConfigTool, TheSummaryNeverContradictsTheWarnings) {
  const auto summary = [](const std::string& name, const std::string& text, int want_rc) {
    const std::string file = write_temp(name + ".toml", text), out = HELIO_BINARY_DIR "/test-tmp/" + name + ".out";
    const std::string cmd = "\"" HELIO_BINARY_DIR "/bin/helio-config\" check \"" + file + "\" > \"" + out + "\"";
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, want_rc) << name;
    std::ifstream in(out);
    std::string last, line;
    while (std::getline(in, line)) last = line;
    return last;
  };
  const std::string scene = "[[render.scene]]\nfield = \"N\"\n";
  EXPECT_NE(summary("sum_on", "[render]\nenable = true\ninterval = 2\n" + scene, 0).find("ok, 0 warnings; rendering on, 1 scene"),
            std::string::npos);
  const std::string typo = summary("sum_typo", "[render]\nenable = true\nintervall = 2\n" + scene, 1);
  EXPECT_NE(typo.find("2 errors"), std::string::npos) << typo;  // no cadence, and the key that meant one
  EXPECT_EQ(typo.find("ok"), std::string::npos) << typo;
  EXPECT_NE(summary("sum_none", "[render]\nenable = true\ninterval = 2\n", 1).find("1 error"), std::string::npos);
  EXPECT_NE(summary("sum_off", "[render]\nenable = false\n", 0).find("rendering off"), std::string::npos);
}

TEST(HelioConfigTool, CheckPrintsCompilerStyleAndShowPrintsLoadableToml) {
  const std::string bad = write_temp("config_bad2.toml", "[render]\n\nwidth = -3\n");
  const std::string out = HELIO_BINARY_DIR "/test-tmp/config_bad2.out";
  const std::string cmd =
      "\"" HELIO_BINARY_DIR "/bin/helio-config\" check \"" + bad + "\" > \"" + out + "\"";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  const std::string printed((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(printed.find(bad + ":3: error: render.width: "), std::string::npos) << printed;
  EXPECT_NE(printed.find("1 error"), std::string::npos) << printed;

  const std::string good = write_temp("config_good2.toml",
                                      "[render]\nenable = true\ninterval = 2\n"
                                      "[[render.scene]]\nfield = \"Txy\"\n");
  const std::string shown = HELIO_BINARY_DIR "/test-tmp/config_good2.shown.toml";
  const std::string show = "\"" HELIO_BINARY_DIR "/bin/helio-config\" show \"" + good +
                           "\" > \"" + shown + "\"";
  ASSERT_EQ(std::system(show.c_str()), 0);
  const LoadResult a = load_config_file(good), b = load_config_file(shown);
  expect_clean(b);
  EXPECT_TRUE(without_lines(a.config) == without_lines(b.config));
}

}  // namespace
}  // namespace helio
