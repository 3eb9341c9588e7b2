#include "compositor/frame_assembler.hpp"

#include <algorithm>
#include <numeric>

#include "proto/abuffer_codec.hpp"

namespace helio {
namespace {

// Most late pieces come from ranks that are slow, not dead: say what to change.
constexpr const char* kLate =
    "the frame was already written without it (if its rank is slow rather than gone, raise "
    "render.compositor.frame_timeout or helio-compositor --frame-timeout)";

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::accepted: return "accepted";
    case Verdict::held: return "held";
    case Verdict::duplicate: return "duplicate";
    case Verdict::late: return "late";
    case Verdict::ended: return "ended";
    case Verdict::not_mine: return "not_mine";
    case Verdict::mismatch: return "mismatch";
    case Verdict::hold_full: return "hold_full";
  }
  return "unknown";
}

std::uint64_t piece_bytes(const FragmentTile& pixels) {
  return (std::uint64_t{pixels.rgba.size()} + pixels.depth.size()) * sizeof(float);
}

std::uint64_t piece_bytes(const proto::FrameOverlay& overlay) {
  std::uint64_t n = sizeof overlay;
  for (const proto::Primitive& item : overlay.overlay.items) {
    n += sizeof item;
    if (const auto* p = std::get_if<proto::Polyline>(&item)) n += p->points.size() * sizeof(proto::Point);
    if (const auto* g = std::get_if<proto::Gradient>(&item)) n += g->colors.size() * sizeof(proto::Rgba);
    if (const auto* t = std::get_if<proto::Text>(&item)) n += t->utf8.size();
  }
  return n;
}

std::uint64_t decoded_bytes(const proto::Tile& tile) {
  if (tile.box.empty()) return 0;
  const std::uint64_t floats = proto::is_fragment_encoding(tile.encoding) ? 5 : 4;
  return tile.box.area() * floats * sizeof(float);
}

FrameAssembler::FrameAssembler(AssemblerLimits limits) : limits_(limits) {
  limits_.compositors = std::max<std::uint32_t>(limits_.compositors, 1);
}

std::vector<AddOutcome> FrameAssembler::begin_session(std::uint64_t id, const SessionShape& shape,
                                                      Clock::time_point now) {
  if (sessions_.count(id) || retired_.count(id)) return {};
  Session s;
  s.shape = shape;
  // What this rank receives follows the session's composite mode (proto/composite_routing.hpp).
  s.routing = {shape.mode, shape.sim_ranks, limits_.compositors, shape.region_height};
  s.share = proto::rank_share(s.routing, limits_.rank);
  sessions_.emplace(id, s);

  std::vector<AddOutcome> out;
  std::deque<Held> keep;
  std::deque<Held> held = std::move(held_);
  held_.clear();
  for (Held& h : held) {
    const std::uint64_t owner = h.tile ? h.tile->session_id : h.overlay ? h.overlay->session_id : h.note->session;
    if (owner != id) {
      keep.push_back(std::move(h));
      continue;
    }
    if (h.note)
      note_remote(*h.note, h.note_from, h.note_complete, now);
    else
      out.push_back(h.tile ? add_piece(*h.tile, std::move(h.pixels), h.bytes, now)
                           : add_overlay(std::move(*h.overlay), now));
  }
  held_ = std::move(keep);
  held_bytes_ = std::accumulate(held_.begin(), held_.end(), std::uint64_t{0},
                                [](std::uint64_t n, const Held& h) { return n + h.memory; });
  return out;
}

bool FrameAssembler::end_session(std::uint64_t id, Clock::time_point now, Clock::duration grace) {
  auto it = sessions_.find(id);
  if (it == sessions_.end()) return false;
  it->second.ended = true;
  it->second.accept_until = now + grace;
  for (auto& [key, f] : frames_)
    if (key.session == id) f.deadline = std::min(f.deadline, now + grace);
  return true;
}

bool FrameAssembler::has_session(std::uint64_t id) const { return sessions_.count(id) != 0; }

