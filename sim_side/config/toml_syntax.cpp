#include "sim_side/config/toml_syntax.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <vector>

namespace helio {
namespace {

std::string trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t nl = text.find('\n', at);
    out.emplace_back(text.substr(at, nl == std::string_view::npos ? std::string_view::npos : nl - at));
    if (nl == std::string_view::npos) break;
    at = nl + 1;
  }
  return out;
}

// The table a line belongs to: the last header above it ("render", "render.scene[1]").
std::string table_of(const std::vector<std::string>& lines, int line) {
  std::string table;
  std::map<std::string, int> arrays;
  for (int i = 0; i + 1 < line && i < static_cast<int>(lines.size()); ++i) {
    const std::string t = trim(lines[static_cast<std::size_t>(i)]);
    if (t.rfind("[[", 0) == 0 && t.find("]]") != std::string::npos) {
      const std::string name = trim(t.substr(2, t.find("]]") - 2));
      table = name + "[" + std::to_string(arrays[name]++) + "]";
    } else if (t.rfind('[', 0) == 0 && t.find(']') != std::string::npos) {
      table = trim(t.substr(1, t.find(']') - 1));
    }
  }
  return table;
}

std::string path(const std::string& table, const std::string& key) {
  return table.empty() ? key : key.empty() ? table : table + "." + key;
}

// The other line numbers toml11's message shows (its " 12 | ..." source lines).
std::vector<int> lines_shown(const std::string& what) {
  std::vector<int> out;
  std::istringstream in(what);
  for (std::string l; std::getline(in, l);) {
    const std::size_t bar = l.find(" | ");
    if (bar == std::string::npos) continue;
    const std::string n = trim(l.substr(0, bar));
    if (!n.empty() && n.size() <= 9 && std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c); }))
      out.push_back(std::stoi(n));  // (9 digits at most: stoi cannot throw here)
  }
  return out;
}

// The text between the first pair of ("...") in toml11's title: the key or table it names.
std::string named(const std::string& title) {
  const std::size_t a = title.find("(\""), b = title.find("\")");
  return a != std::string::npos && b != std::string::npos && b > a ? title.substr(a + 2, b - a - 2) : "";
}

bool has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

TomlSyntaxError explain_toml_syntax_error(std::string_view text, const std::string& what, int line, int column) {
  TomlSyntaxError e;
  e.line = line;
  e.column = column;
  const std::vector<std::string> lines = split_lines(text);
  const auto text_of = [&](int n) {
    return n >= 1 && n <= static_cast<int>(lines.size()) ? trim(lines[static_cast<std::size_t>(n - 1)]) : std::string();
  };
  // The key a line sets: left of "=", else its first word.
  const auto key_of = [&](int n) {
    const std::string l = text_of(n);
    const std::size_t at = l.find('=');
    return trim(at == std::string::npos ? l.substr(0, l.find_first_of(" \t")) : l.substr(0, at));
  };
  const std::string t = text_of(line);
  const std::size_t eq = t.find('=');
  const std::string key = key_of(line);
  std::string value = eq == std::string::npos ? "" : trim(t.substr(eq + 1));
  if (const std::size_t hash = value.find(" #"); hash != std::string::npos) value = trim(value.substr(0, hash));
  const std::string table = table_of(lines, line);
  std::istringstream in(what);
  std::string title;
  std::getline(in, title);
  int other = 0;
  for (int n : lines_shown(what))
    if (n != line) other = n;

  if (has(title, "already exists") || has(title, "defined twice") || has(title, "conflicts")) {
    const std::string name = named(title);
    if (has(title, "array of tables")) {
      e.key = name;
      e.message = "[" + name + "] conflicts with the array of tables [[" + name + "]]" +
                  (other ? " on line " + std::to_string(other) : std::string()) + ": write [[" + name +
                  "]] for one more element, or [" + name + ".NAME] for a table inside the last one";
    } else if (has(title, "table (")) {
      e.key = name;
      e.message = "the table [" + name + "] is declared twice" +
                  (other ? ": lines " + std::to_string(other) + " and " + std::to_string(line) : std::string()) +
                  "; the keys of one table go under one header";
    } else {
      e.key = path(table, name.empty() ? key : name);
      e.message = "\"" + (name.empty() ? key : name) + "\" is set twice" +
                  (other ? ": lines " + std::to_string(other) + " and " + std::to_string(line) : std::string()) +
                  "; keep one";
    }
  } else if (t.rfind('[', 0) == 0 && t.find(t.rfind("[[", 0) == 0 ? "]]" : "]") == std::string::npos) {
    const bool array = t.rfind("[[", 0) == 0;
    e.key = trim(t.substr(array ? 2 : 1));
    while (!e.key.empty() && e.key.back() == ']') e.key.pop_back();
    e.message = std::string("missing \"") + (array ? "]]" : "]") + "\" closing the table header " + t;
  } else if (has(title, "unknown value") || has(title, "bad format")) {
    e.key = path(table, key);
    std::string hint;
    std::string low = value;
    std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return std::tolower(c); });
    if (low == "yes" || low == "no" || low == "on" || low == "off" || ((low == "true" || low == "false") && low != value))
      hint = " (TOML's booleans are true and false, in lower case)";
    else if (!value.empty() && std::isalpha(static_cast<unsigned char>(value[0])))
      hint = " (a string needs quotes: \"" + value + "\")";
    e.message = "expected a value: true or false, a number, a \"quoted string\", [an array] or {an inline "
                "table}; got " + (value.empty() ? std::string("nothing") : value) + hint;
  } else if (has(title, "missing key-value separator")) {
    e.key = path(table, key);
    e.message = "expected \"=\" after the key \"" + key + "\": write " + key + " = VALUE";
  } else if (has(title, "missing value after")) {
    e.key = path(table, key);
    e.message = "no value after \"=\": give one, or remove the line";
  } else if (has(title, "not a valid string")) {
    e.key = path(table, key);
    e.message = "the string has no closing \" on its line (a string spanning lines is written \"\"\"...\"\"\")";
  } else if (has(title, "invalid line format") || has(what, "expected newline")) {
    e.key = path(table, key);
    e.message = "unexpected text after the value " + (value.empty() ? std::string() : "in \"" + value + "\"") +
                ": one key = value per line; a string needs quotes";
  } else if (has(title, "array separator") || has(title, "missing array")) {
    const int opened = other ? other : line;
    e.key = path(table_of(lines, opened), key_of(opened));
    e.message = "the array opened on line " + std::to_string(opened) + " is not closed: a \",\" or \"]\" is missing";
  } else if (has(title, "curly brace")) {
    e.key = path(table, key);
    e.message = "the inline table is not closed: \"}\" is missing (an inline table stays on one line)";
  } else if (has(title, "invalid key")) {
    e.key = table;
    e.message = "\"" + key + "\" is not a valid key: a bare key has letters, digits, _ and - only; quote "
                "anything else (\"a key\" = ...)";
  } else {
    e.key = path(table, eq == std::string::npos ? "" : key);
    std::string m = title;
    if (m.rfind("[error] ", 0) == 0) m.erase(0, 8);
    if (m.rfind("toml::", 0) == 0 && m.find(": ") != std::string::npos) m.erase(0, m.find(": ") + 2);
    e.message = m.empty() ? "not valid TOML here" : m;
  }
  return e;
}

}  // namespace helio
