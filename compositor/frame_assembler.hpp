#pragma once
// Collects the pieces of each frame on one compositor rank and says when a frame may be
// reduced. Pure bookkeeping (no MPI, no sockets, time passed in), so it is unit-tested alone.
//
// Ordered sessions: every rank holds, per frame, the tiles of its own run of the visibility
// order (see routing.hpp). A-buffer (dome) sessions: every rank holds one tile from each
// simulation rank, cropped to the rank's image strip, so its "run" is every position. A rank's
// run is complete when it holds one tile for each position it owns; every simulation rank
// sends exactly one tile per frame and destination (a header-only one when it has nothing to
// show there). The root additionally holds the frame's overlay and what the other ranks
// reported (seen / run complete): a frame is ready at the root when the overlay is there and
// every rank's run is complete. A frame that is not ready by its deadline (first sign of it +
// the session's frame timeout) is overdue; the daemon then reduces what arrived.
//
// Tiles and overlays for a session not yet begun are held (bounded, for at most the hold
// time), because the simulation's SessionBegin and another rank's first tile travel on
// different connections and may arrive in either order.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compositor/abuffer_merge.hpp"
#include "compositor/float_tile.hpp"
#include "compositor/frame_key.hpp"
#include "proto/composite_routing.hpp"
#include "proto/messages.hpp"

namespace helio {

using Clock = std::chrono::steady_clock;

struct AssemblerLimits {
  std::uint32_t rank = 0, compositors = 1;  // this rank and the group size K
  std::size_t max_held = 4096;              // tiles + overlays held for unknown sessions
  std::uint64_t max_held_bytes = std::uint64_t{1} << 30;  // their decoded pixels (piece_bytes)
  Clock::duration hold_for = std::chrono::seconds(30);
  std::size_t remember_finished = 4096;     // finished frames remembered to spot late tiles
};

// Memory a piece occupies while it waits: its decoded floats (colour, and depth for
// fragments), or for an overlay its display list. The daemon's fragment budget counts these.
std::uint64_t piece_bytes(const FragmentTile& pixels);
std::uint64_t piece_bytes(const proto::FrameOverlay& overlay);
// What decoding `tile` will occupy, from its header alone (before anything is decoded).
std::uint64_t decoded_bytes(const proto::Tile& tile);

// What the assembler keeps of a session (from its SessionBegin).
struct SessionShape {
  std::uint32_t sim_ranks = 1;
  std::uint32_t region_width = 0, region_height = 0;
  proto::PixelEncoding encoding = proto::PixelEncoding::rgba8;
  proto::CompositeMode mode = proto::CompositeMode::ordered;
  std::uint32_t scenes = 0;
  Clock::duration frame_timeout = std::chrono::seconds(30);
};

enum class Verdict {
  accepted,          // stored in its frame
  held,              // its session is unknown yet: kept until it begins or the hold expires
  duplicate,         // this frame already has this position (or this overlay)
  late,              // the frame was already reduced
  ended,             // the session has ended
  not_mine,          // the position belongs to another compositor rank
  mismatch,          // disagrees with its session: scene, position, rank, canvas or encoding
  hold_full,         // unknown session and the piece alone is larger than the hold
};
const char* to_string(Verdict v);

struct AddOutcome {
  Verdict verdict = Verdict::accepted;
  FrameKey key;
  std::string message;         // for anything but accepted / held: why, naming the tile
  bool frame_created = false;  // the first piece of this frame on this rank
  bool run_completed = false;  // this piece completed this rank's run
  // Pieces of unknown sessions dropped from the hold, oldest first, to make room for this
  // one: a sender flooding the hold with sessions that never begin loses its old pieces
  // rather than keeping out those of a session whose begin is on its way.
  std::size_t evicted = 0;
};

// A frame as handed to the reduction: this rank's tiles in visibility order (absent
// positions left out: they are transparent), or for an A-buffer session its fragment tiles,
// and what arrived.
struct AssembledFrame {
  FrameKey key;
  bool known = false;                  // false when nothing of it was here
  std::vector<FloatTile> tiles;        // ordered session: this rank's run, front first
  std::vector<FragmentTile> fragments;  // A-buffer session: this rank's strip of each sim rank
  std::vector<std::uint32_t> sim_ranks;  // simulation ranks whose tile arrived here, ascending
  std::uint32_t run_size = 0;          // positions this rank owns
  std::uint64_t bytes = 0;             // wire bytes of the tiles received
  double sim_time = 0.0;               // from the overlay, else from a tile
  std::optional<proto::FrameOverlay> overlay;  // root only
  Clock::time_point first_seen{};
};

class FrameAssembler {
 public:
  explicit FrameAssembler(AssemblerLimits limits);

  // Registers a session and replays what was held for it; outcomes of the replayed pieces.
  // A second begin for a known (or ended) session id is ignored (returns nothing).
  std::vector<AddOutcome> begin_session(std::uint64_t id, const SessionShape& shape, Clock::time_point now);
  // After the end, frames of the session still held get a deadline at most `grace` away, and
  // new pieces of it are refused. Returns false for an unknown session.
  bool end_session(std::uint64_t id, Clock::time_point now, Clock::duration grace);
  bool has_session(std::uint64_t id) const;
  const SessionShape* session(std::uint64_t id) const;

