#pragma once
// The compositor's per-frame log line, read back for its costs:
//   frame cycle 00000003 scene 0 (N_): tiles 64/64, complete, received 812.4 KiB, tree 1024.0 KiB,
//   composite 12.30 ms, encode 20.11 ms, write 0.52 ms -> /out/sim/renders/N_00000003.png
// (one line; the daemon's format, compositor/daemon.cpp).
#include <map>
#include <optional>
#include <string>

namespace helio::loadgen {

struct FrameLine {
  bool complete = false;
  double received_kib = 0, tree_kib = 0, composite_ms = 0, encode_ms = 0, write_ms = 0;
  std::string path;  // the PNG written
};

std::optional<FrameLine> parse_frame_line(const std::string& line);

// Every written frame's line in a log, by PNG path (a later line for a path wins).
std::map<std::string, FrameLine> frame_lines(const std::string& log_text);

}  // namespace helio::loadgen
