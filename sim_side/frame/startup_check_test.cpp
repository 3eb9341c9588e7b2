// The mistakes that would make a run draw less than its [render] table asks for: each is one
// problem naming its key, failed by helio-config check (an impact) and, unless the spec rules
// that the run goes on, refused by the renderer at its start.
#include "sim_side/frame/startup_check.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace helio {
namespace {

// A 3D run with one species and one scene that renders; a case appends to it or edits it.
const char* kBase3d = R"([simulation]
name = "t"
[grid]
resolution = [16, 16, 16]
extent = [[-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0]]
[[particles.species]]
label = "e-"
mass = 1.0
charge = -1.0
[render]
enable = true
interval = 2
width = 64
height = 64
)";

const char* kBase2d = R"([simulation]
name = "t"
[grid]
resolution = [16, 16]
extent = [[-1.0, 1.0], [-1.0, 1.0]]
[render]
enable = true
interval = 2
width = 64
height = 64
)";

struct StartupCase {
  const char* name;
  const char* base;
  std::string tail;        // appended to the base
  const char* key;         // of the one problem with an impact
  RenderImpact impact;     // refuses: the renderer does not start; skips: it warns and goes on
  std::vector<std::string> says;
  std::size_t problems = 1;  // with an impact, this one included
};

void PrintTo(const StartupCase& c, std::ostream* os) { *os << c.name; }

const std::string kScene = "[[render.scene]]\nfield = \"N\"\n";
constexpr RenderImpact R = RenderImpact::refuses;
constexpr RenderImpact S = RenderImpact::skips;

const std::vector<StartupCase>& cases() {
  static const std::vector<StartupCase> table = {
      {"no_scene", kBase3d, "", "render.enable", R, {"no [[render.scene]]"}},
      // Two problems: the table misspelt, and so no scene.
      {"scenes_spelt_as_entity_does_under_render", kBase3d, "[[render.scenes]]\nfield = \"N\"\n", "render.scenes", R,
       {"unknown table", "did you mean `scene`?"}, 2},
      {"unknown_key", kBase3d, kScene + "[render.volume]\nsampels = 200\n", "render.volume.sampels", R,
       {"unknown key", "did you mean `samples`?"}},
      {"unknown_table", kBase3d, kScene + "[render.camra]\nmode = \"perspective\"\n", "render.camra", R,
       {"unknown table", "did you mean `camera`?"}},
      {"unknown_scene_key", kBase3d, kScene + "colourmap = \"magma\"\n", "render.scene[0].colourmap", R,
       {"did you mean `colormap`?"}},
      {"component_typo", kBase3d, "[[render.scene]]\nfield = \"Jzz\"\n", "render.scene[0].field", R,
       {"cannot be drawn", "Jz"}},
      {"bare_vector", kBase3d, "[[render.scene]]\nfield = \"E\"\n", "render.scene[0].field", R,
       {"cannot be drawn", "vector", "Emag"}},
      {"time_component_in_sr", kBase3d, "[[render.scene]]\nfield = \"Vt\"\n", "render.scene[0].field", R,
       {"cannot be drawn", "grpic"}},
      // The spec's rule: an unknown species id skips that scene and the run goes on.
      {"unknown_species", kBase3d, kScene + "[[render.scene]]\nfield = \"N_3\"\n", "render.scene[1].field", S,
       {"scene skipped", "species 3 does not exist"}},
      {"two_scenes_one_file_name", kBase3d, kScene + kScene, "render.scene[1].prefix", R,
       {"same files as render.scene[0]", "prefix \"N_\""}},
      {"two_prefixes_alike", kBase3d, kScene + "[[render.scene]]\nfield = \"Bmag\"\nprefix = \"N_\"\n",
       "render.scene[1].prefix", R, {"same files"}},
      {"up_parallel_to_the_view", kBase3d,
       kScene + "[render.camera]\nmode = \"perspective\"\nposition = [0.0, 0.0, 5.0]\nlook_at = [0.0, 0.0, 0.0]\n"
                "up = [0.0, 0.0, 1.0]\n",
       "render.camera.up", R, {"parallel to the view direction", "every frame would fail"}},
      {"eye_on_the_target", kBase3d,
       kScene + "[render.camera]\nmode = \"perspective\"\nposition = [0.5, 0.5, 0.5]\nlook_at = [0.5, 0.5, 0.5]\n",
       "render.camera.position", R, {"coincides with render.camera.look_at"}},
      {"extent_outside_the_domain", kBase3d, kScene + "[render.extent]\nx1 = [5.0, 6.0]\n", "render.extent.x1", R,
       {"no width left"}},
      {"gnomonic_dome_at_180_degrees", kBase2d, kScene + "[render.dome]\nenable = true\nprojection = \"gnomonic\"\n",
       "render.dome.fov", R, {"gnomonic", "below 180"}},
  };
  return table;
}