  // `tile` carries the header fields (its pixels are not used); `pixels` is its decoded form:
  // colour for rgba8 / rgba16f tiles, fragments for abuffer / abuffer16f ones.
  AddOutcome add_tile(const proto::Tile& tile, FloatTile pixels, std::uint64_t wire_bytes,
                      Clock::time_point now);
  AddOutcome add_fragments(const proto::Tile& tile, FragmentTile pixels, std::uint64_t wire_bytes,
                           Clock::time_point now);
  AddOutcome add_overlay(proto::FrameOverlay overlay, Clock::time_point now);
  // Root: what rank `from` reported about a frame (its run complete or merely started).
  // Creates the frame if needed so its deadline starts with the first sign anywhere. Reports
  // for a session the root has not begun yet are held like tiles: another rank may have had
  // its SessionBegin first.
  void note_remote(const FrameKey& key, std::uint32_t from, bool run_complete, Clock::time_point now);

  bool run_complete(const FrameKey& key) const;
  // Root: overlay present and every rank with a non-empty run complete.
  bool ready(const FrameKey& key) const;

  // Frames held, oldest first sign first; the three views the daemon's root acts on.
  std::vector<FrameKey> frames() const;
  std::vector<FrameKey> ready_frames() const;
  std::vector<FrameKey> overdue(Clock::time_point now) const;
  std::size_t frame_count() const { return frames_.size(); }

  // Memory of the pieces held in frames and in the hold (piece_bytes), and of one session.
  std::uint64_t memory_bytes() const { return frame_bytes_ + held_bytes_; }
  std::uint64_t held_bytes() const { return held_bytes_; }
  std::uint64_t session_bytes(std::uint64_t id) const;
  // Whether a piece of `bytes` for an unknown session would still fit in the hold.
  bool hold_has_room(std::uint64_t bytes) const;
  // Whether it fits once older held pieces are dropped (false: it alone is too large).
  bool hold_can_fit(std::uint64_t bytes) const;
  // The frame to give up when memory runs short: the oldest frame of the session holding the
  // most memory in frames (so a session flooding the compositor pays for itself first).
  std::optional<FrameKey> memory_victim() const;

  // Removes the frame (whatever it holds) and remembers it as finished.
  AssembledFrame take(const FrameKey& key);

  // Drops held pieces older than the hold time; returns how many were dropped.
  std::size_t expire_held(Clock::time_point now);
  std::size_t held_count() const { return held_.size(); }

  // Frees the state of ended sessions whose frames are all taken; returns their ids.
  std::vector<std::uint64_t> retire_ended_sessions(Clock::time_point now = Clock::time_point::max());

 private:
  struct Session {
    SessionShape shape;
    proto::RoutingShape routing;
    proto::RankShare share;  // what this rank receives of each frame
    bool ended = false;
    // After the end, stragglers (tiles of slower simulation ranks, which may arrive after the
    // end relayed by the root) are still taken until then.
    Clock::time_point accept_until{};
  };
  struct Frame {
    Clock::time_point first_seen{}, deadline{};
    std::uint64_t order = 0;  // creation order, for "oldest first"
    std::map<std::uint32_t, FragmentTile> tiles;  // by order position; depth empty if ordered
    std::vector<std::uint32_t> sim_ranks;
    std::uint64_t bytes = 0;
    double tile_time = 0.0;
    std::optional<proto::FrameOverlay> overlay;
    std::set<std::uint32_t> remote_complete;
    std::uint64_t memory = 0;  // piece_bytes of its tiles and overlay
  };
  struct Held {
    Clock::time_point since{};
    std::optional<proto::Tile> tile;  // header only
    FragmentTile pixels;
    std::uint64_t bytes = 0;
    std::optional<proto::FrameOverlay> overlay;
    std::optional<FrameKey> note;  // a remote report: frame, rank, run complete
    std::uint32_t note_from = 0;
    bool note_complete = false;
    std::uint64_t memory = 0;
  };

  AddOutcome add_piece(const proto::Tile& tile, FragmentTile pixels, std::uint64_t wire_bytes,
                       Clock::time_point now);
  Frame& frame_for(const FrameKey& key, const Session& s, Clock::time_point now, bool& created);
  bool finished(const FrameKey& key) const;
  bool local_complete(const Frame& f, const Session& s) const;
  AddOutcome refuse_unknown(FrameKey key, Verdict why, std::string what);
  void count(Frame& f, const FrameKey& key, std::uint64_t bytes);
  void hold(Held h);
  // Drops the oldest held pieces until `bytes` more fit; how many went.
  std::size_t make_hold_room(std::uint64_t bytes);

  AssemblerLimits limits_;
  std::map<std::uint64_t, Session> sessions_;
  std::map<FrameKey, Frame> frames_;
  std::uint64_t next_order_ = 0;
  std::deque<Held> held_;
  std::uint64_t held_bytes_ = 0, frame_bytes_ = 0;
  std::map<std::uint64_t, std::uint64_t> session_bytes_;  // frame memory by session
  std::set<FrameKey> finished_;
  std::deque<FrameKey> finished_order_;
  std::set<std::uint64_t> retired_;  // ended sessions whose state is freed
  std::deque<std::uint64_t> retired_order_;
};

}  // namespace helio