const SessionShape* FrameAssembler::session(std::uint64_t id) const {
  auto it = sessions_.find(id);
  return it == sessions_.end() ? nullptr : &it->second.shape;
}

bool FrameAssembler::finished(const FrameKey& key) const { return finished_.count(key) != 0; }

bool FrameAssembler::local_complete(const Frame& f, const Session& s) const {
  return f.tiles.size() >= s.share.positions.size();
}

FrameAssembler::Frame& FrameAssembler::frame_for(const FrameKey& key, const Session& s,
                                                 Clock::time_point now, bool& created) {
  auto it = frames_.find(key);
  created = it == frames_.end();
  if (!created) return it->second;
  Frame f;
  f.first_seen = now;
  f.deadline = now + s.shape.frame_timeout;
  if (s.ended) f.deadline = std::min(f.deadline, s.accept_until);
  f.order = next_order_++;
  return frames_.emplace(key, std::move(f)).first->second;
}

AddOutcome FrameAssembler::refuse_unknown(FrameKey key, Verdict why, std::string what) {
  AddOutcome o;
  o.key = key;
  o.verdict = why;
  if (why == Verdict::hold_full)
    o.message = what + ": session " + std::to_string(key.session) + " is unknown and the piece alone is larger " +
                "than the hold for pieces waiting for their session (" + std::to_string(limits_.max_held_bytes >> 20) +
                " MiB)";
  return o;
}

bool FrameAssembler::hold_has_room(std::uint64_t bytes) const {
  return held_.size() < limits_.max_held && held_bytes_ + bytes <= limits_.max_held_bytes;
}

bool FrameAssembler::hold_can_fit(std::uint64_t bytes) const {
  return limits_.max_held > 0 && bytes <= limits_.max_held_bytes;
}

std::size_t FrameAssembler::make_hold_room(std::uint64_t bytes) {
  std::size_t dropped = 0;
  while (!held_.empty() && !hold_has_room(bytes)) {
    held_bytes_ -= held_.front().memory;
    held_.pop_front();
    ++dropped;
  }
  return dropped;
}

void FrameAssembler::hold(Held h) {
  held_bytes_ += h.memory;
  held_.push_back(std::move(h));
}

void FrameAssembler::count(Frame& f, const FrameKey& key, std::uint64_t bytes) {
  f.memory += bytes;
  frame_bytes_ += bytes;
  session_bytes_[key.session] += bytes;
}

std::uint64_t FrameAssembler::session_bytes(std::uint64_t id) const {
  auto it = session_bytes_.find(id);
  return it == session_bytes_.end() ? 0 : it->second;
}

std::optional<FrameKey> FrameAssembler::memory_victim() const {
  auto biggest = std::max_element(session_bytes_.begin(), session_bytes_.end(),
                                  [](const auto& a, const auto& b) { return a.second < b.second; });
  if (biggest == session_bytes_.end()) return std::nullopt;
  std::optional<FrameKey> oldest;
  std::uint64_t order = 0;
  for (const auto& [key, f] : frames_)
    if (key.session == biggest->first && f.memory > 0 && (!oldest || f.order < order)) {
      oldest = key;
      order = f.order;
    }
  return oldest;
}

AddOutcome FrameAssembler::add_tile(const proto::Tile& tile, FloatTile pixels,
                                    std::uint64_t wire_bytes, Clock::time_point now) {
  FragmentTile piece;
  piece.box = pixels.box;
  piece.rgba = std::move(pixels.rgba);
  return add_piece(tile, std::move(piece), wire_bytes, now);
}

AddOutcome FrameAssembler::add_fragments(const proto::Tile& tile, FragmentTile pixels,
                                         std::uint64_t wire_bytes, Clock::time_point now) {
  return add_piece(tile, std::move(pixels), wire_bytes, now);
}

