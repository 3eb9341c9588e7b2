#include "compositor/daemon.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>
#include <unordered_map>
#include <variant>
#include <vector>

#include "compositor/answer_limiter.hpp"
#include "compositor/contact_file.hpp"
#include "compositor/daemon_log.hpp"
#include "io/endpoints.hpp"
#include "compositor/frame_assembler.hpp"
#include "compositor/frame_image.hpp"
#include "compositor/frame_writer.hpp"
#include "compositor/group_channel.hpp"
#include "compositor/live_tap.hpp"
#include "compositor/output_paths.hpp"
#include "compositor/strategies/strategy.hpp"
#include "compositor/tile_decode.hpp"
#include "proto/abuffer_codec.hpp"
#include "proto/answer.hpp"
#include "proto/routing.hpp"
#include "proto/token.hpp"

namespace helio {
namespace {

constexpr int kGroupTag = 1, kTreeTag = 2;
constexpr auto kPollSolo = std::chrono::milliseconds(5);   // K == 1: nothing else to serve
constexpr auto kPollGroup = std::chrono::milliseconds(2);  // K > 1: MPI peers wait on us
constexpr int kBurst = 256;                                // messages read per loop turn ...
constexpr auto kBurstTime = std::chrono::milliseconds(5);  // ... or this long, so MPI is served
constexpr auto kDrainWait = std::chrono::seconds(5);       // shutdown: wait for ranks' drains

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

std::string kib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f KiB", static_cast<double>(bytes) / 1024.0);
  return buf;
}

std::string ms(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f ms", v);
  return buf;
}

constexpr auto kIdleReclaim = std::chrono::seconds(60);  // full session table: idle ones may go
constexpr const char* kMemoryReason = "memory budget";
constexpr const char* kInFlightReason = "more than ";  // ... N frames in flight in session S

// Frames a limit forced out come in floods when a sender misbehaves: their lines are rate-limited.
bool forced_by_limit(const std::string& reason) {
  return reason == kMemoryReason || reason.rfind(kInFlightReason, 0) == 0;
}

// Complete frames not logged one by one (without --verbose), summed until their summary.
struct QuietFrames {
  std::uint64_t frames = 0, first_cycle = 0, last_cycle = 0;
  double composite_ms = 0, encode_ms = 0, write_ms = 0;  // sums
  std::string latest;                                     // the last one's path
  Clock::time_point since{};                              // when the first of them was written
};

struct SessionRecord {
  std::shared_ptr<const proto::SessionBegin> begin;
  std::string renders;  // folder the PNGs go to
  std::uint64_t written = 0, incomplete = 0, failed = 0;
  bool ended = false;
  Clock::time_point last_seen{};  // its last accepted message
  QuietFrames quiet;
};

// How often each limit acted (CompositorOptions), for the "stopped" line.
struct LimitCounts {
  std::uint64_t oversize = 0;          // tiles longer than their session's largest legal tile
  std::uint64_t frames_forced = 0;     // frames written early: too many in flight in their session
  std::uint64_t sessions_refused = 0;  // session begins beyond --max-sessions
  std::uint64_t memory_frames = 0;     // frames written early or given up for the fragment budget
  std::uint64_t memory_refused = 0;    // pieces refused for it (alone too big) or dropped from the full hold

  std::string summary() const {
    return "limits: " + std::to_string(oversize) + " tile(s) over their session's size, " +
           std::to_string(frames_forced) + " frame(s) written early (--max-frames), " +
           std::to_string(sessions_refused) + " session(s) refused (--max-sessions), " +
           std::to_string(memory_frames) + " frame(s) cut and " + std::to_string(memory_refused) +
           " piece(s) refused for memory (--max-fragment-mib)";
  }
};

// Per-rank state of one run_compositor call.
class Daemon {
 public:
  Daemon(const CompositorOptions& o, MPI_Comm comm, zmq::context_t& ctx, const std::atomic<bool>& stop)
      : opt_(o), ctx_(ctx), stop_(stop), log_(o.log, 0) {
    solo_ = comm == MPI_COMM_SELF || comm == MPI_COMM_NULL;
    if (!solo_) {
      MPI_Comm_dup(comm, &comm_);  // our tags never meet the caller's traffic
      MPI_Comm_rank(comm_, &rank_);
      MPI_Comm_size(comm_, &size_);
      if (size_ == 1) {
        MPI_Comm_free(&comm_);
        solo_ = true;
      }
    }
    log_ = DaemonLog(o.log, rank_);
    if (!solo_) channel_ = std::make_unique<GroupChannel>(comm_, kGroupTag);
  }

  ~Daemon() {
    channel_.reset();
    if (!solo_) MPI_Comm_free(&comm_);
  }

  int run();

