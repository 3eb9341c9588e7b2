#include "proto/contact.hpp"

#include "proto/flat_toml.hpp"

namespace helio::proto {

std::string format_contact(const ContactInfo& info) {
  std::string out = "# heliograph compositor contact file (holds the session token: keep it private)\n";
  out += "endpoints = [";
  for (std::size_t i = 0; i < info.endpoints.size(); ++i)
    out += (i ? ", " : "") + flat_quoted(info.endpoints[i]);
  out += "]\n";
  out += "token = " + flat_quoted(info.token_hex) + "\n";
  out += "tap = " + flat_quoted(info.tap) + "\n";
  out += "pid = " + std::to_string(info.pid) + "\n";
  if (!info.curve_public.empty()) out += "curve_public = " + flat_quoted(info.curve_public) + "\n";
  return out;
}

ContactReadResult parse_contact(const std::string& text, const std::string& where) {
  ContactReadResult r;
  const FlatParse p = parse_flat_toml(text, where);
  if (!p.ok()) {
    r.error = p.error;
    return r;
  }
  bool have_endpoints = false, have_token = false;
  using Kind = FlatEntry::Kind;
  for (const FlatEntry& e : p.entries) {
    auto wrong = [&](const char* what) {
      r.error = where + ":" + std::to_string(e.line) + ": " + e.key + " must be " + what;
      return r;
    };
    if (e.key == "endpoints") {
      if (e.kind != Kind::list) return wrong("a list of strings");
      r.info.endpoints = e.list;
      have_endpoints = true;
    } else if (e.key == "token" || e.key == "tap" || e.key == "curve_public") {
      if (e.kind != Kind::string) return wrong("a quoted string");
      (e.key == "token" ? r.info.token_hex : e.key == "tap" ? r.info.tap : r.info.curve_public) = e.text;
      have_token = have_token || e.key == "token";
    } else if (e.key == "pid") {
      if (e.kind != Kind::integer) return wrong("an integer");
      r.info.pid = e.integer;
    }  // keys added by later versions are not an error
  }
  if (!have_endpoints) r.error = where + ": no endpoints";
  else if (!have_token) r.error = where + ": no token";
  return r;
}

ContactReadResult read_contact_file(const std::string& path) {
  std::string text;
  if (std::string e = read_small_file(path, "contact file", text); !e.empty()) {
    ContactReadResult r;
    r.error = e;
    return r;
  }
  return parse_contact(text, path);
}

}  // namespace helio::proto
