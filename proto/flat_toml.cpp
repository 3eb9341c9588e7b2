#include "proto/flat_toml.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace helio::proto {
namespace {

// Parses a basic string starting at s[i] == '"'; leaves i after the closing quote.
bool parse_string(const std::string& s, std::size_t& i, std::string& out) {
  if (i >= s.size() || s[i] != '"') return false;
  out.clear();
  for (++i; i < s.size(); ++i) {
    if (s[i] == '\\') {
      if (++i >= s.size()) return false;
      out.push_back(s[i]);
    } else if (s[i] == '"') {
      ++i;
      return true;
    } else {
      out.push_back(s[i]);
    }
  }
  return false;
}

void skip_spaces(const std::string& s, std::size_t& i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
}

// True when only spaces or a comment remain.
bool at_end(const std::string& s, std::size_t i) {
  skip_spaces(s, i);
  return i >= s.size() || s[i] == '#';
}

}  // namespace

std::string flat_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

FlatParse parse_flat_toml(const std::string& text, const std::string& where) {
  FlatParse r;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    auto fail = [&](const std::string& why) {
      r.error = where + ":" + std::to_string(number) + ": " + why;
      return r;
    };
    std::size_t i = 0;
    if (at_end(line, i)) continue;
    skip_spaces(line, i);
    const std::size_t key_begin = i;
    while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_')) ++i;
    FlatEntry e;
    e.key = line.substr(key_begin, i - key_begin);
    e.line = number;
    skip_spaces(line, i);
    if (e.key.empty() || i >= line.size() || line[i] != '=') return fail("expected `key = value`");
    ++i;
    skip_spaces(line, i);
    if (i < line.size() && line[i] == '"') {
      if (!parse_string(line, i, e.text)) return fail(e.key + ": unterminated string");
      e.kind = FlatEntry::Kind::string;
    } else if (i < line.size() && line[i] == '[') {
      ++i;
      skip_spaces(line, i);
      while (i < line.size() && line[i] != ']') {
        std::string s;
        if (!parse_string(line, i, s)) return fail(e.key + ": expected a list of quoted strings");
        e.list.push_back(s);
        skip_spaces(line, i);
        if (i < line.size() && line[i] == ',') ++i;
        skip_spaces(line, i);
      }
      if (i >= line.size()) return fail(e.key + ": missing ']'");
      ++i;
      e.kind = FlatEntry::Kind::list;
    } else {
      std::size_t end = i;
      while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
      if (end > i && end - i <= 18 && at_end(line, end)) {
        e.integer = std::stol(line.substr(i, end - i));
        e.kind = FlatEntry::Kind::integer;
        i = end;
      } else {  // a float, a boolean, a date...: kept raw for the reader to refuse or skip
        const std::size_t hash = line.find('#', i);
        e.text = line.substr(i, hash == std::string::npos ? std::string::npos : hash - i);
        while (!e.text.empty() && (e.text.back() == ' ' || e.text.back() == '\t')) e.text.pop_back();
        r.entries.push_back(std::move(e));
        continue;
      }
    }
    if (!at_end(line, i)) return fail("unexpected text after the value of " + e.key);
    r.entries.push_back(std::move(e));
  }
  return r;
}

std::string read_small_file(const std::string& path, const std::string& what, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot read " + what + " \"" + path + "\": " + std::strerror(errno);
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return {};
}

}  // namespace helio::proto
