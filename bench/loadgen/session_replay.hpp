#pragma once
// Replays a captured frame as one session of `frames` frames: the session from emulated rank
// 0 to every compositor rank, then per frame each emulated rank's tile to the compositor rank
// that owns its order position and rank 0's overlay to the root, with at most `window`
// frames whose PNG is not yet on disk. Frame f is cycle f.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/loadgen/captured_frame.hpp"
#include "proto/messages.hpp"

namespace helio::loadgen {

struct ReplayPlan {
  std::vector<std::string> endpoints;  // compositor ranks, rank order
  proto::SessionToken token{};
  std::uint64_t session_id = 0;
  std::string simulation_name;  // the session's (its renders folder's) name
  std::string renders;          // where the compositor will write this session's PNGs
  int frames = 4;
  int window = 1;
  std::uint32_t pool = 0;       // sockets per compositor rank; 0: one per emulated rank
  double png_timeout_s = 120;
};

struct FrameTiming {
  double encode_ms = 0;   // building this frame's messages (not sent yet)
  double send_ms = 0;     // handing them to ZeroMQ
  double latency_ms = -1; // last message handed over -> PNG renamed into place (-1: never came)
  std::uint64_t bytes = 0;  // on the wire: tiles and overlay
  std::string png;        // its path
};

struct ReplayResult {
  std::vector<FrameTiming> frames;
  double wall_s = 0;      // first message to last PNG
  std::size_t sockets = 0;
  std::string error;
  bool ok() const { return error.empty(); }
};

ReplayResult replay(const CapturedFrame& frame, const ReplayPlan& plan);

}  // namespace helio::loadgen