 private:
  // Per connection that has delivered a message with the token: how many (answered as
  // progress), whether it was told `accepted`, and when it was last heard (bounded: see delivered).
  struct Peer {
    std::uint64_t delivered = 0;
    bool greeted = false;
    Clock::time_point seen{};
  };
  bool root() const { return rank_ == 0; }
  bool start();
  void turn();
  void read_socket(int limit);
  void on_message(const zmq::message_t& peer, const zmq::message_t& m, Clock::time_point now);
  void on_session_begin(const zmq::message_t& peer, Peer& from, proto::SessionBegin&& msg, Clock::time_point now);
  bool answer(const zmq::message_t& peer, proto::AnswerKind kind, std::uint64_t session, Clock::time_point now);
  void send_answer(const zmq::message_t& peer, proto::AnswerKind kind, std::uint64_t session, std::uint64_t received);
  Peer& delivered(const zmq::message_t& peer, std::uint64_t session, Clock::time_point now);
  void on_tile(proto::Tile&& tile, std::size_t bytes, Clock::time_point now);
  void on_overlay(proto::FrameOverlay&& msg, Clock::time_point now);
  void on_session_end(const proto::SessionEnd& msg, Clock::time_point now);
  void end_session(std::uint64_t id, Clock::time_point now);
  void on_outcome(const AddOutcome& o);
  void on_group(const GroupMessage& m);
  void schedule(Clock::time_point now);
  void reduce(const FrameKey& key, const std::string& reason);
  void on_done(FrameDone&& d);
  void log_quiet(std::uint64_t id, SessionRecord& s);  // the summary of s.quiet, then resets it
  void housekeeping(Clock::time_point now);
  void shutdown();
  void reject(const std::string& category, const std::string& text);
  bool make_room(std::uint64_t bytes, const std::string& what);
  bool oversize(const zmq::message_t& m);
  bool admit_session(const std::string& which, Clock::time_point now);
  std::string stopped_line() const;
  bool drained() const;

  const CompositorOptions& opt_;
  zmq::context_t& ctx_;
  const std::atomic<bool>& stop_;
  DaemonLog log_;
  bool solo_ = true;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::unique_ptr<GroupChannel> channel_;

  proto::SessionToken token_{};
  // ROUTER: every message comes with its connection's routing id, which an answer goes back to.
  std::unique_ptr<zmq::socket_t> inbox_;
  std::unique_ptr<CurveGate> gate_;  // after inbox_: stopped before the socket closes
  std::unique_ptr<LiveTap> tap_;
  std::unique_ptr<FrameWriter> writer_;
  std::unique_ptr<FrameAssembler> frames_;
  std::map<std::uint64_t, SessionRecord> sessions_;
  AnswerLimiter answers_;
  std::unordered_map<std::string, Peer> peers_;

  bool stopping_ = false, stop_requested_ = false, leave_ = false;
  Clock::time_point drain_until_{};  // with stop_drain_s: stop once drained or at this time
  int drained_ = 0;
  Clock::time_point last_housekeeping_{};
  std::uint64_t received_ = 0, received_bytes_ = 0, rejected_ = 0;
  std::uint64_t written_ = 0, incomplete_ = 0, failed_ = 0;
  LimitCounts limits_;
};

bool Daemon::start() {
  std::string error = check_options(opt_);
  std::string endpoint;
  if (error.empty()) {
    const RankEndpoint e = endpoint_for_rank(opt_.listen, static_cast<std::uint32_t>(rank_));
    if (!e.ok()) error = e.error;
    endpoint = e.endpoint;
  }
  if (error.empty()) {
    try {
      inbox_ = std::make_unique<zmq::socket_t>(ctx_, zmq::socket_type::router);
      inbox_->set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(opt_.max_message_bytes));
      inbox_->set(zmq::sockopt::linger, 0);
      inbox_->set(zmq::sockopt::rcvhwm, opt_.receive_queue);
      inbox_->set(zmq::sockopt::sndhwm, 16);  // answers are small and few; a deaf peer loses them
      if (opt_.curve) {
        // The gate answers the handshakes, so it exists before anyone can connect.
        gate_ = std::make_unique<CurveGate>(ctx_, *opt_.curve, opt_.log, rank_);
        make_curve_server(*inbox_, *opt_.curve);
        gate_->watch(*inbox_);
      }
      inbox_->bind(endpoint);
      if (gate_) gate_->start();
    } catch (const zmq::error_t& e) {
      error = (opt_.curve && !gate_ ? std::string("cannot start the CURVE handshake handler: ")
                                    : "cannot listen on " + endpoint + ": ") + e.what();
    }
  }
  if (error.empty() && root() && !opt_.tap.empty()) {
    try {
      tap_ = std::make_unique<LiveTap>(ctx_, opt_.tap);
    } catch (const zmq::error_t& e) {
      error = "cannot open the live tap on " + opt_.tap + ": " + e.what();
    }
  }
  // Every rank must know whether the whole group came up, or the others would wait forever.
  int ok = error.empty() ? 1 : 0, all_ok = ok;
  if (!solo_) MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, comm_);
  if (!ok) log_.line("error: " + error);
  if (!all_ok) {
    if (root()) log_.line("error: the compositor group could not start (see the lines above)");
    return false;
  }

  token_ = opt_.token ? *opt_.token : proto::make_token();
  // One token for the whole group: the root's.
  if (!solo_) MPI_Bcast(token_.data(), static_cast<int>(token_.size()), MPI_BYTE, 0, comm_);
  AssemblerLimits limits;
  limits.rank = static_cast<std::uint32_t>(rank_);
  limits.compositors = static_cast<std::uint32_t>(size_);
  limits.hold_for = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(opt_.frame_timeout_s.value_or(30.0)));
  limits.max_held_bytes = opt_.max_fragment_bytes / 4;
  frames_ = std::make_unique<FrameAssembler>(limits);
  if (root()) {
    writer_ = std::make_unique<FrameWriter>(opt_.writer_threads, opt_.writer_queue, opt_.png_threads);
    ContactInfo contact;
    for (int c = 0; c < size_; ++c)
      contact.endpoints.push_back(endpoint_for_rank(opt_.listen, static_cast<std::uint32_t>(c)).endpoint);
    contact.token_hex = proto::to_hex(token_);
    contact.tap = tap_ ? tap_->endpoint() : "";
    contact.pid = static_cast<long>(::getpid());
    if (opt_.curve) contact.curve_public = opt_.curve->public_key;
    if (!opt_.contact_path.empty()) {
      if (std::string e = write_contact_file(opt_.contact_path, contact); !e.empty())
        log_.line("warning: " + e + " (simulations must be given the endpoints and token another way)");
      else
        log_.line("contact file " + opt_.contact_path + " written (mode 0600)");
    }
    std::string list;
    for (const std::string& e : contact.endpoints) list += (list.empty() ? "" : ", ") + e;
    log_.line("listening on " + list + (opt_.curve ? " (CURVE, keys from " + opt_.curve->source + ")" : "") +
              (tap_ ? "; live tap on " + tap_->endpoint() : "") + "; " + std::to_string(size_) +
              " rank(s), pid " + std::to_string(contact.pid));
  }
  return true;
}

