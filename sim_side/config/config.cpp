// Loading: toml11 parses the text, then the key table (config_schema) drives the reading of
// every value, so each key is typed, ranged and located the same way. This is the only file
// that includes toml11.
#include "sim_side/config/config.hpp"
#include "sim_side/config/toml_syntax.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "proto/utf8.hpp"
#include "sim_side/config/config_rules.hpp"
#include "sim_side/config/config_schema.hpp"
#include "sim_side/config/toml_value.hpp"

namespace helio {
namespace {

using schema::Float2;
using schema::Key;
using schema::Target;
using Value = toml::value;

std::string number_text(double v) { return schema::toml_float(v); }

// Optimal string alignment distance (a swap of two neighbours counts as one edit).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool is_array_of_tables(const Value& v) {
  return v.is_array() && !v.as_array().empty() &&
         std::all_of(v.as_array().begin(), v.as_array().end(), [](const Value& e) { return e.is_table(); });
}

// Reads a parsed TOML document into a Config, one schema table at a time.
class Reader {
 public:
  Reader(std::vector<Diagnostic>& diagnostics, KeyLines& lines)
      : diagnostics_(diagnostics), lines_(lines) {}

  void walk(const Value& table, const std::string& schema_path, const std::string& path,
            Target target) {
    const schema::Table* self = schema::find_table(schema_path);
    const bool checked = self && self->checked;
    const std::vector<const Key*> keys = schema::keys_of(schema_path);
    if (!path.empty()) lines_.line[path] = toml_line(table);

    // Not a structured binding: clang before 16 cannot capture one in the lambdas below.
    for (const auto& entry : table.as_table()) {
      const std::string& name = entry.first;
      const Value& value = entry.second;
      const std::string full = path.empty() ? name : path + "." + name;
      const std::string child = schema_path.empty() ? name : schema_path + "." + name;
      const auto key = std::find_if(keys.begin(), keys.end(),
                                    [&](const Key* k) { return k->name == name; });
      if (key != keys.end()) {
        const bool ok = std::visit(
            [&](auto ref) { return read(value, **key, full, ref(target)); }, (*key)->ref);
        if (ok)
          lines_.line[full] = toml_line(value);
        else
          lines_.rejected.insert(full);
      } else if (const schema::Table* sub = schema::find_table(child)) {
        walk_child(value, *sub, full, target);
      } else if (checked) {
        unknown_key(name, full, toml_line(value), value.is_table() || is_array_of_tables(value), schema_path, keys);
      }
    }
    for (const Key* k : keys)
      if (k->required && !table.contains(std::string(k->name)))
        error(path + "." + std::string(k->name), toml_line(table),
              "required key missing (" + std::string(k->meaning) + ")");
  }

 private:
  void walk_child(const Value& value, const schema::Table& sub, const std::string& path,
                  Target target) {
    const std::string sub_path(sub.path);
    if (!sub.array) {
      if (!value.is_table())
        return error(path, toml_line(value), "expected a table, got " + toml_type_name(value));
      return walk(value, sub_path, path, target);
    }
    if (!value.is_array())
      return error(path, toml_line(value), "expected an array of tables ([[" + sub_path +
                                             "]]), got " + toml_type_name(value));
    const auto& elements = value.as_array();
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const Value& e = elements[i];
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (!e.is_table()) {
        error(at, toml_line(e), "expected a table, got " + toml_type_name(e));
        continue;
      }
      if (sub.path == "particles.species") {
        ++target.config->simulation.n_species;  // the species' own keys are not ours to check
      } else if (sub.path == "render.scene") {
        auto& scenes = target.config->render.scenes;
        scenes.push_back(schema::default_scene());
        scenes.back().line = toml_line(e);
        scenes.back().index = static_cast<int>(i);
        walk(e, sub_path, at, Target{target.config, &scenes.back()});
      }
    }
  }

