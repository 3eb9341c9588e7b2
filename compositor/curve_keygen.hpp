#pragma once
// `helio-compositor --keygen DIR`: fresh CURVE key pairs (libzmq, backed by libsodium) for a
// compositor group and the simulations it lets in, as key files (proto/curve_keys.hpp), each
// written atomically with mode 0600:
//   DIR/server.key  the compositor's pair and the simulation public key it allows (--curve-secret)
//   DIR/server.pub  the compositor's public key ([render.compositor] server_key)
//   DIR/client.key  the simulation's pair ([render.compositor] client_key)
#include <optional>
#include <string>
#include <vector>

#include "proto/curve_keys.hpp"

namespace helio {

inline constexpr const char* kServerKeyFile = "server.key";
inline constexpr const char* kServerPublicFile = "server.pub";
inline constexpr const char* kClientKeyFile = "client.key";

// A new key pair, or nullopt when libzmq was built without CURVE.
std::optional<proto::CurveKeyFile> make_curve_pair();

// Whether `public_key` is the one `secret_key` yields (both Z85).
bool curve_pair_matches(const std::string& public_key, const std::string& secret_key);

struct KeygenResult {
  std::vector<std::string> written;  // paths, in the order above
  std::string error;                 // "" on success; `written` then lists what was written
  bool ok() const { return error.empty(); }
};

// Creates DIR (mode 0700) when missing. Refuses, writing nothing, when one of the files
// exists and `force` is false.
KeygenResult write_curve_keys(const std::string& dir, bool force);

}  // namespace helio
