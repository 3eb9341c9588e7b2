// Broken configurations, one mistake per file: each must give exactly one diagnostic of the
// stated severity, on the stated key path and line, whose text says what is wrong (and, for a
// choice, what would be right). The table is the record of what a user sees; the compiler-style
// line ("run.toml:LINE: error: KEY: ...") is what helio-config prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "proto/messages.hpp"
#include "proto/tile.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/overlay/frame_overlay.hpp"

namespace helio {
namespace {

struct BadCase {
  const char* name;
  const char* toml;
  Severity severity;
  const char* key;   // full key path of the diagnostic ("" for a syntax error)
  int line;
  std::vector<std::string> says;  // fragments the message must contain
};

// gtest prints a failing parameter with this (the case's name, not its bytes).
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

constexpr Severity E = Severity::error;
constexpr Severity W = Severity::warning;

// Two species, so species ids can be checked; a 2D grid unless a case sets its own.
const std::vector<BadCase>& cases() {
  static const std::vector<BadCase> table = {
      // --- wrong types -----------------------------------------------------------------------
      {"bool_given_string", "[render]\nenable = \"yes\"\n", E, "render.enable", 2,
       {"expected bool", "got string"}},
      {"bool_given_integer", "[render]\ntime_label = 1\n", E, "render.time_label", 2,
       {"expected bool", "got integer"}},
      {"integer_given_float", "[render]\nwidth = 512.5\n", E, "render.width", 2,
       {"expected integer", "got float"}},
      {"integer_given_string", "[render]\ninterval = \"10\"\n", E, "render.interval", 2,
       {"expected integer", "got string"}},
      {"float_given_bool", "[render.compositor]\nframe_timeout = true\n", E,
       "render.compositor.frame_timeout", 2, {"expected float", "got bool"}},
      {"float_given_date", "[render]\ninterval_time = 1979-05-27\n", E, "render.interval_time", 2,
       {"expected float", "got date/time"}},
      {"string_given_integer", "[simulation]\nname = 42\n", E, "simulation.name", 2,
       {"expected string", "got integer"}},
      {"array_given_string", "[render]\nbackground = \"black\"\n", E, "render.background", 2,
       {"array of 3 floats", "got string"}},
      {"array_element_type", "[render.camera]\nposition = [0, \"1\", 0]\n", E,
       "render.camera.position[1]", 2, {"expected float", "got string"}},
      {"string_array_element_type", "[render]\naxis_labels = [\"r\", 2]\n", E,
       "render.axis_labels[1]", 2, {"expected string", "got integer"}},
      {"integer_array_element_type", "[grid]\nresolution = [16.5, 16]\n", E, "grid.resolution[0]",
       2, {"expected integer", "got float"}},
      {"scene_float_given_string", "[[render.scene]]\nfield = \"N\"\nmin = \"low\"\n", E,
       "render.scene[0].min", 3, {"expected float", "got string"}},
      {"scene_ticks_not_array", "[[render.scene]]\nfield = \"N\"\ncolorbar_ticks = 5\n", E,
       "render.scene[0].colorbar_ticks", 3, {"array of floats", "got integer"}},
      {"pair_given_number", "[render.extent]\nx1 = 5\n", E, "render.extent.x1", 2,
       {"array of 2 floats", "got integer"}},
      {"table_given_array", "[render]\nvolume = [1, 2]\n", E, "render.volume", 2,
       {"expected a table", "got array"}},
      {"scene_as_plain_table", "[render.scene]\nfield = \"N\"\n", E, "render.scene", 1,
       {"[[render.scene]]", "got table"}},
      {"scene_array_of_strings", "[render]\nscene = [\"N\"]\n", E, "render.scene[0]", 2,
       {"expected a table", "got string"}},
      {"integer_too_large", "[render.fieldlines]\nmax_steps = 99999999999\n", E,
       "render.fieldlines.max_steps", 2, {"99999999999", "2147483647"}},

      // --- out of range ----------------------------------------------------------------------
      {"width_zero", "[render]\nwidth = 0\n", E, "render.width", 2, {"0 is out of range", "[1, 32768]"}},
      {"height_negative", "[render]\nheight = -1\n", E, "render.height", 2, {"-1", "[1, 32768]"}},
      {"width_beyond_the_wire_limit", "[render]\nwidth = 100000\n", E, "render.width", 2,
       {"100000", "32768"}},
      {"resolution_beyond_the_wire_limit", "[render]\nresolution = 40000\n", E,
       "render.resolution", 2, {"40000", "32768"}},
      {"n_lut_one", "[render]\nn_lut = 1\n", E, "render.n_lut", 2, {"1", "[2, 65536]"}},
      {"n_lut_beyond_the_wire_limit", "[render]\nn_lut = 1000000\n", E, "render.n_lut", 2,
       {"1000000", "[2, 65536]"}},
      {"background_channel", "[render]\nbackground = [0, 0, 2]\n", E, "render.background[2]", 2,
       {"2", "[0, 1]"}},
      {"interval_negative", "[render]\ninterval = -4\n", E, "render.interval", 2, {"-4", ">= 0"}},
      {"axis_ticks_one", "[render]\naxis_ticks = 1\n", E, "render.axis_ticks", 2, {">= 2"}},
      {"samples_zero", "[render.volume]\nsamples = 0\n", E, "render.volume.samples", 2, {"> 0"}},
      {"early_term_alpha_negative", "[render.volume]\nearly_term_alpha = -0.5\n", E,
       "render.volume.early_term_alpha", 2, {"-0.5", "[0, 1]"}},
      {"fov_180", "[render.camera]\nfov = 180\n", E, "render.camera.fov", 2, {"180", "(0, 180)"}},
      {"dome_fov_zero", "[render.camera]\ndome_fov = 0\n", E, "render.camera.dome_fov", 2,
       {"(0, 360]"}},
      {"bin_zero", "[render.fieldlines]\nbin = 0\n", E, "render.fieldlines.bin", 2, {"[1, 16]"}},
      {"tube_px_zero", "[render.fieldlines]\ntube_px = 0\n", E, "render.fieldlines.tube_px", 2,
       {"> 0"}},
      {"dome_fov_over_180", "[render.dome]\nfov = 200\n", E, "render.dome.fov", 2,
       {"200", "(0, 180]"}},
      {"frame_timeout_negative", "[render.compositor]\nframe_timeout = -1\n", E,
       "render.compositor.frame_timeout", 2, {"-1", "(0, 86400]"}},
      {"frame_timeout_beyond_a_day", "[render.compositor]\nframe_timeout = 1e6\n", E,
       "render.compositor.frame_timeout", 2, {"(0, 86400]"}},
      {"spin_one", "[grid.metric]\nks_a = 1.0\n", E, "grid.metric.ks_a", 2, {"[0, 1)"}},
      {"resolution_entry_zero", "[grid]\nresolution = [0, 16]\n", E, "grid.resolution[0]", 2,
       {"> 0"}},
      {"min_nan", "[[render.scene]]\nfield = \"N\"\nmin = nan\n", E, "render.scene[0].min", 3,
       {"finite", "nan"}},
      {"extent_infinite", "[render.extent]\nx1 = [0, inf]\n", E, "render.extent.x1[1]", 2,
       {"finite", "inf"}},
      {"camera_position_negative_infinity", "[render.camera]\nposition = [-inf, 0, 0]\n", E,
       "render.camera.position[0]", 2, {"finite", "-inf"}},
      {"alpha_above_one", "[[render.scene]]\nfield = \"N\"\nalpha = [[0, 0], [1, 1.5]]\n", E,
       "render.scene[0].alpha[1][1]", 3, {"1.5", "[0, 1]"}},

      // --- unknown values of a choice --------------------------------------------------------
      {"camera_mode", "[render.camera]\nmode = \"fisheye\"\n", E, "render.camera.mode", 2,
       {"\"fisheye\"", "orthographic", "perspective", "dome"}},
      {"wire", "[render]\nwire = \"png\"\n", E, "render.wire", 2, {"\"png\"", "rgba8", "rgba16f"}},
      {"scene_colormap", "[[render.scene]]\nfield = \"N\"\ncolormap = \"jet\"\n", E,
       "render.scene[0].colormap", 3, {"\"jet\"", "viridis", "cool2warm"}},
      {"metric", "[grid.metric]\nmetric = \"schwarzschild\"\n", E, "grid.metric.metric", 2,
       {"\"schwarzschild\"", "minkowski", "kerr_schild"}},
      {"engine", "[simulation]\nengine = \"pic\"\n", E, "simulation.engine", 2,
       {"\"pic\"", "srpic", "grpic"}},
      {"dome_projection", "[render.dome]\nprojection = \"mercator\"\n", E,
       "render.dome.projection", 2, {"\"mercator\"", "equidistant", "stereographic"}},
      {"compositor_mode", "[render.compositor]\nmode = \"remote\"\n", E, "render.compositor.mode",
       2, {"\"remote\"", "external", "embedded"}},
      {"fieldlines_field", "[render.fieldlines]\nfield = \"A\"\n", E, "render.fieldlines.field", 2,
       {"\"A\"", "B", "E", "J"}},
      {"device", "[render]\ndevice = \"tpu\"\n", E, "render.device", 2,
       {"\"tpu\"", "auto", "cpu", "gpu", "<platform>:<device>"}},
      {"cmr_prefix_on_a_builtin_map", "[[render.scene]]\nfield = \"N\"\ncolormap = \"cmr.viridis\"\n",
       E, "render.scene[0].colormap", 3, {"cmr.viridis", "\"cmr.\" prefix"}},

      // --- typos (unknown keys warn with the nearest key) -------------------------------------
      {"typo_render_key", "[render]\nwidht = 512\n", W, "render.widht", 2, {"`width`"}},
      {"typo_table_name", "[render.camra]\nmode = \"dome\"\n", W, "render.camra", 1, {"`camera`"}},
      {"typo_scene_key", "[[render.scene]]\nfield = \"N\"\ncolourmap = \"gray\"\n", W,
       "render.scene[0].colourmap", 3, {"`colormap`"}},
      {"typo_volume_key", "[render.volume]\nsample = 10\n", W, "render.volume.sample", 2,
       {"`samples`"}},
      {"typo_fieldlines_key", "[render.fieldlines]\nseedpx = 4\n", W, "render.fieldlines.seedpx",
       2, {"`seed_px`"}},
      {"typo_compositor_key", "[render.compositor]\nframe_timout = 4\n", W,
       "render.compositor.frame_timout", 2, {"`frame_timeout`"}},

      // --- contradictory keys ----------------------------------------------------------------
      {"dome_with_a_non_square_frame",
       "[grid]\nresolution = [8, 8]\n[render]\nwidth = 800\nheight = 600\n[render.dome]\nenable = true\n",
       E, "render.dome.enable", 7, {"square", "800", "600"}},
      {"dome_camera_with_a_non_square_frame",
       "[grid]\nresolution = [8, 8, 8]\n[render]\nheight = 256\n[render.camera]\nmode = \"dome\"\n", E,
       "render.camera.mode", 6, {"square", "1024", "256"}},
      {"log_with_min_zero", "[[render.scene]]\nfield = \"N\"\nlog = true\nmin = 0\nmax = 10\n", E,
       "render.scene[0].min", 4, {"log = true", "min > 0", "0"}},
      {"log_with_min_negative", "[[render.scene]]\nfield = \"N\"\nlog = true\nmin = -2\nmax = 10\n",
       E, "render.scene[0].min", 4, {"min > 0", "-2"}},
      {"log_with_the_fixed_default_min", "[[render.scene]]\nfield = \"N\"\nrange = \"fixed\"\nlog = true\n", E,
       "render.scene[0].min", 4, {"min > 0"}},
      {"range_neither_auto_nor_fixed", "[[render.scene]]\nfield = \"N\"\nrange = \"full\"\n", E,
       "render.scene[0].range", 3, {"auto", "fixed"}},
      {"min_equals_max", "[[render.scene]]\nfield = \"N\"\nmin = 2\nmax = 2\n", E,
       "render.scene[0].max", 4, {"min (2", "less than max"}},
      {"fieldlines_log_with_a_fixed_range_from_zero",
       "[render.fieldlines]\nlog = true\nmin = 0\nmax = 5\n", E, "render.fieldlines.min", 3,
       {"log = true", "min > 0"}},
      {"extent_reversed", "[render.extent]\nx2 = [3.0, 1.0]\n", E, "render.extent.x2", 2,
       {"lo (3", "less than hi (1"}},
      {"grid_extent_axes", "[grid]\nresolution = [16, 8]\nextent = [[0, 1], [0, 1], [0, 1]]\n", E,
       "grid.extent", 3, {"3 [lo, hi] pairs", "2 axes"}},
      {"grid_extent_without_resolution", "[grid]\nextent = [[0, 1]]\n", E, "grid.extent", 2,
       {"without grid.resolution"}},
      {"moving_view_3d_velocity_on_a_2d_grid",
       "[grid]\nresolution = [8, 8]\n[render.moving_view]\nvelocity = [1, 0, 0]\n", E,
       "render.moving_view.velocity", 4, {"3 components", "2D"}},
      {"alpha_positions_decrease", "[[render.scene]]\nfield = \"N\"\nalpha = [[0.5, 0], [0.2, 1]]\n",
       E, "render.scene[0].alpha[1]", 3, {"0.2", "0.5", "must not decrease"}},
      {"interval_and_interval_time",
       "[render]\nenable = true\ninterval = 10\ninterval_time = 2.0\n[[render.scene]]\nfield = \"N\"\n", W,
       "render.interval_time", 4, {"render.interval", "ignored"}},
      {"enabled_without_cadence", "[render]\nenable = true\n[[render.scene]]\nfield = \"N\"\n", W,
       "render.interval", 2, {"no cadence", "rendering stays off"}},
      {"enabled_without_scenes", "[render]\nenable = true\ninterval = 5\n", W, "render.enable", 2,
       {"no [[render.scene]]", "nothing will be rendered"}},

      // --- missing required keys ---------------------------------------------------------------
      {"scene_without_field", "[[render.scene]]\nlabel = \"density\"\n", E, "render.scene[0].field",
       1, {"required"}},
      {"second_scene_without_field",
       "[[render.scene]]\nfield = \"N\"\n\n[[render.scene]]\nmin = 1\nmax = 2\n", E,
       "render.scene[1].field", 4, {"required"}},

      // --- names the compositor would refuse -----------------------------------------------------
      {"simulation_name_with_a_slash", "[simulation]\nname = \"runs/a\"\n", E, "simulation.name", 2,
       {"\"runs/a\"", "folder name"}},
      {"simulation_name_dot_dot", "[simulation]\nname = \"..\"\n", E, "simulation.name", 2,
       {"\"..\"", "folder name"}},
      {"simulation_name_empty", "[simulation]\nname = \"\"\n", E, "simulation.name", 2,
       {"empty"}},
      {"prefix_with_a_slash", "[[render.scene]]\nfield = \"N\"\nprefix = \"../N_\"\n", E,
       "render.scene[0].prefix", 3, {"\"../N_\"", "path separator"}},

      // --- bad species and fields (a warning; the scene is skipped) ----------------------------
      {"species_not_declared",
       "[[particles.species]]\n[[particles.species]]\n[[render.scene]]\nfield = \"N_3\"\n", W,
       "render.scene[0].field", 4, {"skipped", "species 3", "declares 2"}},
      {"species_zero", "[[render.scene]]\nfield = \"N_0\"\n", W, "render.scene[0].field", 2,
       {"cannot be drawn", "N_0"}},
      {"species_not_a_number", "[[render.scene]]\nfield = \"Rho_e\"\n", W, "render.scene[0].field", 2,
       {"cannot be drawn", "Rho_e"}},
      {"vector_field_without_component", "[[render.scene]]\nfield = \"B\"\n", W,
       "render.scene[0].field", 2, {"cannot be drawn", "component"}},
      {"electric_field_without_component", "[[render.scene]]\nfield = \"E\"\n", W,
       "render.scene[0].field", 2, {"cannot be drawn", "component"}},
      {"current_without_component", "[[render.scene]]\nfield = \"J\"\n", W, "render.scene[0].field",
       2, {"cannot be drawn", "component"}},
      {"unknown_field", "[[render.scene]]\nfield = \"Density\"\n", W, "render.scene[0].field", 2,
       {"cannot be drawn", "Density"}},
      {"empty_field", "[[render.scene]]\nfield = \"\"\n", W, "render.scene[0].field", 2,
       {"cannot be drawn", "empty"}},
      {"time_velocity_in_srpic", "[[render.scene]]\nfield = \"Vt\"\n", W, "render.scene[0].field",
       2, {"cannot be drawn", "grpic"}},
      {"field_component_out_of_range", "[[render.scene]]\nfield = \"Bw\"\n", W,
       "render.scene[0].field", 2, {"cannot be drawn", "Bw"}},

      // --- TOML syntax ------------------------------------------------------------------------
      // In our words: the key or table involved, and what to write (toml_syntax.hpp).
      {"missing_value", "[render]\nenable = true\nwidth = \n", E, "render.width", 3,
       {"invalid TOML", "no value after \"=\""}},
      {"duplicate_key", "[render]\nwidth = 10\nwidth = 12\n", E, "render.width", 3,
       {"invalid TOML", "\"width\" is set twice: lines 2 and 3"}},
      {"duplicate_key_in_a_scene", "[[render.scene]]\nfield = \"N\"\n[[render.scene]]\nmin = 0\nmin = 1\n", E,
       "render.scene[1].min", 5, {"\"min\" is set twice: lines 4 and 5"}},
      {"unclosed_table_header", "[render\n", E, "render", 1, {"invalid TOML", "missing \"]\" closing the table header [render"}},
      {"unclosed_array_table_header", "[[render.scene]\nfield = \"N\"\n", E, "render.scene", 1,
       {"missing \"]]\" closing the table header [[render.scene]"}},
      {"unterminated_string", "[simulation]\nname = \"abc\n", E, "simulation.name", 2,
       {"invalid TOML", "no closing \""}},
      {"bool_written_yes", "[render]\nenable = yes\n", E, "render.enable", 2,
       {"got yes", "booleans are true and false"}},
      {"bool_capitalized", "[render]\naxes = True\n", E, "render.axes", 2, {"got True", "lower case"}},
      {"string_without_quotes", "[[render.scene]]\nfield = \"N\"\ncolormap = viridis\n", E,
       "render.scene[0].colormap", 3, {"got viridis", "needs quotes: \"viridis\""}},
      {"key_without_equals", "[render]\nwidth 512\n", E, "render.width", 2, {"expected \"=\" after the key \"width\""}},
      {"text_after_a_value", "[render]\nwidth = 5x12\n", E, "render.width", 2, {"unexpected text after the value"}},
      {"table_declared_twice", "[render]\nenable = true\n[render]\n", E, "render", 3,
       {"[render] is declared twice: lines 1 and 3"}},
      {"array_not_closed", "[render]\nbackground = [0.1, 0.2\n", E, "render.background", 3,
       {"the array opened on line 2 is not closed"}},
      {"inline_table_not_closed", "[render]\nextent = {x1 = [0.0, 1.0]\n", E, "render.extent", 2,
       {"\"}\" is missing"}},
      {"table_after_array_of_tables", "[[render.scene]]\nfield = \"N\"\n[render.scene]\n", E, "render.scene", 3,
       {"conflicts with the array of tables [[render.scene]] on line 1"}},
      // Latin-1 where UTF-8 belongs: inside a literal string it made toml11 read out of bounds
      // (the fuzzer's find, sim_side/config/fuzz/corpus/latin1_literal.toml); refused before parsing.
      {"latin1_in_literal_string", "[simulation]\nname = 'caf\xe9'\n", E, "", 2,
       {"invalid TOML", "byte 0xE9 at column 12 is not UTF-8"}},
      {"truncated_utf8_in_comment", "# \xe2\x82\n[render]\n", E, "", 1, {"byte 0xE2 at column 3", "UTF-8"}},
  };
  return table;
}

std::string all_diagnostics(const LoadResult& r) {
  std::string s;
  for (const Diagnostic& d : r.diagnostics) s += "  " + format(d, "run.toml") + "\n";
  return s;
}

class BadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadConfig, GivesOneMessageNamingTheKeyAndLine) {
  const BadCase& c = GetParam();
  const LoadResult r = load_config_string(c.toml, "run.toml");
  std::vector<const Diagnostic*> of_kind;
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == c.severity) of_kind.push_back(&d);
  ASSERT_EQ(of_kind.size(), 1u) << "one " << (c.severity == E ? "error" : "warning")
                                << " expected for\n" << c.toml << "got:\n" << all_diagnostics(r);
  const Diagnostic& d = *of_kind[0];
  EXPECT_EQ(d.key, c.key) << all_diagnostics(r);
  EXPECT_EQ(d.line, c.line) << all_diagnostics(r);
  for (const std::string& part : c.says)
    EXPECT_NE(d.message.find(part), std::string::npos) << "\"" << d.message << "\" lacks \"" << part << "\"";
  // Errors fail the load; a warning alone does not.
  EXPECT_EQ(r.ok(), c.severity != E) << all_diagnostics(r);
  // The line a user reads starts with the place and the key.
  const std::string where = "run.toml:" + std::to_string(c.line) + (d.column > 0 ? ":" + std::to_string(d.column) : "") +
                            (c.severity == E ? ": error: " : ": warning: ");
  EXPECT_EQ(format(d, "run.toml").rfind(where + (d.key.empty() ? "" : d.key + ": "), 0), 0u) << format(d, "run.toml");
}