AddOutcome FrameAssembler::add_piece(const proto::Tile& tile, FragmentTile pixels,
                                     std::uint64_t wire_bytes, Clock::time_point now) {
  pixels.order_position = tile.order_position;
  pixels.sim_rank = tile.sim_rank;
  const FrameKey key{tile.session_id, tile.cycle, tile.scene_index};
  const std::string what = proto::describe(tile) + " of session " + std::to_string(tile.session_id);
  AddOutcome o;
  o.key = key;
  auto fail = [&](Verdict v, const std::string& why) {
    o.verdict = v;
    o.message = what + ": " + why;
    return o;
  };

  auto sit = sessions_.find(tile.session_id);
  if (sit == sessions_.end()) {
    if (retired_.count(tile.session_id)) return fail(Verdict::ended, "the session has ended");
    const std::uint64_t memory = piece_bytes(pixels);
    if (!hold_can_fit(memory)) return refuse_unknown(key, Verdict::hold_full, what);
    o.evicted = make_hold_room(memory);
    Held h;
    h.since = now;
    h.tile = tile;
    h.tile->pixels.clear();
    h.tile->pixels.shrink_to_fit();
    h.pixels = std::move(pixels);
    h.bytes = wire_bytes;
    h.memory = memory;
    hold(std::move(h));
    o.verdict = Verdict::held;
    return o;
  }
  const Session& s = sit->second;
  if (finished(key)) return fail(Verdict::late, kLate);
  if (s.ended && !frames_.count(key) && now >= s.accept_until)
    return fail(Verdict::ended, "the session has ended");
  const std::uint32_t n = s.shape.sim_ranks;
  if (tile.scene_index >= s.shape.scenes)
    return fail(Verdict::mismatch, "the session has " + std::to_string(s.shape.scenes) + " scenes");
  if (tile.sim_rank >= n)
    return fail(Verdict::mismatch, "the session has " + std::to_string(n) + " simulation ranks");
  if (tile.order_position >= n)
    return fail(Verdict::mismatch, "order position " + std::to_string(tile.order_position) +
                                       " is not below the " + std::to_string(n) + " simulation ranks");
  if (tile.canvas_width != s.shape.region_width || tile.canvas_height != s.shape.region_height)
    return fail(Verdict::mismatch, "canvas " + std::to_string(tile.canvas_width) + "x" +
                                       std::to_string(tile.canvas_height) + " is not the session's region " +
                                       std::to_string(s.shape.region_width) + "x" +
                                       std::to_string(s.shape.region_height));
  if (proto::dense_encoding(tile.encoding) != s.shape.encoding)
    return fail(Verdict::mismatch, std::string("encoding ") + proto::to_string(tile.encoding) +
                                       " is not the session's " + proto::to_string(s.shape.encoding));
  if (!s.share.positions.contains(tile.order_position))
    return fail(Verdict::not_mine, "order position " + std::to_string(tile.order_position) +
                                       " belongs to compositor rank " +
                                       std::to_string(proto::tile_destinations(s.routing, tile.order_position).front().rank) +
                                       ", not " + std::to_string(limits_.rank));
  if (!s.share.whole_tiles && !tile.box.empty()) {
    const proto::RowRange rows = s.share.rows;
    if (tile.box.y0 < rows.y0 || tile.box.y1() > rows.y1)
      return fail(Verdict::not_mine, "rows " + std::to_string(tile.box.y0) + ".." + std::to_string(tile.box.y1()) +
                                         " reach outside compositor rank " + std::to_string(limits_.rank) +
                                         "'s strip " + std::to_string(rows.y0) + ".." + std::to_string(rows.y1));
  }

  Frame& f = frame_for(key, s, now, o.frame_created);
  if (f.tiles.count(tile.order_position))
    return fail(Verdict::duplicate, "order position " + std::to_string(tile.order_position) +
                                        " already arrived for this frame");
  // sim_ranks is kept sorted: a binary search, or N/K tiles would cost (N/K)^2 / 2 compares.
  if (std::binary_search(f.sim_ranks.begin(), f.sim_ranks.end(), tile.sim_rank))
    return fail(Verdict::duplicate, "this simulation rank already sent a tile for this frame");
  const bool was_complete = local_complete(f, s);
  count(f, key, piece_bytes(pixels));
  f.tiles.emplace(tile.order_position, std::move(pixels));
  f.sim_ranks.insert(std::upper_bound(f.sim_ranks.begin(), f.sim_ranks.end(), tile.sim_rank), tile.sim_rank);
  f.bytes += wire_bytes;
  f.tile_time = tile.sim_time;
  o.run_completed = !was_complete && local_complete(f, s);
  o.verdict = Verdict::accepted;
  return o;
}