void Daemon::reject(const std::string& category, const std::string& text) {
  ++rejected_;
  log_.limited(category, "rejected " + text, Clock::now());
}

void Daemon::read_socket(int limit) {
  // In a group, a peer may be blocked in the tree waiting for this rank: decoding a long
  // backlog of tiles first would stall the whole frame, so a turn's reading is time-boxed.
  const Clock::time_point until = Clock::now() + kBurstTime;
  for (int i = 0; i < limit; ++i) {
    if (!solo_ && limit <= kBurst && i > 0 && Clock::now() > until) return;
    zmq::message_t peer, m;
    // ROUTER puts the routing id before every message, and the message's parts are all there;
    // a signal between the two reads must not make the payload pass for the next routing id.
    const auto receive = [&](zmq::message_t& into) {
      for (;;) {
        try {
          return inbox_->recv(into, zmq::recv_flags::dontwait).has_value();
        } catch (const zmq::error_t& e) {
          if (e.num() == EINTR) continue;
          log_.limited("recv", std::string("warning: receive failed: ") + e.what(), Clock::now());
          return false;
        }
      }
    };
    if (!receive(peer)) return;
    if (peer.more() && !receive(m)) return;
    on_message(peer, m, Clock::now());
  }
}

// Answers go back on the sender's own connection; ROUTER drops one to a peer gone or not
// reading, so answering never blocks the loop.
bool Daemon::answer(const zmq::message_t& peer, proto::AnswerKind kind, std::uint64_t session, Clock::time_point now) {
  if (!answers_.allow({static_cast<const char*>(peer.data()), peer.size()}, kind, now)) return false;
  send_answer(peer, kind, session, 0);
  return true;
}

void Daemon::send_answer(const zmq::message_t& peer, proto::AnswerKind kind, std::uint64_t session,
                         std::uint64_t received) {
  const std::vector<std::uint8_t> bytes = proto::encode_answer(kind, session, received);
  try {
    zmq::message_t id(peer.data(), peer.size());
    if (inbox_->send(id, zmq::send_flags::sndmore | zmq::send_flags::dontwait))
      inbox_->send(zmq::buffer(bytes), zmq::send_flags::dontwait);
  } catch (const zmq::error_t& e) {
    log_.limited("answer", std::string("warning: cannot answer a sender: ") + e.what(), Clock::now());
  }
}

// A message with the token arrived on `peer`: every kProgressEvery-th is answered with the
// count so far, which is how a sender sees a slow or broken link.
Daemon::Peer& Daemon::delivered(const zmq::message_t& peer, std::uint64_t session, Clock::time_point now) {
  if (peers_.size() >= 65536) {  // connections of runs long over: forget the older half
    std::vector<Clock::time_point> seen;
    for (const auto& [id, p] : peers_) seen.push_back(p.seen);
    std::nth_element(seen.begin(), seen.begin() + seen.size() / 2, seen.end());
    const Clock::time_point cut = seen[seen.size() / 2];
    std::erase_if(peers_, [&](const auto& e) { return e.second.seen < cut; });
  }
  Peer& p = peers_[std::string(static_cast<const char*>(peer.data()), peer.size())];
  p.seen = now;
  ++p.delivered;
  if (p.delivered % proto::kProgressEvery == 0) send_answer(peer, proto::AnswerKind::progress, session, p.delivered);
  return p;
}

void Daemon::on_message(const zmq::message_t& peer, const zmq::message_t& m, Clock::time_point now) {
  ++received_;
  received_bytes_ += m.size();
  if (m.more()) {
    // The protocol uses single-part messages; drain the rest so parts do not masquerade as
    // messages of their own.
    reject("multipart", "a multipart message (" + std::to_string(m.size()) + " bytes in its first part)");
    for (bool more = true; more;) {  // ZeroMQ delivers all parts together
      zmq::message_t part;
      if (!inbox_->recv(part, zmq::recv_flags::dontwait)) break;
      more = part.more();
    }
    return;
  }
  const auto* data = static_cast<const std::uint8_t*>(m.data());
  const proto::PeekResult head = proto::peek_header({data, m.size()});
  // Every message with the token counts towards its connection's progress, whatever becomes
  // of it here: the sender measures what is still on the way, not what was taken.
  Peer* from = head.ok && proto::tokens_equal(head.header.token, token_) ? &delivered(peer, head.header.session_id, now)
                                                                          : nullptr;
  if (oversize(m)) return;
  proto::DecodeResult r = proto::decode({data, m.size()}, token_);
  if (const auto* e = std::get_if<proto::DecodeError>(&r)) {
    reject(proto::to_string(e->kind), "message of " + std::to_string(m.size()) + " bytes: " +
                                          proto::to_string(e->kind) + ": " + e->message);
    // The two refusals a simulation can act on (re-read its contact file; run a matching
    // build) are answered; the session id is the sender's own, from its header.
    if (e->kind == proto::DecodeErrorKind::wrong_token)
      answer(peer, proto::AnswerKind::wrong_token, head.header.session_id, now);
    else if (e->kind == proto::DecodeErrorKind::foreign_version)
      answer(peer, proto::AnswerKind::foreign_version, 0, now);
    return;
  }
  // Decoded: the header was sound and carried the token, so the connection was counted.
  const std::uint64_t session = head.header.session_id;
  if (auto* s = std::get_if<proto::SessionBegin>(&r)) return on_session_begin(peer, *from, std::move(*s), now);
  // A connection's first message of an open session is answered `accepted` (the session's
  // begin comes from one simulation rank only): a rank that later hears a refusal then knows
  // its earlier frames got through, to a compositor since restarted on the same port.
  if (!from->greeted && sessions_.count(session))
    from->greeted = answer(peer, proto::AnswerKind::accepted, session, now);
  if (auto* t = std::get_if<proto::Tile>(&r)) return on_tile(std::move(*t), m.size(), now);
  if (auto* o = std::get_if<proto::FrameOverlay>(&r)) return on_overlay(std::move(*o), now);
  if (auto* e = std::get_if<proto::SessionEnd>(&r)) return on_session_end(*e, now);
}

