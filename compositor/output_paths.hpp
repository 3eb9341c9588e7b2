#pragma once
// Where a session's PNGs go: <folder>/<simulation name>/renders/<prefix><cycle %08d>.png.
// The folder comes from the simulation's SessionBegin. Relative folders are taken relative to
// the daemon's output root (its working folder by default). With an explicit output root the
// daemon confines every session to it: an absolute folder outside the root, or a relative one
// that climbs out with "..", is refused, so a token holder cannot make the daemon write
// anywhere its user can.
#include <cstdint>
#include <string>

namespace helio {

struct RendersFolder {
  std::string path;   // the renders folder, when error is empty
  std::string error;  // names the offending value
  bool ok() const { return error.empty(); }
};

// output_root: "" = the working folder, unconfined; otherwise the confining root.
RendersFolder renders_folder(const std::string& output_root, const std::string& session_folder,
                             const std::string& simulation_name);

// "<prefix><cycle as %08d>.png" (wider cycles keep all their digits).
std::string frame_file_name(const std::string& prefix, std::uint64_t cycle);

}  // namespace helio