  void unknown_key(const std::string& name, const std::string& path, int line, bool is_table,
                   const std::string& schema_path, const std::vector<const Key*>& keys) {
    std::vector<std::string> candidates;
    for (const Key* k : keys) candidates.emplace_back(k->name);
    const std::string prefix = schema_path + ".";
    for (const schema::Table& t : schema::tables())
      if (t.path.substr(0, prefix.size()) == prefix &&
          t.path.find('.', prefix.size()) == std::string_view::npos)
        candidates.emplace_back(t.path.substr(prefix.size()));
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const std::string& c : candidates) {
      const std::size_t d = edit_distance(lower(name), lower(c));
      if (d < best_d) best_d = d, best = c;
    }
    // Under [render] the run refuses to start on it (frame/startup_check.hpp); elsewhere it is
    // another program's key, ignored.
    const bool ours = path.rfind("render.", 0) == 0;
    std::string msg = std::string(is_table ? "unknown table" : "unknown key") + (ours ? "" : ", ignored");
    if (!best.empty() && best_d <= std::max<std::size_t>(2, name.size() / 3)) {
      msg += "; did you mean `" + best + "`?";
    } else {
      msg += "; keys here:";
      for (std::size_t i = 0; i < candidates.size(); ++i) msg += (i ? ", " : " ") + candidates[i];
    }
    warning(path, line, msg);
    // A key of ours misspelt: what it meant is not done, so the run would not draw as asked.
    if (ours) diagnostics_.back().impact = RenderImpact::refuses;
  }

  bool type_error(const Value& v, const std::string& path, std::string_view expected) {
    error(path, toml_line(v), "expected " + std::string(expected) + ", got " + toml_type_name(v));
    return false;
  }

  bool in_range(double x, const Key& k, const std::string& path, const Value& v) {
    if (k.range.contains(x)) return true;
    error(path, toml_line(v), number_text(x) + " is out of range (must be " + k.range.text() + ")");
    return false;
  }

  bool number(const Value& v, const Key& k, const std::string& path, double& out) {
    if (v.is_integer())
      out = static_cast<double>(v.as_integer());
    else if (v.is_floating())
      out = v.as_floating();
    else
      return type_error(v, path, "float");
    // TOML spells nan and inf; no key means either, and downstream they poison ranges and the
    // wire (which refuses non-finite values), so they stop here with the key named.
    if (!std::isfinite(out)) {
      error(path, toml_line(v), "must be a finite number, got " + std::string(std::isnan(out) ? "nan" : out > 0 ? "inf" : "-inf"));
      return false;
    }
    return in_range(out, k, path, v);
  }

  bool integer(const Value& v, const Key& k, const std::string& path, std::int64_t& out) {
    if (!v.is_integer()) return type_error(v, path, "integer");
    out = v.as_integer();
    if (k.range.contains(static_cast<double>(out))) return true;
    error(path, toml_line(v),
          std::to_string(out) + " is out of range (must be " + k.range.text() + ")");
    return false;
  }

  const toml::array* array(const Value& v, const Key& k, const std::string& path,
                           std::string_view expected) {
    if (!v.is_array()) {
      type_error(v, path, expected);
      return nullptr;
    }
    const auto& a = v.as_array();
    if (!k.sizes.empty() &&
        std::find(k.sizes.begin(), k.sizes.end(), static_cast<int>(a.size())) == k.sizes.end()) {
      error(path, toml_line(v), "has " + std::to_string(a.size()) + " entries; expected " +
                                  schema::type_text(k));
      return nullptr;
    }
    return &a;
  }

  bool pair(const Value& v, const Key& k, const std::string& path, Float2& out) {
    if (!v.is_array()) return type_error(v, path, "array of 2 floats");
    const auto& a = v.as_array();
    if (a.size() != 2) {
      error(path, toml_line(v), "has " + std::to_string(a.size()) + " entries; expected 2");
      return false;
    }
    for (std::size_t i = 0; i < 2; ++i)
      if (!number(a[i], k, path + "[" + std::to_string(i) + "]", out[i])) return false;
    if (k.increasing && !(out[0] < out[1])) {
      error(path, toml_line(v), "lo (" + number_text(out[0]) + ") must be less than hi (" +
                                  number_text(out[1]) + ")");
      return false;
    }
    return true;
  }

  bool read(const Value& v, const Key&, const std::string& path, bool& out) {
    if (!v.is_boolean()) return type_error(v, path, "bool");
    out = v.as_boolean();
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, int& out) {
    std::int64_t x = 0;
    if (!integer(v, k, path, x)) return false;
    if (x < -2147483647 || x > 2147483647) {
      error(path, toml_line(v), std::to_string(x) + " does not fit a 32-bit integer (at most 2147483647 in size)");
      return false;
    }
    out = static_cast<int>(x);
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, std::uint64_t& out) {
    std::int64_t x = 0;
    if (!integer(v, k, path, x)) return false;
    if (x < 0) {
      error(path, toml_line(v), std::to_string(x) + " is out of range (must be >= 0)");
      return false;
    }
    out = static_cast<std::uint64_t>(x);
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, double& out) {
    double x = 0;
    if (!number(v, k, path, x)) return false;
    out = x;
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, std::string& out) {
    if (!v.is_string()) return type_error(v, path, "string");
    std::string s = v.as_string().str;
    if (k.check) {
      const std::string why = k.check(s);
      if (!why.empty()) {
        error(path, toml_line(v), why);
        return false;
      }
    }
    out = std::move(s);
    return true;
  }

  template <class T>
  bool read(const Value& v, const Key& k, const std::string& path, std::optional<T>& out) {
    T x{};
    if (!read(v, k, path, x)) return false;
    out = x;
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, Float2& out) {
    Float2 x{};
    if (!pair(v, k, path, x)) return false;
    out = x;
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, schema::Float3& out) {
    if (!v.is_array()) return type_error(v, path, "array of 3 floats");
    const auto& a = v.as_array();
    if (a.size() != 3) {
      error(path, toml_line(v), "has " + std::to_string(a.size()) + " entries; expected 3");
      return false;
    }
    schema::Float3 x{};
    for (std::size_t i = 0; i < 3; ++i)
      if (!number(a[i], k, path + "[" + std::to_string(i) + "]", x[i])) return false;
    out = x;
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path,
            std::array<std::string, 3>& out) {
    const toml::array* a = array(v, k, path, "array of strings");
    if (!a) return false;
    std::array<std::string, 3> x = out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const Value& e = (*a)[i];
      if (!e.is_string()) return type_error(e, path + "[" + std::to_string(i) + "]", "string");
      x[i] = e.as_string().str;
    }
    out = std::move(x);
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, std::vector<double>& out) {
    const toml::array* a = array(v, k, path, "array of floats");
    if (!a) return false;
    std::vector<double> x(a->size());
    for (std::size_t i = 0; i < a->size(); ++i)
      if (!number((*a)[i], k, path + "[" + std::to_string(i) + "]", x[i])) return false;
    out = std::move(x);
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path,
            std::vector<std::int64_t>& out) {
    const toml::array* a = array(v, k, path, "array of integers");
    if (!a) return false;
    std::vector<std::int64_t> x(a->size());
    for (std::size_t i = 0; i < a->size(); ++i)
      if (!integer((*a)[i], k, path + "[" + std::to_string(i) + "]", x[i])) return false;
    out = std::move(x);
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, std::vector<Float2>& out) {
    const toml::array* a = array(v, k, path, "array of [lo, hi] pairs");
    if (!a) return false;
    std::vector<Float2> x(a->size());
    for (std::size_t i = 0; i < a->size(); ++i)
      if (!pair((*a)[i], k, path + "[" + std::to_string(i) + "]", x[i])) return false;
    out = std::move(x);
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path,
            std::vector<AlphaPoint>& out) {
    const toml::array* a = array(v, k, path, "array of [position, alpha] pairs");
    if (!a) return false;
    if (a->empty()) {
      error(path, toml_line(v), "needs at least one [position, alpha] point");
      return false;
    }
    std::vector<AlphaPoint> x(a->size());
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      Float2 p{};
      if (!pair((*a)[i], k, at, p)) return false;
      x[i] = AlphaPoint{p[0], p[1]};
      if (i > 0 && x[i].position < x[i - 1].position) {
        error(at, toml_line((*a)[i]), "position " + number_text(x[i].position) +
                                        " is below the previous " +
                                        number_text(x[i - 1].position) +
                                        " (positions must not decrease)");
        return false;
      }
    }
    out = std::move(x);
    return true;
  }

  bool read(const Value& v, const Key& k, const std::string& path, std::vector<AlphaPeak>& out) {
    const toml::array* a = array(v, k, path, "array of [position, width, opacity] triples");
    if (!a) return false;
    std::vector<AlphaPeak> x(a->size());
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      const Value& t = (*a)[i];
      if (!t.is_array()) return type_error(t, at, "array of 3 floats");
      if (t.as_array().size() != 3) {
        error(at, toml_line(t), "has " + std::to_string(t.as_array().size()) + " entries; expected 3 "
                                "([position, width, opacity])");
        return false;
      }
      double p[3];
      for (std::size_t j = 0; j < 3; ++j)
        if (!number(t.as_array()[j], k, at + "[" + std::to_string(j) + "]", p[j])) return false;
      if (!(p[1] > 0)) {
        error(at, toml_line(t), "width " + number_text(p[1]) + " must be > 0");
        return false;
      }
      x[i] = AlphaPeak{p[0], p[1], p[2]};
    }
    out = std::move(x);
    return true;
  }

  template <class E>
    requires std::is_enum_v<E>
  bool read(const Value& v, const Key& k, const std::string& path, E& out) {
    if (!v.is_string()) return type_error(v, path, "string");
    const std::string& s = v.as_string().str;
    const auto it = std::find(k.choices.begin(), k.choices.end(), s);
    if (it == k.choices.end()) {
      error(path, toml_line(v), "unknown value \"" + s + "\"; valid: " + schema::range_text(k));
      return false;
    }
    out = static_cast<E>(it - k.choices.begin());
    return true;
  }

  void error(const std::string& key, int line, std::string msg) {
    diagnostics_.push_back({Severity::error, key, line, std::move(msg)});
  }
  void warning(const std::string& key, int line, std::string msg) {
    diagnostics_.push_back({Severity::warning, key, line, std::move(msg)});
  }

  std::vector<Diagnostic>& diagnostics_;
  KeyLines& lines_;
};