// A tile longer than the largest legal tile of its (known) session is refused from its header,
// after the token check and before decoding copies its payload.
bool Daemon::oversize(const zmq::message_t& m) {
  const proto::PeekResult p = proto::peek_header({static_cast<const std::uint8_t*>(m.data()), m.size()});
  if (!p.ok || p.header.type != proto::MessageType::tile || !proto::tokens_equal(p.header.token, token_)) return false;
  const SessionShape* s = frames_->session(p.header.session_id);
  if (!s) return false;
  const std::uint64_t most = proto::largest_tile_message(s->region_width, s->region_height, s->encoding);
  if (m.size() <= most) return false;
  ++limits_.oversize;
  reject("oversize", "tile message of " + std::to_string(m.size()) + " bytes for session " +
                         std::to_string(p.header.session_id) + ": its largest legal tile (" +
                         std::to_string(s->region_width) + "x" + std::to_string(s->region_height) + " " +
                         proto::to_string(s->encoding) + ") is " + std::to_string(most) + " bytes");
  return true;
}

// Room for `bytes` more of session `session`'s pieces within --max-fragment-mib: while the
// pieces held would exceed it, the oldest frame of the session holding the most is given up
// (written as is at the root; another rank drops its part, the frame then lacks it).
bool Daemon::make_room(std::uint64_t bytes, const std::string& what) {
  const std::uint64_t budget = opt_.max_fragment_bytes;
  if (bytes > budget) {
    ++limits_.memory_refused;
    reject("memory", what + ": its " + kib(bytes) + " alone exceed --max-fragment-mib");
    return false;
  }
  while (frames_->memory_bytes() + bytes > budget) {
    const std::optional<FrameKey> victim = frames_->memory_victim();
    if (!victim) {
      ++limits_.memory_refused;
      reject("memory", what + ": no room within --max-fragment-mib (" + kib(frames_->memory_bytes()) + " held)");
      return false;
    }
    ++limits_.memory_frames;
    log_.limited("memory-frame", "warning: " + to_string(*victim) + " given up early to stay within --max-fragment-mib (" +
                                     kib(frames_->session_bytes(victim->session)) + " held by its session, " +
                                     kib(frames_->memory_bytes()) + " in all)",
                 Clock::now());
    if (root()) reduce(*victim, kMemoryReason);
    else frames_->take(*victim);
  }
  return true;
}

// Room for one more open session: at --max-sessions, the longest idle one is ended when it has
// been idle long enough (a run that died without its SessionEnd), else the begin is refused.
bool Daemon::admit_session(const std::string& which, Clock::time_point now) {
  std::size_t open = 0;
  auto idle = sessions_.end();
  for (auto it = sessions_.begin(); it != sessions_.end(); ++it) {
    if (it->second.ended) continue;
    ++open;
    if (idle == sessions_.end() || it->second.last_seen < idle->second.last_seen) idle = it;
  }
  if (open < opt_.max_sessions) return true;
  if (idle != sessions_.end() && now - idle->second.last_seen >= kIdleReclaim) {
    const std::uint64_t id = idle->first;
    log_.line("session " + std::to_string(id) + " ended: silent for " +
              std::to_string(std::chrono::duration_cast<std::chrono::seconds>(now - idle->second.last_seen).count()) +
              " s and " + std::to_string(open) + " sessions are open (--max-sessions)");
    idle->second.ended = true;
    end_session(id, now);
    return true;
  }
  ++limits_.sessions_refused;
  reject("sessions", which + ": " + std::to_string(open) + " sessions are already open (--max-sessions " +
                         std::to_string(opt_.max_sessions) + ")");
  return false;
}

