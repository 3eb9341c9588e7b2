#pragma once
// The JSON header of a live-tap message. Each finished frame is published as three parts:
//   [topic: the scene's file prefix] [this header, one JSON object] [the PNG bytes]
// so a subscriber can filter scenes by topic (ZeroMQ prefix match; helio-tap also checks the
// whole topic) and decide from the header alone whether it wants the image.
//   {"session": 7, "cycle": 120, "time": 3.5, "scene": 0, "prefix": "N_", "field": "N",
//    "width": 512, "height": 512, "composite_ms": 1.2, "encode_ms": 4.0,
//    "missing_ranks": [3], "bytes": 123456, "seq": 41}
// bytes: wire bytes the compositor received for the frame; missing_ranks: simulation ranks
// whose tile did not arrive (empty for a complete frame); seq: the frame's number on this
// tap, from 1, counting frames the tap could not queue too, so a gap a subscriber sees is
// the number of frames it lost (0 from a compositor that does not number them).
#include <cstdint>
#include <string>
#include <vector>

namespace helio::proto {

struct TapHeader {
  std::uint64_t session = 0;
  std::uint64_t cycle = 0;
  double time = 0.0;
  std::uint32_t scene = 0;
  std::string prefix, field;
  std::uint32_t width = 0, height = 0;
  double composite_ms = 0.0, encode_ms = 0.0;
  std::vector<std::uint32_t> missing_ranks;
  std::uint64_t bytes = 0;
  std::uint64_t seq = 0;
  bool operator==(const TapHeader&) const = default;
};

std::string to_json(const TapHeader& header);

struct TapHeaderParse {
  TapHeader header;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// Reads a header written by to_json (or any JSON object with those keys; unknown keys are
// skipped, missing ones keep their defaults). Never throws.
TapHeaderParse parse_tap_header(const std::string& json);

}  // namespace helio::proto