INSTANTIATE_TEST_SUITE_P(Table, BadConfig, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST(BadConfigTable, CoversAtLeastFiftyDistinctMistakes) {
  EXPECT_GE(cases().size(), 50u);
  std::vector<std::string> names;
  for (const BadCase& c : cases()) names.emplace_back(c.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate case name";
}

// One scene more than the wire carries is an error on that scene, not a failure at run time.
TEST(BadConfigTable, OneSceneTooManyIsNamed) {
  std::string text;
  for (std::uint32_t i = 0; i <= proto::kMaxScenes; ++i) text += "[[render.scene]]\nfield = \"N\"\n";
  const LoadResult r = load_config_string(text, "run.toml");
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_diagnostics(r);
  EXPECT_EQ(r.diagnostics[0].key, "render.scene[256]");
  EXPECT_EQ(r.diagnostics[0].line, 2 * 256 + 1);
  EXPECT_NE(r.diagnostics[0].message.find("at most 256 scenes (257 given)"), std::string::npos) << r.diagnostics[0].message;
  text.resize(text.size() - std::string("[[render.scene]]\nfield = \"N\"\n").size());
  EXPECT_TRUE(load_config_string(text, "run.toml").ok());
}

// The largest frame the loader accepts still fits the wire's canvas limit with every margin
// (axes, outside colorbar) around it, so a configuration that loads can always be sent.
TEST(BadConfigTable, TheLargestAcceptedFrameFitsTheWire) {
  const LoadResult r = load_config_string(
      "[grid]\nresolution = [8, 8]\n[render]\nresolution = 32768\naxes = true\ncolorbar_outside = true\n"
      "n_lut = 65536\n[render.compositor]\nframe_timeout = 86400\n",
      "run.toml");
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  const CanvasLayout layout = frame_canvas_layout(r.config);
  EXPECT_LE(static_cast<std::uint32_t>(layout.width), proto::kMaxCanvasSide);
  EXPECT_LE(static_cast<std::uint32_t>(layout.height), proto::kMaxCanvasSide);
  EXPECT_GT(layout.width, 32768);  // the margins are there
}

}  // namespace
}  // namespace helio