// Entity's own renderer branch spells the table [output.render] and its scenes
// [[output.render.scenes]]: they are read as [render] and [[render.scene]], with one line
// saying so. Both spellings in one file would be two tables for one thing: refused.
void read_entity_spelling(Value& root, std::vector<Diagnostic>& diagnostics) {
  if (!root.is_table() || !root.contains("output")) return;
  Value& output = root.as_table().at("output");
  if (!output.is_table() || !output.contains("render")) return;
  Value render = output.as_table().at("render");
  output.as_table().erase("render");
  const int line = toml_line(render);
  if (root.contains("render")) {
    diagnostics.push_back({Severity::error, "output.render", line,
                           "[output.render] (Entity's spelling) and [render] are both given: keep one; heliograph "
                           "reads them as the same table"});
    return;
  }
  if (render.is_table() && render.contains("scenes")) {
    if (render.contains("scene")) {
      diagnostics.push_back({Severity::error, "output.render.scenes", toml_line(render.as_table().at("scenes")),
                             "[[output.render.scenes]] and [[output.render.scene]] are both given: keep one"});
      return;
    }
    render.as_table()["scene"] = render.as_table().at("scenes");
    render.as_table().erase("scenes");
  }
  root.as_table()["render"] = std::move(render);
  diagnostics.push_back({Severity::info, "output.render", line,
                         "read as [render], and [[output.render.scenes]] as [[render.scene]] (Entity's spelling); "
                         "later messages name the keys as render.*"});
}