void Daemon::on_session_begin(const zmq::message_t& peer, Peer& from, proto::SessionBegin&& msg, Clock::time_point now) {
  const std::string which = "session begin " + std::to_string(msg.session_id);
  if (auto it = sessions_.find(msg.session_id); it != sessions_.end()) {
    if (!(*it->second.begin == msg)) reject("session", which + ": that session id is already in use");
    else from.greeted |= answer(peer, proto::AnswerKind::accepted, msg.session_id, now);  // a repeat is harmless
    return;
  }
  if (!admit_session(which, now)) {
    // Only the begin is answered: the other ranks hear of it from rank 0 (the renderer pools
    // refusals), and their tiles wait in the hold, in case a retry finds room before they expire.
    answer(peer, proto::AnswerKind::too_many_sessions, msg.session_id, now);
    return;
  }
  const RendersFolder folder = renders_folder(opt_.output_root, msg.output_folder, msg.simulation_name);
  if (!folder.ok()) {
    reject("session", which + ": " + folder.error);
    return;
  }
  if (root()) {
    std::error_code ec;
    std::filesystem::create_directories(folder.path, ec);
    if (ec) log_.line("warning: " + which + ": cannot create " + folder.path + ": " + ec.message() +
                      " (its frames will fail to write)");
  }
  SessionShape shape;
  shape.sim_ranks = msg.sim_ranks;
  shape.region_width = msg.region_width;
  shape.region_height = msg.region_height;
  shape.encoding = msg.wire_encoding;
  shape.mode = msg.composite_mode;
  shape.scenes = static_cast<std::uint32_t>(msg.scenes.size());
  const double timeout = opt_.frame_timeout_s.value_or(msg.frame_timeout_s);
  shape.frame_timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
  if (root()) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "session %llu begins: simulation \"%s\", %u simulation ranks, %zu scene(s), region %ux%u "
                  "at (%u, %u) of canvas %ux%u, %s tiles (%s), frame timeout %g s, frames to %s",
                  static_cast<unsigned long long>(msg.session_id), msg.simulation_name.c_str(), msg.sim_ranks,
                  msg.scenes.size(), msg.region_width, msg.region_height, msg.region_x, msg.region_y,
                  msg.canvas_width, msg.canvas_height, proto::to_string(msg.wire_encoding),
                  msg.composite_mode == proto::CompositeMode::abuffer ? "merged by depth" : "ordered", timeout,
                  folder.path.c_str());
    log_.line(line);
  }
  SessionRecord rec;
  rec.renders = folder.path;
  rec.last_seen = now;
  const std::uint64_t id = msg.session_id;
  rec.begin = std::make_shared<const proto::SessionBegin>(std::move(msg));
  sessions_.emplace(id, std::move(rec));
  from.greeted |= answer(peer, proto::AnswerKind::accepted, id, now);
  for (const AddOutcome& o : frames_->begin_session(id, shape, now)) on_outcome(o);
}

void Daemon::on_tile(proto::Tile&& tile, std::size_t bytes, Clock::time_point now) {
  // Room is made before decoding, from the header: decoding is what allocates.
  const std::uint64_t need = decoded_bytes(tile);
  if (auto it = sessions_.find(tile.session_id); it != sessions_.end()) {
    it->second.last_seen = now;
    if (!make_room(need, proto::describe(tile) + " of session " + std::to_string(tile.session_id)))
      return;
  } else if (!frames_->has_session(tile.session_id) && !frames_->hold_can_fit(need)) {
    ++limits_.memory_refused;
    reject("hold_full", proto::describe(tile) + " of unknown session " + std::to_string(tile.session_id) +
                            ": larger alone than the hold for pieces of sessions not yet begun");
    return;
  }
  if (proto::is_fragment_encoding(tile.encoding)) {
    DecodedFragments f = decode_fragments(tile);
    if (f.error) {
      reject("tile", f.error.message);
      return;
    }
    tile.pixels.clear();
    tile.pixels.shrink_to_fit();
    on_outcome(frames_->add_fragments(tile, std::move(f.tile), bytes, now));
    return;
  }
  DecodedTile d = to_float_tile(tile);
  if (d.error) {
    reject("tile", d.error.message);
    return;
  }
  tile.pixels.clear();
  tile.pixels.shrink_to_fit();
  on_outcome(frames_->add_tile(tile, std::move(d.tile), bytes, now));
}

void Daemon::on_overlay(proto::FrameOverlay&& msg, Clock::time_point now) {
  if (!root()) {
    reject("overlay", "frame overlay (scene " + std::to_string(msg.scene_index) + ", cycle " +
                          std::to_string(msg.cycle) + ") sent to compositor rank " + std::to_string(rank_) +
                          ": overlays go to rank 0");
    return;
  }
  if (auto it = sessions_.find(msg.session_id); it != sessions_.end()) {
    it->second.last_seen = now;
    if (!make_room(piece_bytes(msg), "frame overlay (cycle " + std::to_string(msg.cycle) + ")"))
      return;
  }
  on_outcome(frames_->add_overlay(std::move(msg), now));
}

void Daemon::on_session_end(const proto::SessionEnd& msg, Clock::time_point now) {
  auto it = sessions_.find(msg.session_id);
  if (it == sessions_.end()) {
    reject("session", "session end for unknown session " + std::to_string(msg.session_id));
    return;
  }
  it->second.ended = true;
  if (root()) {
    log_.line("session " + std::to_string(msg.session_id) + " ended by the simulation: last cycle " +
              std::to_string(msg.last_cycle) + ", " + std::to_string(msg.frames_sent) + " frame(s) sent, " +
              std::to_string(msg.frames_dropped) + " dropped on the simulation side");
    if (!solo_) channel_->send_to_all_but_me(GroupKind::end_session, {msg.session_id, 0, 0});
  }
  end_session(msg.session_id, now);
}

void Daemon::end_session(std::uint64_t id, Clock::time_point now) {
  frames_->end_session(id, now, std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(opt_.end_grace_s)));
}

