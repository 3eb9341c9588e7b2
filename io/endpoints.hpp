#pragma once
// Compositor endpoints: rank c of the group listens on the base endpoint's port + c, and a
// listening address must be local unless the operator opts out (no transport security yet).
#include <cstdint>
#include <string>

namespace helio {

struct RankEndpoint {
  std::string endpoint;  // when error is empty
  std::string error;     // names the endpoint and what is wrong
  bool ok() const { return error.empty(); }
};

// tcp://HOST:PORT -> tcp://HOST:(PORT + rank); ipc:// and inproc:// get "-<rank>" appended for
// ranks above 0 (rank 0 keeps the name as given, so a one-rank group listens where told).
RankEndpoint endpoint_for_rank(const std::string& base, std::uint32_t rank);

// True for ipc://, inproc:// and tcp:// on 127.0.0.0/8, ::1 or "localhost". Wildcards
// ("*", 0.0.0.0) and every other host are not loopback.
bool is_loopback(const std::string& endpoint);

}  // namespace helio
