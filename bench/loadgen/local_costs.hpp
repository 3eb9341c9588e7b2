#pragma once
// What one frame costs in this process, with nothing else running: the same steps the
// simulation side and the compositor take, timed apart so that the per-level costs of a
// larger run can be worked out from them (docs/PERFORMANCE.md, "Scale"):
//   encode  proto::encode of every tile (the sender's share)
//   decode  proto::decode and to_float_tile of every message (a compositor rank, on arrival)
//   fold    ordered_reduce of the decoded tiles in visibility order (the local composite)
//   over    one tree level: the folded frame over a copy of itself (what a rank does with
//           its peer's part)
// Each is the fastest of a few repeats.
#include "bench/loadgen/captured_frame.hpp"

namespace helio::loadgen {

struct LocalCosts {
  double encode_ms = 0, decode_ms = 0, fold_ms = 0, over_ms = 0;
  double header_us = 0;  // decode of one header-only tile message, per tile
  std::uint64_t frame_px = 0;  // pixels of the folded frame's box
};

LocalCosts local_costs(const CapturedFrame& frame, int repeats = 5);

}  // namespace helio::loadgen