void Daemon::on_outcome(const AddOutcome& o) {
  if (o.evicted > 0) {
    limits_.memory_refused += o.evicted;
    log_.limited("hold_evict", "the hold for pieces of sessions not yet begun is full: " + std::to_string(o.evicted) +
                                   " of its oldest piece(s) dropped for one of session " +
                                   std::to_string(o.key.session),
                 Clock::now());
  }
  switch (o.verdict) {
    case Verdict::accepted:
      if (!o.message.empty()) log_.limited("overlay-count", "warning: " + o.message, Clock::now());
      if (!root()) {
        if (o.frame_created) channel_->send(0, GroupKind::seen, o.key);
        if (o.run_completed) channel_->send(0, GroupKind::complete, o.key);
      }
      return;
    case Verdict::held:
      return;
    default:
      reject(to_string(o.verdict), std::string(to_string(o.verdict)) + ": " + o.message);
  }
}

void Daemon::on_group(const GroupMessage& m) {
  const Clock::time_point now = Clock::now();
  switch (m.kind) {
    case GroupKind::seen: frames_->note_remote(m.key, static_cast<std::uint32_t>(m.from), false, now); break;
    case GroupKind::complete: frames_->note_remote(m.key, static_cast<std::uint32_t>(m.from), true, now); break;
    case GroupKind::stop_request: stopping_ = true; break;
    case GroupKind::drained: ++drained_; break;
    case GroupKind::reduce: reduce(m.key, ""); break;
    case GroupKind::end_session:
      if (auto it = sessions_.find(m.key.session); it != sessions_.end()) {
        it->second.ended = true;
        end_session(m.key.session, now);
      }
      break;
    case GroupKind::drain:
      read_socket(1 << 20);  // bounded: a sender that never pauses cannot keep us here
      channel_->send(0, GroupKind::drained);
      break;
    case GroupKind::stop: leave_ = true; break;
  }
}

void Daemon::reduce(const FrameKey& key, const std::string& reason) {
  const Clock::time_point t0 = Clock::now();
  if (root() && !solo_) channel_->send_to_all_but_me(GroupKind::reduce, key);
  const SessionShape* shape = frames_->session(key.session);
  // The session's composite mode picks the strategy (compositor/strategies/); a frame of no
  // known session has nothing to composite, and the ordered one handles that.
  StrategyContext context;
  context.comm = solo_ ? MPI_COMM_NULL : comm_;
  context.rank = static_cast<std::uint32_t>(rank_);
  if (shape)
    context.routing = {shape->mode, shape->sim_ranks, static_cast<std::uint32_t>(size_), shape->region_height};
  context.tag = kTreeTag;
  context.encoding = opt_.tree_encoding;
  const Strategy strategy = strategy_for(context.routing.mode);
  AssembledFrame a = frames_->take(key);
  TreeResult r = strategy.composite(a, context);
  if (!r.error.empty()) log_.line("error: tree reduction of " + to_string(key) + ": " + r.error);
  TreePart part = std::move(r.part);
  const std::uint64_t tree_bytes = r.stats.bytes_received;
  if (!root()) return;

  auto sit = sessions_.find(key.session);
  if (sit == sessions_.end()) return;  // cannot happen: frames exist only for known sessions
  const SessionRecord& s = sit->second;
  FrameJob job;
  job.key = key;
  job.session = s.begin;
  const std::string prefix = key.scene < s.begin->scenes.size() ? s.begin->scenes[key.scene].prefix : "";
  job.path = s.renders + "/" + frame_file_name(prefix, key.cycle);
  job.composite = std::move(part.tile);
  job.overlay = std::move(a.overlay);
  job.sim_time = a.sim_time;
  for (std::uint32_t r = 0, i = 0; r < s.begin->sim_ranks; ++r) {
    if (i < part.sim_ranks.size() && part.sim_ranks[i] == r) ++i;
    else job.missing_ranks.push_back(r);
  }
  job.tiles = static_cast<std::uint32_t>(part.sim_ranks.size());
  job.bytes = part.bytes;
  job.tree_bytes = tree_bytes;
  job.composite_ms = ms_between(t0, Clock::now());
  job.reason = reason;
  writer_->submit(std::move(job));  // waits while the writers are behind: bounded memory
}