AddOutcome FrameAssembler::add_overlay(proto::FrameOverlay overlay, Clock::time_point now) {
  const FrameKey key{overlay.session_id, overlay.cycle, overlay.scene_index};
  const std::string what = "frame overlay (scene " + std::to_string(overlay.scene_index) + ", cycle " +
                           std::to_string(overlay.cycle) + ") of session " + std::to_string(overlay.session_id);
  AddOutcome o;
  o.key = key;
  auto fail = [&](Verdict v, const std::string& why) {
    o.verdict = v;
    o.message = what + ": " + why;
    return o;
  };
  auto sit = sessions_.find(overlay.session_id);
  if (sit == sessions_.end()) {
    if (retired_.count(overlay.session_id)) return fail(Verdict::ended, "the session has ended");
    const std::uint64_t memory = piece_bytes(overlay);
    if (!hold_can_fit(memory)) return refuse_unknown(key, Verdict::hold_full, what);
    o.evicted = make_hold_room(memory);
    Held h;
    h.since = now;
    h.memory = memory;
    h.overlay = std::move(overlay);
    hold(std::move(h));
    o.verdict = Verdict::held;
    return o;
  }
  const Session& s = sit->second;
  if (finished(key)) return fail(Verdict::late, kLate);
  if (s.ended && !frames_.count(key) && now >= s.accept_until)
    return fail(Verdict::ended, "the session has ended");
  if (overlay.scene_index >= s.shape.scenes)
    return fail(Verdict::mismatch, "the session has " + std::to_string(s.shape.scenes) + " scenes");
  Frame& f = frame_for(key, s, now, o.frame_created);
  if (f.overlay) return fail(Verdict::duplicate, "the frame already has its overlay");
  // One tile per simulation rank is what completeness counts; say so when the sender differs.
  if (overlay.expected_tiles != 0 && overlay.expected_tiles != s.shape.sim_ranks)
    o.message = what + ": expects " + std::to_string(overlay.expected_tiles) +
                " tiles, but completeness counts one per simulation rank (" +
                std::to_string(s.shape.sim_ranks) + ")";
  count(f, key, piece_bytes(overlay));
  f.overlay = std::move(overlay);
  o.verdict = Verdict::accepted;
  return o;
}

void FrameAssembler::note_remote(const FrameKey& key, std::uint32_t from, bool complete,
                                 Clock::time_point now) {
  auto sit = sessions_.find(key.session);
  if (sit == sessions_.end()) {
    if (retired_.count(key.session) || !hold_can_fit(0)) return;
    make_hold_room(0);
    Held h;
    h.since = now;
    h.note = key;
    h.note_from = from;
    h.note_complete = complete;
    hold(std::move(h));
    return;
  }
  if (finished(key)) return;
  if (sit->second.ended && !frames_.count(key) && now >= sit->second.accept_until) return;
  bool created = false;
  Frame& f = frame_for(key, sit->second, now, created);
  if (complete) f.remote_complete.insert(from);
}

bool FrameAssembler::run_complete(const FrameKey& key) const {
  auto f = frames_.find(key);
  auto s = sessions_.find(key.session);
  return f != frames_.end() && s != sessions_.end() && local_complete(f->second, s->second);
}

