#include "examples/demo_options.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace helio::demo {
namespace {

// A 2D Cartesian run with two species; `demo` is appended as the file's last lines, so its
// first line is line kDemoLine.
constexpr int kDemoLine = 9;
const char* kHead = R"([simulation]
name = "t"
[grid]
resolution = [64, 32]
extent = [[0.0, 1.0], [0.0, 0.5]]
[[particles.species]]
[[particles.species]]
charge = 2.0
)";

struct Loaded {
  LoadResult config;
  DemoLoad demo;
};

Loaded load(const std::string& demo, const std::string& head = kHead) {
  const std::string text = head + demo;
  Loaded l{load_config_string(text, "t.toml"), {}};
  l.demo = load_demo_string(text, "t.toml", l.config.config.simulation);
  return l;
}

std::string dump(const DemoLoad& r) {
  std::string s;
  for (const Diagnostic& d : r.diagnostics) s += format(d, "t.toml") + "\n";
  return s;
}

// Exactly one diagnostic of severity `s` on `key`, at `line`, containing every part.
void expect_one(const DemoLoad& r, Severity s, const std::string& key, int line, const std::vector<std::string>& parts) {
  std::vector<Diagnostic> found;
  for (const Diagnostic& d : r.diagnostics)
    if (d.key == key && d.severity == s) found.push_back(d);
  ASSERT_EQ(found.size(), 1u) << key << ":\n" << dump(r);
  EXPECT_EQ(found[0].line, line) << dump(r);
  for (const std::string& p : parts)
    EXPECT_NE(found[0].message.find(p), std::string::npos) << "\"" << found[0].message << "\" lacks \"" << p << "\"";
  if (s == Severity::error) {
    EXPECT_FALSE(r.ok());
  }
}

TEST(DemoOptions, DefaultsAndTheProblemThatFitsTheGrid) {
  const Loaded l = load("");
  ASSERT_TRUE(l.config.ok());
  EXPECT_TRUE(l.demo.ok()) << dump(l.demo);
  EXPECT_TRUE(l.demo.diagnostics.empty());
  const DemoOptions& o = l.demo.options;
  EXPECT_EQ(o.problem, ProblemKind::turbulence);  // the first that runs on 2D minkowski
  EXPECT_EQ(o.steps, 20);
  EXPECT_FALSE(o.steps_given);
  EXPECT_EQ(o.dt, 1.0);
  EXPECT_TRUE(o.decomposition.empty());
  ASSERT_EQ(o.species.size(), 2u);
  EXPECT_EQ(o.species[0].charge, -1.0);  // default electron
  EXPECT_EQ(o.species[1].charge, 2.0);   // as given
  EXPECT_EQ(o.species[1].mass, 1.0);

  const Loaded sph = load("", "[grid]\nresolution = [16, 16]\nextent = [[1.0, 10.0]]\n[grid.metric]\nmetric = \"spherical\"\n");
  EXPECT_EQ(sph.demo.options.problem, ProblemKind::magnetosphere) << dump(sph.demo);
  const Loaded ks = load("", "[grid]\nresolution = [16, 16]\nextent = [[1.5, 10.0]]\n[grid.metric]\nmetric = \"kerr_schild\"\nks_a = 0.5\n");
  EXPECT_EQ(ks.demo.options.problem, ProblemKind::accretion) << dump(ks.demo);
}

TEST(DemoOptions, ReadsEveryKey) {
  const Loaded l = load(R"([demo]
problem = "islands"
steps = 7
dt = 0.25
seed = -3
decomposition = [4, 2]
front_speed = 0.5
replay = "a/*.npy"
replay_vector = ["bx.npy", "by.npy", "bz.npy"]
compute_every_step = true
)");
  ASSERT_TRUE(l.demo.ok()) << dump(l.demo);
  const DemoOptions& o = l.demo.options;
  EXPECT_TRUE(o.compute_every_step);
  EXPECT_EQ(o.problem, ProblemKind::islands);
  EXPECT_EQ(o.steps, 7);
  EXPECT_TRUE(o.steps_given);
  EXPECT_EQ(o.dt, 0.25);
  EXPECT_EQ(o.seed, -3);
  EXPECT_EQ(o.decomposition, (std::vector<std::int64_t>{4, 2}));
  EXPECT_EQ(o.decomposition_line, kDemoLine + 5);
  EXPECT_EQ(o.front_speed, 0.5);
  EXPECT_EQ(o.replay, "a/*.npy");
  EXPECT_EQ(o.replay_vector, (std::vector<std::string>{"bx.npy", "by.npy", "bz.npy"}));
}

TEST(DemoOptions, WrongTypesNameKeyAndLine) {
  const Loaded l = load(R"([demo]
steps = "many"
dt = true
seed = 1.5
problem = 3
decomposition = 4
replay = 12
replay_vector = "b.npy"
front_speed = "fast"
compute_every_step = 1
)");
  expect_one(l.demo, Severity::error, "demo.steps", kDemoLine + 1, {"expected integer", "got string"});
  expect_one(l.demo, Severity::error, "demo.dt", kDemoLine + 2, {"expected float", "got bool"});
  expect_one(l.demo, Severity::error, "demo.seed", kDemoLine + 3, {"expected integer", "got float"});
  expect_one(l.demo, Severity::error, "demo.problem", kDemoLine + 4, {"expected string", "got integer"});
  expect_one(l.demo, Severity::error, "demo.decomposition", kDemoLine + 5, {"expected array of integers", "got integer"});
  expect_one(l.demo, Severity::error, "demo.replay", kDemoLine + 6, {"expected string"});
  expect_one(l.demo, Severity::error, "demo.replay_vector", kDemoLine + 7, {"array of 3 strings", "got string"});
  expect_one(l.demo, Severity::error, "demo.front_speed", kDemoLine + 8, {"expected float"});
  expect_one(l.demo, Severity::error, "demo.compute_every_step", kDemoLine + 9, {"expected bool", "got integer"});
}