void Daemon::on_done(FrameDone&& d) {
  const FrameJob& j = d.job;
  auto sit = sessions_.find(j.key.session);
  const std::uint32_t n = j.session ? j.session->sim_ranks : 0;
  const std::string prefix = j.session && j.key.scene < j.session->scenes.size() ? j.session->scenes[j.key.scene].prefix : "";
  char head[160];
  std::snprintf(head, sizeof head, "frame cycle %08llu scene %u (%s): tiles %u/%u, ",
                static_cast<unsigned long long>(j.key.cycle), j.key.scene, prefix.c_str(), j.tiles, n);
  std::string line = head;
  if (j.missing_ranks.empty() && !j.missing_overlay) {
    line += "complete";
  } else {
    line += "INCOMPLETE (" + j.reason + ")";
    if (!j.missing_ranks.empty()) line += ", missing sim ranks " + rank_list(j.missing_ranks);
    if (j.missing_overlay) line += ", missing overlay";
  }
  line += ", received " + kib(j.bytes) + ", tree " + kib(j.tree_bytes) + ", composite " + ms(j.composite_ms) +
          ", encode " + ms(d.encode_ms) + ", write " + ms(d.write_ms);
  if (!d.overlay_error.empty()) log_.limited("overlay", "warning: overlay not drawn: " + d.overlay_error, Clock::now());
  if (d.folder_recreated)
    log_.line("warning: the renders folder of " + j.path + " had been removed; it was created again");
  const bool limited = forced_by_limit(j.reason);
  if (!d.error.empty()) {
    ++failed_;
    if (sit != sessions_.end()) ++sit->second.failed;
    if (limited) log_.limited("limit-frame", line + ": NOT WRITTEN: " + d.error, Clock::now());
    else log_.line(line + ": NOT WRITTEN: " + d.error);
    return;
  }
  const bool incomplete = !j.missing_ranks.empty() || j.missing_overlay;
  ++written_;
  if (incomplete) ++incomplete_;
  if (sit != sessions_.end()) {
    ++sit->second.written;
    if (incomplete) ++sit->second.incomplete;
  }
  // One line per frame only where asked (--verbose) or where something is worth a look: a
  // session's first frame (where its PNGs go), an incomplete or early-written one. The rest is
  // summed into a line every summary_every_s.
  const bool quiet = !opt_.verbose && !incomplete && !limited && sit != sessions_.end() && sit->second.written > 1;
  if (quiet) {
    QuietFrames& q = sit->second.quiet;
    const Clock::time_point now = Clock::now();
    if (q.frames == 0) {
      q.since = now;
      q.first_cycle = j.key.cycle;
    }
    ++q.frames;
    q.first_cycle = std::min(q.first_cycle, j.key.cycle);
    q.last_cycle = std::max(q.last_cycle, j.key.cycle);
    q.composite_ms += j.composite_ms;
    q.encode_ms += d.encode_ms;
    q.write_ms += d.write_ms;
    q.latest = j.path;
    if (std::chrono::duration<double>(now - q.since).count() >= opt_.summary_every_s) log_quiet(j.key.session, sit->second);
  } else if (limited) {
    log_.limited("limit-frame", line + " -> " + j.path, Clock::now());
  } else {
    log_.line(line + " -> " + j.path);
  }
  if (tap_) {
    proto::TapHeader h;
    h.session = j.key.session;
    h.cycle = j.key.cycle;
    h.time = j.sim_time;
    h.scene = j.key.scene;
    h.prefix = prefix;
    h.field = j.session && j.key.scene < j.session->scenes.size() ? j.session->scenes[j.key.scene].field : "";
    h.width = j.session ? j.session->canvas_width : 0;
    h.height = j.session ? j.session->canvas_height : 0;
    h.composite_ms = j.composite_ms;
    h.encode_ms = d.encode_ms;
    h.missing_ranks = j.missing_ranks;
    h.bytes = j.bytes;
    if (!tap_->publish(std::move(h), d.png)) log_.limited("tap", "warning: live tap full, frame not published", Clock::now());
  }
}

void Daemon::log_quiet(std::uint64_t id, SessionRecord& s) {
  QuietFrames& q = s.quiet;
  if (q.frames == 0) return;
  const double n = static_cast<double>(q.frames);
  log_.line("session " + std::to_string(id) + ": " + std::to_string(q.frames) + " more frame(s) written, complete, cycles " +
            std::to_string(q.first_cycle) + "-" + std::to_string(q.last_cycle) + "; mean composite " +
            ms(q.composite_ms / n) + ", encode " + ms(q.encode_ms / n) + ", write " + ms(q.write_ms / n) +
            "; latest -> " + q.latest + " (--verbose: a line per frame)");
  q = QuietFrames{};
}

void Daemon::schedule(Clock::time_point now) {
  for (const FrameKey& k : frames_->ready_frames()) reduce(k, "complete");
  for (const FrameKey& k : frames_->overdue(now)) {
    const SessionShape* s = frames_->session(k.session);
    char why[64];
    std::snprintf(why, sizeof why, "timed out after %.1f s",
                  s ? std::chrono::duration<double>(s->frame_timeout).count() : 0.0);
    reduce(k, why);
  }
  if (frames_->frame_count() > opt_.max_frames_in_flight) {
    std::map<std::uint64_t, std::vector<FrameKey>> by_session;  // each oldest first
    for (const FrameKey& k : frames_->frames()) by_session[k.session].push_back(k);
    for (const auto& [id, keys] : by_session)
      for (std::size_t i = 0; i + opt_.max_frames_in_flight < keys.size(); ++i) {
        ++limits_.frames_forced;
        reduce(keys[i], kInFlightReason + std::to_string(opt_.max_frames_in_flight) + " frames in flight in session " +
                            std::to_string(id));
      }
  }
}

void Daemon::housekeeping(Clock::time_point now) {
  if (now - last_housekeeping_ < std::chrono::seconds(1)) return;
  last_housekeeping_ = now;
  if (std::size_t n = frames_->expire_held(now))
    log_.line("dropped " + std::to_string(n) + " tile(s)/overlay(s) whose session never began");
  if (!root()) {
    // Safety net: a frame the root never asks for (it refused the session, say) must not be
    // held forever. The root reduces overdue frames itself, so this waits well beyond that.
    for (const FrameKey& k : frames_->overdue(now - std::chrono::seconds(30))) {
      frames_->take(k);
      log_.line("warning: dropped " + to_string(k) + ": the root never asked for it");
    }
  }
  for (std::uint64_t id : frames_->retire_ended_sessions(now)) {
    auto it = sessions_.find(id);
    if (it == sessions_.end()) continue;
    if (root()) {
      log_quiet(id, it->second);
      log_.line("session " + std::to_string(id) + " finished: " + std::to_string(it->second.written) +
                " frame(s) written, " + std::to_string(it->second.incomplete) + " incomplete, " +
                std::to_string(it->second.failed) + " failed");
    }
    sessions_.erase(it);
  }
}

