// Reads [demo] with toml11 (v3 API) key by key: each value is type-checked, range-checked and
// located, unknown keys get a suggestion, so a mistake in the demo's table reads like one in
// [render].
#include "examples/demo_options.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim_side/geometry/metric.hpp"
#include "sim_side/config/toml_value.hpp"

namespace helio::demo {
namespace {

using Value = toml::value;

constexpr ProblemKind kProblems[] = {ProblemKind::turbulence, ProblemKind::islands, ProblemKind::magnetosphere,
                                     ProblemKind::accretion};
constexpr const char* kKeys[] = {"problem", "steps", "dt", "seed", "decomposition", "front_speed", "replay",
                                 "replay_vector", "compute_every_step"};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Levenshtein distance with adjacent swaps counted as one edit.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

class Reader {
 public:
  Reader(DemoLoad& out, const SimulationConfig& sim) : out_(out), sim_(sim) {}

  void read(const Value& root) {
    bool problem_given = false;
    if (root.contains("demo")) {
      const Value& demo = root.at("demo");
      if (!demo.is_table())
        error("demo", toml_line(demo), "expected a table, got " + toml_type_name(demo));
      else
        problem_given = read_demo(demo);
    }
    read_species(root);
    DemoOptions& o = out_.options;
    if (!problem_given) {
      const auto fits = std::find_if(std::begin(kProblems), std::end(kProblems),
                                     [&](ProblemKind p) { return problem_mismatch(p, sim_.grid).empty(); });
      if (fits == std::end(kProblems))
        error("demo.problem", 0, "no demo problem runs on this grid (" + problem_mismatch(ProblemKind::turbulence, sim_.grid) + ")");
      else
        o.problem = *fits;
    }
  }

 private:
  // Returns whether demo.problem was given (valid or not: a bad one is not replaced by a guess).
  bool read_demo(const Value& demo) {
    DemoOptions& o = out_.options;
    bool problem_given = false;
    for (const auto& [name, v] : demo.as_table()) {
      const std::string key = "demo." + name;
      if (name == "problem") {
        read_problem(v, key);
        problem_given = true;
      } else if (name == "steps") {
        if (integer(v, key, 0, o.steps)) o.steps_given = true;
      } else if (name == "dt") {
        if (number(v, key, o.dt) && !(o.dt > 0.0)) range_error(v, key, number_text(o.dt), "> 0");
      } else if (name == "seed") {
        integer(v, key, INT64_MIN, o.seed);
      } else if (name == "decomposition") {
        read_decomposition(v, key);
      } else if (name == "front_speed") {
        if (number(v, key, o.front_speed) && !(o.front_speed >= 0.0 && o.front_speed < 1.0))
          range_error(v, key, number_text(o.front_speed), "in [0, 1): a speed in units of c");
      } else if (name == "replay") {
        string(v, key, o.replay);
      } else if (name == "replay_vector") {
        read_replay_vector(v, key);
      } else if (name == "compute_every_step") {
        if (v.is_boolean()) o.compute_every_step = v.as_boolean();
        else type_error(v, key, "bool");
      } else {
        unknown(name, key, toml_line(v));
      }
    }
    return problem_given;
  }

  void read_problem(const Value& v, const std::string& key) {
    std::string s;
    if (!string(v, key, s)) return;
    const auto it = std::find_if(std::begin(kProblems), std::end(kProblems),
                                 [&](ProblemKind p) { return s == problem_name(p); });
    if (it == std::end(kProblems)) {
      std::string valid;
      for (ProblemKind p : kProblems) valid += std::string(valid.empty() ? "" : ", ") + "\"" + problem_name(p) + "\"";
      return error(key, toml_line(v), "unknown problem \"" + s + "\"; valid: " + valid);
    }
    const std::string why = problem_mismatch(*it, sim_.grid);
    if (!why.empty()) return error(key, toml_line(v), "\"" + s + "\" cannot run here: " + why);
    out_.options.problem = *it;
  }