// toml11's message is several lines (a title, then the source with marks and notes); keep the
// title without toml11's function name, and the notes.

}  // namespace

bool LoadResult::ok() const {
  return std::none_of(diagnostics.begin(), diagnostics.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::error; });
}

bool RenderConfig::fieldlines_needed() const {
  return fieldlines.enable || std::any_of(scenes.begin(), scenes.end(), [](const SceneConfig& s) {
           return s.fieldlines || s.request.quantity == Quantity::FieldLines;
         });
}

LoadResult load_config_string(const std::string& toml_text, const std::string& source_name) {
  LoadResult result;
  // TOML is UTF-8 text. Checked before toml11 sees it: its parser (3.7) reads out of bounds on
  // invalid UTF-8 inside a literal string (found by fuzzing).
  if (const std::size_t good = proto::utf8_valid_prefix(toml_text); good != toml_text.size()) {
    const std::string_view before(toml_text.data(), good);
    const std::size_t nl = before.rfind('\n');
    const std::size_t column = good - (nl == std::string_view::npos ? 0 : nl + 1) + 1;
    const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(toml_text[good]));
    result.diagnostics.push_back({Severity::error, "", line,
                                  "invalid TOML: byte " + std::string(byte) + " at column " + std::to_string(column) +
                                      " is not UTF-8 (a TOML file must be UTF-8 text; was it saved in another "
                                      "encoding?)"});
    return result;
  }
  try {
    std::istringstream in(toml_text);
    Value root = toml::parse(in, source_name);
    read_entity_spelling(root, result.diagnostics);
    KeyLines lines;
    Reader(result.diagnostics, lines).walk(root, "", "", Target{&result.config, nullptr});
    resolve_simulation(result.config.simulation, lines, result.diagnostics);
    resolve_render(result.config, lines, result.diagnostics);
    for (const Diagnostic& d : result.diagnostics)
      if (d.impact != RenderImpact::none) result.config.render.findings.list.push_back(d);
  } catch (const toml::exception& e) {
    result.config = Config{};
    const TomlSyntaxError s = explain_toml_syntax_error(toml_text, e.what(), static_cast<int>(e.location().line()),
                                                       static_cast<int>(e.location().column()));
    result.diagnostics.push_back({Severity::error, s.key, s.line, "invalid TOML: " + s.message, s.column});
  } catch (const std::exception& e) {
    result.config = Config{};
    result.diagnostics.push_back(
        {Severity::error, "", 0, std::string("cannot read the configuration: ") + e.what()});
  }
  sort_by_line(result.diagnostics);
  return result;
}

LoadResult load_config_file(const std::string& path) {
  const auto fail = [&](const std::string& why) {
    LoadResult result;
    result.diagnostics.push_back(
        {Severity::error, "", 0, "cannot read configuration file \"" + path + "\": " + why});
    return result;
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return fail("it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail("read error");
  return load_config_string(text.str(), path);
}

void sort_by_line(std::vector<Diagnostic>& diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return (a.line > 0 ? a.line : 1 << 30) < (b.line > 0 ? b.line : 1 << 30);
  });
}

std::string format(const Diagnostic& d, const std::string& source_name) {
  std::string s = source_name;
  if (d.line > 0) s += ":" + std::to_string(d.line);
  if (d.line > 0 && d.column > 0) s += ":" + std::to_string(d.column);
  s += d.severity == Severity::error     ? ": error: "
       : d.severity == Severity::warning ? ": warning: "
                                         : ": note: ";
  if (!d.key.empty()) s += d.key + ": ";
  return s + d.message;
}

}  // namespace helio