TEST(DemoOptions, RangesNameKeyAndLine) {
  const Loaded l = load(R"([demo]
steps = -1
dt = 0.0
decomposition = [0, 2]
front_speed = 1.0
)");
  expect_one(l.demo, Severity::error, "demo.steps", kDemoLine + 1, {"-1 is out of range", ">= 0"});
  expect_one(l.demo, Severity::error, "demo.dt", kDemoLine + 2, {"0 is out of range", "> 0"});
  expect_one(l.demo, Severity::error, "demo.decomposition[0]", kDemoLine + 3, {"0 is out of range", ">= 1"});
  expect_one(l.demo, Severity::error, "demo.front_speed", kDemoLine + 4, {"in [0, 1)"});

  const Loaded neg = load("[demo]\ndt = -2\n");
  expect_one(neg.demo, Severity::error, "demo.dt", kDemoLine + 1, {"-2 is out of range"});
  const Loaded inf = load("[demo]\ndt = inf\n");
  expect_one(inf.demo, Severity::error, "demo.dt", kDemoLine + 1, {"finite"});
}

TEST(DemoOptions, DecompositionShapeAgainstTheGrid) {
  const Loaded len = load("[demo]\ndecomposition = [2, 2, 1]\n");
  expect_one(len.demo, Severity::error, "demo.decomposition", kDemoLine + 1, {"has 3 entries", "2D"});
  const Loaded wide = load("[demo]\ndecomposition = [1, 33]\n");  // the grid has 32 cells on axis 2
  expect_one(wide.demo, Severity::error, "demo.decomposition", kDemoLine + 1, {"33 ranks along axis 2", "only 32 cells"});
  const Loaded entry = load("[demo]\ndecomposition = [2, \"x\"]\n");
  expect_one(entry.demo, Severity::error, "demo.decomposition[1]", kDemoLine + 1, {"expected integer"});
}

TEST(DemoOptions, ProblemEnumListsValidValues) {
  const Loaded l = load("[demo]\nproblem = \"turbulance\"\n");
  expect_one(l.demo, Severity::error, "demo.problem", kDemoLine + 1,
             {"unknown problem \"turbulance\"", "\"turbulence\", \"islands\", \"magnetosphere\", \"accretion\""});
}

TEST(DemoOptions, ProblemMustSuitTheGrid) {
  const Loaded l = load("[demo]\nproblem = \"magnetosphere\"\n");
  expect_one(l.demo, Severity::error, "demo.problem", kDemoLine + 1, {"spherical or qspherical", "2D minkowski"});
  const Loaded one_d = load("", "[grid]\nresolution = [16]\nextent = [[0.0, 1.0]]\n");
  expect_one(one_d.demo, Severity::error, "demo.problem", 0, {"2D or 3D grid"});
}

TEST(DemoOptions, UnknownKeysWarnWithASuggestion) {
  const Loaded l = load("[demo]\nstpes = 3\nwibble = 1\n");
  EXPECT_TRUE(l.demo.ok()) << dump(l.demo);  // ignored, not fatal, like unknown [render] keys
  expect_one(l.demo, Severity::warning, "demo.stpes", kDemoLine + 1, {"unknown key", "did you mean `steps`?"});
  expect_one(l.demo, Severity::warning, "demo.wibble", kDemoLine + 2, {"keys here:", "problem", "replay_vector"});
}

TEST(DemoOptions, ReplayListsAndEmptyStrings) {
  const Loaded two = load("[demo]\nreplay_vector = [\"a\", \"b\"]\n");
  expect_one(two.demo, Severity::error, "demo.replay_vector", kDemoLine + 1, {"has 2 entries", "expected 3"});
  const Loaded bad = load("[demo]\nreplay_vector = [\"a\", 2, \"c\"]\n");
  expect_one(bad.demo, Severity::error, "demo.replay_vector[1]", kDemoLine + 1, {"expected string"});
  const Loaded empty = load("[demo]\nreplay = \"\"\n");
  expect_one(empty.demo, Severity::error, "demo.replay", kDemoLine + 1, {"is empty"});
}

TEST(DemoOptions, DemoMustBeATableAndSpeciesValuesAreChecked) {
  const Loaded l = load("", std::string("demo = 3\n") + kHead);  // a root key: before any table
  expect_one(l.demo, Severity::error, "demo", 1, {"expected a table", "got integer"});

  const Loaded sp = load("", R"([grid]
resolution = [8, 8]
extent = [[0.0, 1.0], [0.0, 1.0]]
[[particles.species]]
mass = "heavy"
[[particles.species]]
mass = -1.0
charge = "plus"
)");
  expect_one(sp.demo, Severity::error, "particles.species[0].mass", 5, {"expected float", "got string"});
  expect_one(sp.demo, Severity::error, "particles.species[1].mass", 7, {"-1 is out of range", ">= 0"});
  expect_one(sp.demo, Severity::error, "particles.species[1].charge", 8, {"expected float"});
}

TEST(DemoOptions, SyntaxErrorsAreReportedNotThrown) {
  SimulationConfig sim;
  const DemoLoad r = load_demo_string("[demo\nsteps = 1\n", "t.toml", sim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].line, 1);
  const DemoLoad missing = load_demo_file("/nonexistent/demo.toml", sim);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.diagnostics[0].message.find("/nonexistent/demo.toml"), std::string::npos);
}

}  // namespace
}  // namespace helio::demo
