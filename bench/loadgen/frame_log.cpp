#include "bench/loadgen/frame_log.hpp"

#include <cstdio>
#include <sstream>

namespace helio::loadgen {

std::optional<FrameLine> parse_frame_line(const std::string& line) {
  if (line.find("frame cycle ") == std::string::npos) return std::nullopt;
  const auto at = line.find(", received ");
  const auto arrow = line.rfind(" -> ");
  if (at == std::string::npos || arrow == std::string::npos) return std::nullopt;
  FrameLine f;
  if (std::sscanf(line.c_str() + at, ", received %lf KiB, tree %lf KiB, composite %lf ms, encode %lf ms, write %lf ms",
                  &f.received_kib, &f.tree_kib, &f.composite_ms, &f.encode_ms, &f.write_ms) != 5)
    return std::nullopt;
  f.complete = line.find(", complete, ") != std::string::npos;
  f.path = line.substr(arrow + 4);
  return f;
}

std::map<std::string, FrameLine> frame_lines(const std::string& log_text) {
  std::map<std::string, FrameLine> out;
  std::istringstream in(log_text);
  for (std::string line; std::getline(in, line);)
    if (auto f = parse_frame_line(line)) out[f->path] = *f;
  return out;
}

}  // namespace helio::loadgen
