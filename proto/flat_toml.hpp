#pragma once
// The small TOML subset of heliograph's own little files (the compositor's contact file, the
// CURVE key files): comments, blank lines and one `key = value` per line, the value a quoted
// string, a non-negative integer or a one-line list of quoted strings. The readers of those
// files decide which keys they know; a value of another form is kept as raw text, so a key a
// later version adds is skipped rather than refused.
#include <string>
#include <vector>

namespace helio::proto {

struct FlatEntry {
  enum class Kind { string, integer, list, other };
  std::string key;
  int line = 0;  // 1-based
  Kind kind = Kind::other;
  std::string text;               // string: its content; other: the raw value
  long integer = 0;               // integer
  std::vector<std::string> list;  // list
};

struct FlatParse {
  std::vector<FlatEntry> entries;  // in file order
  std::string error;               // "<where>:<line>: what is wrong"; empty on success
  bool ok() const { return error.empty(); }
};

FlatParse parse_flat_toml(const std::string& text, const std::string& where);

// `s` as a TOML basic string (quotes and backslashes escaped).
std::string flat_quoted(const std::string& s);

// The whole file into `out`; "" or why it cannot be read (naming the file).
std::string read_small_file(const std::string& path, const std::string& what, std::string& out);

}  // namespace helio::proto
