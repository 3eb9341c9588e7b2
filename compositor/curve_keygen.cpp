#include "compositor/curve_keygen.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <zmq.h>

#include "compositor/private_file.hpp"

namespace helio {

std::optional<proto::CurveKeyFile> make_curve_pair() {
  char pub[proto::kZ85KeySize + 1] = {}, sec[proto::kZ85KeySize + 1] = {};
  if (!zmq_has("curve") || zmq_curve_keypair(pub, sec) != 0) return std::nullopt;
  proto::CurveKeyFile k;
  k.public_key = pub;
  k.secret_key = sec;
  return k;
}

bool curve_pair_matches(const std::string& public_key, const std::string& secret_key) {
  if (!proto::is_z85_key(public_key) || !proto::is_z85_key(secret_key)) return false;
  char derived[proto::kZ85KeySize + 1] = {};
  return zmq_curve_public(derived, secret_key.c_str()) == 0 && public_key == derived;
}

KeygenResult write_curve_keys(const std::string& dir, bool force) {
  KeygenResult r;
  namespace fs = std::filesystem;
  const std::string base = dir.empty() ? "." : dir;
  const std::string paths[3] = {base + "/" + kServerKeyFile, base + "/" + kServerPublicFile,
                                base + "/" + kClientKeyFile};
  if (!force)
    for (const std::string& p : paths)
      if (fs::exists(p)) {
        r.error = p + " already exists; pass --force to replace the keys (simulations and compositors "
                      "using the old ones will no longer connect)";
        return r;
      }
  std::error_code ec;
  if (!fs::is_directory(base, ec)) {
    if (::mkdir(base.c_str(), S_IRWXU) != 0) {
      r.error = "cannot create the key folder " + base + ": " + std::strerror(errno);
      return r;
    }
  }
  const auto server = make_curve_pair(), client = make_curve_pair();
  if (!server || !client) {
    r.error = "this libzmq has no CURVE support (it must be built with libsodium)";
    return r;
  }
  proto::CurveKeyFile server_file = *server;
  server_file.allow = {client->public_key};
  proto::CurveKeyFile server_public;
  server_public.public_key = server->public_key;
  const std::string texts[3] = {proto::format_key_file(server_file, "the compositor's"),
                                proto::format_key_file(server_public, "the compositor's"),
                                proto::format_key_file(*client, "the simulation's")};
  for (int i = 0; i < 3; ++i) {
    if (std::string e = write_private_file(paths[i], texts[i]); !e.empty()) {
      r.error = e;
      return r;
    }
    r.written.push_back(paths[i]);
  }
  return r;
}

}  // namespace helio
