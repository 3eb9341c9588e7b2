#pragma once
// The compositor's contact file: how a simulation finds a running compositor group. Root
// writes it once its sockets are bound; it holds the session token, so it is created with
// mode 0600 and appears atomically (a reader never sees a half-written token).
//
// The format is a small TOML document, so the simulation side reads it with its TOML parser:
//   # heliograph compositor contact file
//   endpoints = ["tcp://127.0.0.1:5700", "tcp://127.0.0.1:5701"]   # rank c at index c
//   token = "<64 hex digits>"
//   tap = "tcp://127.0.0.1:5710"                                  # "" when there is no tap
//   pid = 12345                                                    # root's process id
#include <string>
#include <vector>

namespace helio {

struct ContactInfo {
  std::vector<std::string> endpoints;  // one per compositor rank, rank order
  std::string token_hex;
  std::string tap;  // empty: no live tap
  long pid = 0;     // root's process id, for stopping the daemon with a signal
  bool operator==(const ContactInfo&) const = default;
};

// The file's text for `info`.
std::string format_contact(const ContactInfo& info);

// Writes `path` atomically with mode 0600. Returns "" or a message naming the path and reason.
std::string write_contact_file(const std::string& path, const ContactInfo& info);

struct ContactReadResult {
  ContactInfo info;
  std::string error;  // empty on success; names the file, line and what is wrong
  bool ok() const { return error.empty(); }
};

// Reads back what write_contact_file writes (exactly that subset of TOML: comments, and
// `key = "string"`, `key = integer`, `key = ["string", ...]` on one line each).
ContactReadResult parse_contact(const std::string& text, const std::string& where);
ContactReadResult read_contact_file(const std::string& path);

}  // namespace helio
