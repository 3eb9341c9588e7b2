#pragma once
// CURVE key files: the keys of ZeroMQ's CurveZMQ encryption and authentication, one small
// file per key pair in the contact file's TOML subset (proto/flat_toml.hpp). `helio-compositor
// --keygen DIR` writes them (mode 0600); the compositor reads its own pair with the simulation
// keys it lets in, the simulation reads its pair and the compositor's public key:
//   # heliograph CURVE keys: the compositor's (secret: keep mode 0600)
//   public = "<40 Z85 characters>"
//   secret = "<40 Z85 characters>"     # absent in a public-only file (server.pub)
//   allow = ["<client public key>"]    # the compositor's file: simulation keys let in
// A file holding a secret key is refused when its group or others may read it.
#include <string>
#include <string_view>
#include <vector>

namespace helio::proto {

inline constexpr std::size_t kZ85KeySize = 40;  // 32 bytes in Z85

// 40 characters of ZeroMQ's Z85 alphabet.
bool is_z85_key(std::string_view key);

struct CurveKeyFile {
  std::string public_key;          // Z85
  std::string secret_key;          // Z85; empty in a public-only file
  std::vector<std::string> allow;  // Z85 client public keys (the compositor's file)
  bool operator==(const CurveKeyFile&) const = default;
};

// The file's text; `whose` names the owner in its first-line comment.
std::string format_key_file(const CurveKeyFile& keys, const std::string& whose);

struct CurveKeyReadResult {
  CurveKeyFile keys;
  std::string error;  // names the file (and line) and what is wrong
  bool ok() const { return error.empty(); }
};

// Parses and checks every key (a public key is required; so is a secret when `need_secret`).
CurveKeyReadResult parse_key_file(const std::string& text, const std::string& where, bool need_secret);

// Reads `path`; refuses a file with a secret key that is not private to its owner, naming the
// file, its mode and the fix.
CurveKeyReadResult read_key_file(const std::string& path, bool need_secret);

}  // namespace helio::proto
