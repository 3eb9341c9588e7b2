#pragma once
// One frame of N emulated simulation ranks, as the real Renderer makes it: the global grid
// split into N blocks (the demo's layout), all of them handed to one Renderer in this process
// (MPI_COMM_SELF, N local boxes), and its messages collected instead of sent. The session,
// the N tiles (each with its own sim rank and order position) and the overlay are then
// replayed as many times as wanted, so frames can be pushed at the compositor's pace without
// rendering each one.
#include <cstdint>
#include <string>
#include <vector>

#include "examples/demo_options.hpp"
#include "proto/messages.hpp"
#include "sim_side/config/config.hpp"

namespace helio::loadgen {

struct CapturedFrame {
  proto::SessionBegin session;
  std::vector<proto::Tile> tiles;  // one per emulated rank, in sim-rank order
  proto::FrameOverlay overlay;
  double render_s = 0;             // wall time of the render (0 when read from the cache)
};

struct CaptureResult {
  CapturedFrame frame;
  std::string error;  // non-empty: nothing captured; says why
  bool ok() const { return error.empty(); }
};

// Renders step 0 of `config`'s first scene with the demo's analytic problem over `ranks`
// blocks. Needs MPI initialized.
CaptureResult capture_frame(const Config& config, const demo::DemoOptions& demo, int ranks);

// A cache file holds the captured messages in the wire format itself (each one a u64
// little-endian length and the message, encoded with a fixed local token), so reading it back
// goes through the decoder's checks.
std::string save_frame(const CapturedFrame& frame, const std::string& path);
CaptureResult load_frame(const std::string& path);

}  // namespace helio::loadgen