std::string text(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const Diagnostic& d : ds) s += "  " + format(d, "run.toml") + "\n";
  return s;
}

class StartupProblems : public ::testing::TestWithParam<StartupCase> {};

TEST_P(StartupProblems, EachMistakeIsOneProblemNamingItsKey) {
  const StartupCase& c = GetParam();
  const std::string toml = std::string(c.base) + c.tail;
  const LoadResult r = load_config_string(toml, "run.toml");
  ASSERT_TRUE(r.ok()) << "the file loads: the mistake is the run's, not the syntax's\n" << text(r.diagnostics);
  const std::vector<Diagnostic> problems = startup_problems(r.config);
  std::vector<const Diagnostic*> found;
  std::size_t with_impact = 0;
  for (const Diagnostic& d : problems) {
    with_impact += d.impact != RenderImpact::none;
    if (d.key == c.key) found.push_back(&d);
  }
  EXPECT_EQ(with_impact, c.problems) << toml << "\n" << text(problems);
  ASSERT_EQ(found.size(), 1u) << toml << "\n" << text(problems);
  const Diagnostic& d = *found[0];
  EXPECT_EQ(d.key, c.key) << text(problems);
  EXPECT_EQ(d.impact, c.impact) << text(problems);
  EXPECT_EQ(d.severity, c.impact == R ? Severity::error : Severity::warning) << text(problems);
  for (const std::string& part : c.says)
    EXPECT_NE(d.message.find(part), std::string::npos) << "\"" << d.message << "\" lacks \"" << part << "\"";
  EXPECT_EQ(refuses_to_start(problems), c.impact == R);
}

INSTANTIATE_TEST_SUITE_P(Table, StartupProblems, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<StartupCase>& i) { return std::string(i.param.name); });

TEST(StartupProblems, AGoodFileAndAFileThatRendersNothingOnPurposeHaveNone) {
  const LoadResult good = load_config_string(std::string(kBase3d) + kScene, "run.toml");
  ASSERT_TRUE(good.ok());
  EXPECT_TRUE(startup_problems(good.config).empty()) << text(startup_problems(good.config));
  std::string off = std::string(kBase3d) + "[render.camra]\nmode = 1\n";
  off.replace(off.find("enable = true"), 13, "enable = false");
  const LoadResult r = load_config_string(off, "run.toml");
  EXPECT_TRUE(startup_problems(r.config).empty()) << "rendering off asks for nothing";
}

// The spec's other rule: [render.dome] in 3D warns and is ignored; the volume renders.
TEST(StartupProblems, The2dDomeIn3dOnlyWarns) {
  const LoadResult r = load_config_string(std::string(kBase3d) + kScene + "[render.dome]\nenable = true\n", "run.toml");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(startup_problems(r.config).empty());
  bool warned = false;
  for (const Diagnostic& d : r.diagnostics)
    warned |= d.severity == Severity::warning && d.key == "render.dome.enable" && d.impact == RenderImpact::none;
  EXPECT_TRUE(warned) << text(r.diagnostics);
}

// Entity's spelling of the table: [output.render] with [[output.render.scenes]].
TEST(StartupProblems, EntitysSpellingIsReadAsOursWithOneLine) {
  std::string entity = std::string(kBase3d);
  entity.replace(entity.find("[render]"), 8, "[output.render]");
  entity += "[[output.render.scenes]]\nfield = \"N\"\n";
  const LoadResult r = load_config_string(entity, "run.toml");
  ASSERT_TRUE(r.ok()) << text(r.diagnostics);
  ASSERT_EQ(r.config.render.scenes.size(), 1u);
  EXPECT_EQ(r.config.render.scenes[0].field, "N");
  EXPECT_EQ(r.config.render.interval, 2u);
  EXPECT_TRUE(startup_problems(r.config).empty()) << text(startup_problems(r.config));
  int notes = 0;
  for (const Diagnostic& d : r.diagnostics) notes += d.severity == Severity::info && d.key == "output.render";
  EXPECT_EQ(notes, 1) << text(r.diagnostics);
  // Both spellings at once: two tables for one thing, refused.
  const LoadResult both = load_config_string(std::string(kBase3d) + kScene + "[output.render]\nenable = true\n", "run.toml");
  EXPECT_FALSE(both.ok());
  EXPECT_NE(text(both.diagnostics).find("error: output.render: [output.render] (Entity's spelling) and [render] are both given"),
            std::string::npos)
      << text(both.diagnostics);
}

}  // namespace
}  // namespace helio