void Daemon::turn() {
  zmq::pollitem_t item{inbox_->handle(), 0, ZMQ_POLLIN, 0};
  try {
    zmq::poll(&item, 1, solo_ ? kPollSolo : kPollGroup);
  } catch (const zmq::error_t& e) {
    if (e.num() != EINTR) throw;
  }
  read_socket(kBurst);
  if (!solo_) {
    while (auto m = channel_->poll()) {
      on_group(*m);
      if (leave_) return;
    }
    channel_->progress();
  }
  const Clock::time_point now = Clock::now();
  if (stop_.load() && !stop_requested_) {
    stop_requested_ = true;
    if (!root()) channel_->send(0, GroupKind::stop_request);
    else if (opt_.stop_drain_s <= 0) stopping_ = true;
    else drain_until_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt_.stop_drain_s));
  }
  if (root() && stop_requested_ && !stopping_ && opt_.stop_drain_s > 0 && (drained() || now >= drain_until_)) {
    if (!drained()) {
      char line[128];
      std::snprintf(line, sizeof line, "warning: stopping with frames still owed: waited %.1f s for every session to end",
                    opt_.stop_drain_s);
      log_.line(line);
    }
    stopping_ = true;
  }
  if (root()) {
    schedule(now);
    for (FrameDone& d : writer_->drain()) on_done(std::move(d));
  }
  housekeeping(now);
}

void Daemon::shutdown() {
  log_.line("stopping: writing the frames in flight");
  read_socket(1 << 20);
  if (!solo_) {
    // Let every rank read what already waits on its socket and report it, then reduce all.
    channel_->send_to_all_but_me(GroupKind::drain);
    const Clock::time_point until = Clock::now() + kDrainWait;
    while (drained_ < size_ - 1 && Clock::now() < until) {
      if (auto m = channel_->poll()) on_group(*m);
      else std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (drained_ < size_ - 1) log_.line("warning: not every rank answered the drain; writing what arrived");
  }
  schedule(Clock::now());  // complete frames first, in order
  for (const FrameKey& k : frames_->frames()) reduce(k, "shutdown");
  if (!solo_) {
    channel_->send_to_all_but_me(GroupKind::stop);
    channel_->flush();
  }
  writer_->finish();
  for (FrameDone& d : writer_->drain()) on_done(std::move(d));
  for (auto& [id, rec] : sessions_) log_quiet(id, rec);
  log_.line(stopped_line());
}

// Every session has ended and no frame waits for a tile: nothing more is owed to anyone.
bool Daemon::drained() const {
  return frames_->frame_count() == 0 &&
         std::all_of(sessions_.begin(), sessions_.end(), [](const auto& s) { return s.second.ended; });
}

std::string Daemon::stopped_line() const {
  std::string line = "stopped: ";
  if (root())
    line += std::to_string(written_) + " frame(s) written (" + std::to_string(incomplete_) + " incomplete, " +
            std::to_string(failed_) + " failed), ";
  return line + std::to_string(received_) + " message(s) received (" + kib(received_bytes_) + "), " +
         std::to_string(rejected_) + " rejected" +
         (gate_ ? ", " + std::to_string(gate_->refused()) + " connection(s) refused by CURVE" : "") + "; " +
         limits_.summary();
}

int Daemon::run() {
  if (!start()) return 1;
  while (!leave_) {
    turn();
    if (root() && stopping_) {
      shutdown();
      break;
    }
  }
  if (!solo_) channel_->flush();
  if (!root()) log_.line(stopped_line());  // the root's went out with its shutdown
  return 0;
}

}  // namespace

std::uint64_t default_fragment_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  const std::uint64_t mib = std::uint64_t{1} << 20;
  if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;
  const std::uint64_t eighth = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 8;
  return std::clamp(eighth / mib * mib, 256 * mib, std::uint64_t{4} << 30);
}

std::string check_options(const CompositorOptions& o) {
  const RankEndpoint base = endpoint_for_rank(o.listen, 0);
  if (!base.ok()) return "--listen: " + base.error;
  if (!o.insecure && !o.curve && !is_loopback(o.listen))
    return "--listen " + o.listen +
           " is not a loopback address and no --curve-secret is given: messages would travel "
           "unencrypted and anyone on the network who learns the token could send them; give "
           "--curve-secret FILE (keys from --keygen DIR) or, on a network you trust, --insecure";
  if (!o.tap.empty() && !o.insecure && !is_loopback(o.tap))
    return "--tap " + o.tap +
           " is not a loopback address; the live tap is not encrypted (CURVE covers the listening "
           "sockets only), so it is published only locally unless given --insecure";
  if (o.frame_timeout_s && !(*o.frame_timeout_s > 0 && *o.frame_timeout_s <= proto::kMaxFrameTimeout))
    return "--frame-timeout must be within (0, " + std::to_string(static_cast<int>(proto::kMaxFrameTimeout)) + "] seconds";
  if (o.max_frames_in_flight == 0) return "--max-frames must be at least 1";
  if (o.max_sessions == 0) return "--max-sessions must be at least 1";
  if (o.max_fragment_bytes < (std::uint64_t{1} << 20)) return "--max-fragment-mib must be at least 1";
  if (o.receive_queue < 1) return "--queue must be at least 1";
  if (o.writer_threads < 1) return "--writers must be at least 1";
  if (o.png_threads < 1) return "--png-threads must be at least 1";
  if (o.writer_queue == 0) return "--writer-queue must be at least 1";
  return {};
}

int run_compositor(const CompositorOptions& options, MPI_Comm comm, zmq::context_t& context,
                   const std::atomic<bool>& stop) {
  Daemon d(options, comm, context, stop);
  return d.run();
}

}  // namespace helio
