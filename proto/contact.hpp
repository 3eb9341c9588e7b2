#pragma once
// The compositor's contact file: how a simulation finds a running compositor group (its K
// endpoints, the session token, the live tap). A small TOML document, written by the
// compositor root with mode 0600 and read by every simulation rank; both sides share this
// one definition of its format.
//   # heliograph compositor contact file
//   endpoints = ["tcp://127.0.0.1:5700", "tcp://127.0.0.1:5701"]   # rank c at index c
//   token = "<64 hex digits>"
//   tap = "tcp://127.0.0.1:5710"                                  # "" when there is no tap
//   pid = 12345                                                    # root's process id
//   curve_public = "<40 Z85 characters>"   # only when the group speaks CURVE: its public key
#include <string>
#include <vector>

namespace helio::proto {

struct ContactInfo {
  std::vector<std::string> endpoints;  // one per compositor rank, rank order
  std::string token_hex;
  std::string tap;  // empty: no live tap
  long pid = 0;     // root's process id, for stopping the daemon with a signal
  std::string curve_public;  // the group's CURVE public key (Z85); empty: plain connections
  bool operator==(const ContactInfo&) const = default;
};

// The file's text for `info`.
std::string format_contact(const ContactInfo& info);

struct ContactReadResult {
  ContactInfo info;
  std::string error;  // empty on success; names the file, line and what is wrong
  bool ok() const { return error.empty(); }
};

// Reads what format_contact writes (that subset of TOML: comments, and `key = "string"`,
// `key = integer`, `key = ["string", ...]` on one line each). Unknown keys are skipped so
// later versions can add some.
ContactReadResult parse_contact(const std::string& text, const std::string& where);
ContactReadResult read_contact_file(const std::string& path);

}  // namespace helio::proto