bool FrameAssembler::ready(const FrameKey& key) const {
  auto fit = frames_.find(key);
  auto sit = sessions_.find(key.session);
  if (fit == frames_.end() || sit == sessions_.end()) return false;
  const Frame& f = fit->second;
  if (!f.overlay || !local_complete(f, sit->second)) return false;
  for (std::uint32_t c = 0; c < limits_.compositors; ++c) {
    if (c == limits_.rank || proto::run_of(c, sit->second.shape.sim_ranks, limits_.compositors).size() == 0)
      continue;
    if (!f.remote_complete.count(c)) return false;
  }
  return true;
}

std::vector<FrameKey> FrameAssembler::frames() const {
  std::vector<std::pair<std::uint64_t, FrameKey>> v;
  v.reserve(frames_.size());
  for (const auto& [key, f] : frames_) v.emplace_back(f.order, key);
  std::sort(v.begin(), v.end());
  std::vector<FrameKey> out;
  out.reserve(v.size());
  for (const auto& p : v) out.push_back(p.second);
  return out;
}

std::vector<FrameKey> FrameAssembler::ready_frames() const {
  std::vector<FrameKey> out;
  for (const FrameKey& k : frames())
    if (ready(k)) out.push_back(k);
  return out;
}

std::vector<FrameKey> FrameAssembler::overdue(Clock::time_point now) const {
  std::vector<FrameKey> out;
  for (const FrameKey& k : frames())
    if (frames_.at(k).deadline <= now) out.push_back(k);
  return out;
}

AssembledFrame FrameAssembler::take(const FrameKey& key) {
  AssembledFrame out;
  out.key = key;
  bool fragments = false;
  if (auto s = sessions_.find(key.session); s != sessions_.end()) {
    out.run_size = s->second.share.positions.size();
    fragments = s->second.shape.mode == proto::CompositeMode::abuffer;
  }
  if (auto it = frames_.find(key); it != frames_.end()) {
    Frame& f = it->second;
    out.known = true;
    for (auto& [pos, t] : f.tiles) {  // std::map: position order
      if (fragments) {
        out.fragments.push_back(std::move(t));
      } else {
        FloatTile colour;
        colour.box = t.box;
        colour.rgba = std::move(t.rgba);
        out.tiles.push_back(std::move(colour));
      }
    }
    out.sim_ranks = std::move(f.sim_ranks);
    out.bytes = f.bytes;
    out.sim_time = f.overlay ? f.overlay->sim_time : f.tile_time;
    out.overlay = std::move(f.overlay);
    out.first_seen = f.first_seen;
    frame_bytes_ -= f.memory;
    if (auto sb = session_bytes_.find(key.session); sb != session_bytes_.end()) {
      sb->second -= f.memory;
      if (sb->second == 0) session_bytes_.erase(sb);
    }
    frames_.erase(it);
  }
  if (finished_.insert(key).second) {
    finished_order_.push_back(key);
    if (finished_order_.size() > limits_.remember_finished) {
      finished_.erase(finished_order_.front());
      finished_order_.pop_front();
    }
  }
  return out;
}

std::size_t FrameAssembler::expire_held(Clock::time_point now) {
  const std::size_t before = held_.size();
  std::erase_if(held_, [&](const Held& h) {
    const bool expired = now - h.since >= limits_.hold_for;
    if (expired) held_bytes_ -= h.memory;
    return expired;
  });
  return before - held_.size();
}

std::vector<std::uint64_t> FrameAssembler::retire_ended_sessions(Clock::time_point now) {
  std::vector<std::uint64_t> out;
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    const std::uint64_t id = it->first;
    const bool busy = std::any_of(frames_.begin(), frames_.end(),
                                  [&](const auto& kv) { return kv.first.session == id; });
    if (it->second.ended && !busy && now >= it->second.accept_until) {
      out.push_back(id);
      retired_.insert(id);
      retired_order_.push_back(id);
      if (retired_order_.size() > limits_.remember_finished) {
        retired_.erase(retired_order_.front());
        retired_order_.pop_front();
      }
      it = sessions_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

}  // namespace helio