  void read_decomposition(const Value& v, const std::string& key) {
    DemoOptions& o = out_.options;
    if (!v.is_array()) return type_error(v, key, "array of integers");
    const auto& a = v.as_array();
    const int dim = sim_.grid.dim();
    if (dim > 0 && static_cast<int>(a.size()) != dim)
      return error(key, toml_line(v), "has " + std::to_string(a.size()) + " entries; the grid is " + std::to_string(dim) +
                                        "D, so it needs " + std::to_string(dim) + " (ranks per axis)");
    std::vector<std::int64_t> parts;
    for (std::size_t i = 0; i < a.size(); ++i) {
      std::int64_t n = 0;
      if (!integer(a[i], key + "[" + std::to_string(i) + "]", 1, n)) return;
      if (dim > 0 && n > sim_.grid.resolution[i])
        return error(key, toml_line(v), std::to_string(n) + " ranks along axis " + std::to_string(i + 1) +
                                          " but the grid has only " + std::to_string(sim_.grid.resolution[i]) + " cells there");
      parts.push_back(n);
    }
    o.decomposition = std::move(parts);
    o.decomposition_line = toml_line(v);
  }

  void read_replay_vector(const Value& v, const std::string& key) {
    if (!v.is_array()) return type_error(v, key, "array of 3 strings (B1, B2, B3 files)");
    const auto& a = v.as_array();
    if (a.size() != 3)
      return error(key, toml_line(v), "has " + std::to_string(a.size()) + " entries; expected 3 (B1, B2, B3 files)");
    std::vector<std::string> paths(3);
    for (std::size_t i = 0; i < 3; ++i)
      if (!string(a[i], key + "[" + std::to_string(i) + "]", paths[i])) return;
    out_.options.replay_vector = std::move(paths);
  }

  // Species: only mass and charge matter here; a simulation's other species keys are its own.
  void read_species(const Value& root) {
    const int n = sim_.n_species;
    std::vector<SpeciesParams>& sp = out_.options.species;
    for (int i = 0; i < n; ++i) sp.push_back({1.0, i % 2 == 0 ? -1.0 : 1.0});
    if (!root.contains("particles") || !root.at("particles").is_table()) return;
    const Value& particles = root.at("particles");
    if (!particles.contains("species") || !particles.at("species").is_array()) return;
    const auto& list = particles.at("species").as_array();
    for (std::size_t i = 0; i < list.size() && i < sp.size(); ++i) {
      if (!list[i].is_table()) continue;  // the config loader reports it
      const std::string at = "particles.species[" + std::to_string(i) + "]";
      if (list[i].contains("mass")) {
        const Value& m = list[i].at("mass");
        if (number(m, at + ".mass", sp[i].mass) && !(sp[i].mass >= 0.0))
          range_error(m, at + ".mass", number_text(sp[i].mass), ">= 0");
      }
      if (list[i].contains("charge")) number(list[i].at("charge"), at + ".charge", sp[i].charge);
    }
  }

  bool string(const Value& v, const std::string& key, std::string& out) {
    if (!v.is_string()) {
      type_error(v, key, "string");
      return false;
    }
    out = v.as_string().str;
    if (out.empty()) {
      error(key, toml_line(v), "is empty");
      return false;
    }
    return true;
  }

  bool integer(const Value& v, const std::string& key, std::int64_t min, std::int64_t& out) {
    if (!v.is_integer()) {
      type_error(v, key, "integer");
      return false;
    }
    const std::int64_t n = v.as_integer();
    if (n < min) {
      range_error(v, key, std::to_string(n), ">= " + std::to_string(min));
      return false;
    }
    out = n;
    return true;
  }

