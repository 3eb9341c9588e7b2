#include "proto/curve_keys.hpp"

#include <cstdio>
#include <filesystem>

#include "proto/flat_toml.hpp"

namespace helio::proto {
namespace {

// ZeroMQ RFC 32 (Z85): 85 printable characters, no quote or backslash.
constexpr std::string_view kZ85 =
    "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.-:+=^!/*?&<>()[]{}@%$#";

std::string octal_mode(std::filesystem::perms p) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%04o", static_cast<unsigned>(p) & 07777u);
  return buf;
}

}  // namespace

bool is_z85_key(std::string_view key) {
  if (key.size() != kZ85KeySize) return false;
  for (char c : key)
    if (kZ85.find(c) == std::string_view::npos) return false;
  return true;
}

std::string format_key_file(const CurveKeyFile& keys, const std::string& whose) {
  std::string out = "# heliograph CURVE keys: " + whose +
                    (keys.secret_key.empty() ? " (public key only)\n" : " (secret: keep mode 0600)\n");
  out += "public = " + flat_quoted(keys.public_key) + "\n";
  if (!keys.secret_key.empty()) out += "secret = " + flat_quoted(keys.secret_key) + "\n";
  if (!keys.allow.empty()) {
    out += "allow = [";
    for (std::size_t i = 0; i < keys.allow.size(); ++i) out += (i ? ", " : "") + flat_quoted(keys.allow[i]);
    out += "]\n";
  }
  return out;
}

CurveKeyReadResult parse_key_file(const std::string& text, const std::string& where, bool need_secret) {
  CurveKeyReadResult r;
  const FlatParse p = parse_flat_toml(text, where);
  if (!p.ok()) {
    r.error = p.error;
    return r;
  }
  using Kind = FlatEntry::Kind;
  for (const FlatEntry& e : p.entries) {
    const std::string at = where + ":" + std::to_string(e.line) + ": ";
    auto fail = [&](const std::string& why) {
      r.error = at + why;
      return r;
    };
    if (e.key == "public" || e.key == "secret") {
      if (e.kind != Kind::string || !is_z85_key(e.text))
        return fail(e.key + " must be a quoted key of " + std::to_string(kZ85KeySize) + " Z85 characters");
      (e.key == "public" ? r.keys.public_key : r.keys.secret_key) = e.text;
    } else if (e.key == "allow") {
      if (e.kind != Kind::list) return fail("allow must be a list of quoted public keys");
      for (const std::string& k : e.list)
        if (!is_z85_key(k)) return fail("allow: \"" + k + "\" is not a key of 40 Z85 characters");
      r.keys.allow = e.list;
    }
  }
  if (r.keys.public_key.empty()) r.error = where + ": no public key";
  else if (need_secret && r.keys.secret_key.empty()) r.error = where + ": no secret key (is this the .pub file?)";
  return r;
}

CurveKeyReadResult read_key_file(const std::string& path, bool need_secret) {
  CurveKeyReadResult r;
  std::string text;
  if (std::string e = read_small_file(path, "CURVE key file", text); !e.empty()) {
    r.error = e;
    return r;
  }
  r = parse_key_file(text, path, need_secret);
  if (!r.ok() || r.keys.secret_key.empty()) return r;
  std::error_code ec;
  const auto perms = std::filesystem::status(path, ec).permissions();
  using P = std::filesystem::perms;
  if (!ec && (perms & (P::group_all | P::others_all)) != P::none) {
    r.keys = {};
    r.error = "CURVE key file \"" + path + "\" holds a secret key but has mode " + octal_mode(perms) +
              " (group or others may access it); refusing it: run chmod 600 " + path;
  }
  return r;
}

}  // namespace helio::proto
