#include "compositor/contact_file.hpp"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "compositor/atomic_file.hpp"

namespace helio {
namespace {

// Endpoint strings and tokens are plain ASCII; quotes and backslashes are escaped anyway so
// the output stays valid TOML whatever an endpoint holds.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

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

std::string format_contact(const ContactInfo& info) {
  std::string out = "# heliograph compositor contact file (holds the session token: keep it private)\n";
  out += "endpoints = [";
  for (std::size_t i = 0; i < info.endpoints.size(); ++i)
    out += (i ? ", " : "") + quoted(info.endpoints[i]);
  out += "]\n";
  out += "token = " + quoted(info.token_hex) + "\n";
  out += "tap = " + quoted(info.tap) + "\n";
  out += "pid = " + std::to_string(info.pid) + "\n";
  return out;
}

std::string write_contact_file(const std::string& path, const ContactInfo& info) {
  const std::string text = format_contact(info);
  return write_file_atomically(path, [&](std::FILE* f) -> std::string {
    // Restrict the temporary before the token goes in; the rename keeps the mode.
    if (::fchmod(::fileno(f), S_IRUSR | S_IWUSR) != 0)
      return std::string("cannot set mode 0600: ") + std::strerror(errno);
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size())
      return std::string("short write: ") + std::strerror(errno);
    return {};
  });
}

ContactReadResult parse_contact(const std::string& text, const std::string& where) {
  ContactReadResult r;
  std::istringstream in(text);
  std::string line;
  bool have_endpoints = false, have_token = false;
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
    const std::string key = line.substr(key_begin, i - key_begin);
    skip_spaces(line, i);
    if (key.empty() || i >= line.size() || line[i] != '=') return fail("expected `key = value`");
    ++i;
    skip_spaces(line, i);
    if (key == "endpoints") {
      if (i >= line.size() || line[i] != '[') return fail("endpoints must be a list of strings");
      ++i;
      r.info.endpoints.clear();
      skip_spaces(line, i);
      while (i < line.size() && line[i] != ']') {
        std::string e;
        if (!parse_string(line, i, e)) return fail("endpoints: expected a quoted string");
        r.info.endpoints.push_back(e);
        skip_spaces(line, i);
        if (i < line.size() && line[i] == ',') ++i;
        skip_spaces(line, i);
      }
      if (i >= line.size()) return fail("endpoints: missing ']'");
      ++i;
      have_endpoints = true;
    } else if (key == "token" || key == "tap") {
      std::string v;
      if (!parse_string(line, i, v)) return fail(key + " must be a quoted string");
      (key == "token" ? r.info.token_hex : r.info.tap) = v;
      have_token = have_token || key == "token";
    } else if (key == "pid") {
      const std::size_t b = i;
      while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
      if (i == b) return fail("pid must be an integer");
      r.info.pid = std::stol(line.substr(b, i - b));
    } else {
      continue;  // keys added by later versions are not an error
    }
    if (!at_end(line, i)) return fail("unexpected text after the value of " + key);
  }
  if (!have_endpoints) r.error = where + ": no endpoints";
  else if (!have_token) r.error = where + ": no token";
  return r;
}

ContactReadResult read_contact_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ContactReadResult r;
    r.error = "cannot read contact file \"" + path + "\": " + std::strerror(errno);
    return r;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_contact(ss.str(), path);
}

}  // namespace helio