  bool number(const Value& v, const std::string& key, double& out) {
    double x = 0;
    if (v.is_integer())
      x = static_cast<double>(v.as_integer());
    else if (v.is_floating())
      x = v.as_floating();
    else {
      type_error(v, key, "float");
      return false;
    }
    if (!std::isfinite(x)) {
      error(key, toml_line(v), "must be finite, got " + number_text(x));
      return false;
    }
    out = x;
    return true;
  }

  void unknown(const std::string& name, const std::string& key, int line) {
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const char* k : kKeys) {
      const std::size_t d = edit_distance(lower(name), k);
      if (d < best_d) best_d = d, best = k;
    }
    std::string msg = "unknown key, ignored";
    if (best_d <= std::max<std::size_t>(2, name.size() / 3)) {
      msg += "; did you mean `" + best + "`?";
    } else {
      msg += "; keys here:";
      for (std::size_t i = 0; i < std::size(kKeys); ++i) msg += std::string(i ? ", " : " ") + kKeys[i];
    }
    out_.diagnostics.push_back({Severity::warning, key, line, msg});
  }

  void type_error(const Value& v, const std::string& key, const std::string& expected) {
    error(key, toml_line(v), "expected " + expected + ", got " + toml_type_name(v));
  }
  void range_error(const Value& v, const std::string& key, const std::string& got, const std::string& range) {
    error(key, toml_line(v), got + " is out of range (must be " + range + ")");
  }
  void error(const std::string& key, int line, std::string msg) {
    out_.diagnostics.push_back({Severity::error, key, line, std::move(msg)});
  }

  DemoLoad& out_;
  const SimulationConfig& sim_;
};

}  // namespace

const char* problem_name(ProblemKind p) {
  switch (p) {
    case ProblemKind::turbulence: return "turbulence";
    case ProblemKind::islands: return "islands";
    case ProblemKind::magnetosphere: return "magnetosphere";
    case ProblemKind::accretion: return "accretion";
  }
  return "?";
}

std::string problem_mismatch(ProblemKind p, const GridConfig& grid) {
  const int dim = grid.dim();
  const std::string here = std::to_string(dim) + "D " + metric_name(grid.metric);
  if (dim < 2) return "the demo needs a 2D or 3D grid, this one is " + std::to_string(dim) + "D";
  switch (p) {
    case ProblemKind::turbulence:
    case ProblemKind::islands:
      if (grid.metric != Metric::minkowski) return "it needs a minkowski grid, this one is " + here;
      return "";
    case ProblemKind::magnetosphere:
      if (grid.metric != Metric::spherical && grid.metric != Metric::qspherical)
        return "it needs a spherical or qspherical grid, this one is " + here;
      return "";
    case ProblemKind::accretion:
      if (!is_kerr_schild_type(grid.metric)) return "it needs a kerr_schild-type grid, this one is " + here;
      return "";
  }
  return "";
}

bool DemoLoad::ok() const {
  return std::none_of(diagnostics.begin(), diagnostics.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::error; });
}

DemoLoad load_demo_string(const std::string& toml_text, const std::string& source_name, const SimulationConfig& sim) {
  DemoLoad out;
  try {
    std::istringstream in(toml_text);
    const Value root = toml::parse(in, source_name);
    Reader(out, sim).read(root);
  } catch (const toml::exception& e) {
    out.diagnostics.push_back({Severity::error, "", static_cast<int>(e.location().line()), "invalid TOML"});
  } catch (const std::exception& e) {
    out.diagnostics.push_back({Severity::error, "", 0, std::string("cannot read the configuration: ") + e.what()});
  }
  std::stable_sort(out.diagnostics.begin(), out.diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return (a.line > 0 ? a.line : 1 << 30) < (b.line > 0 ? b.line : 1 << 30);
  });
  return out;
}

DemoLoad load_demo_file(const std::string& path, const SimulationConfig& sim) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    DemoLoad out;
    out.diagnostics.push_back({Severity::error, "", 0, "cannot read \"" + path + "\": " + std::strerror(errno)});
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return load_demo_string(text.str(), path, sim);
}

}  // namespace helio::demo
