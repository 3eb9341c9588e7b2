#pragma once
// What helio-tap's web server shows, shared between the thread that reads the compositor's
// tap and the server's threads: the kept frames (frame_history.hpp), a bounded series of
// per-frame timings, the link state, and a numbered backlog of page events that event
// streams wait on. Every member function locks; none blocks longer than its wait.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "tap/frame_history.hpp"
#include "proto/tap_header.hpp"

namespace helio {

// waiting: never connected yet; disconnected: the compositor went away (the tap reconnects
// by itself when it comes back).
enum class TapLink { waiting, connected, disconnected };
const char* tap_link_name(TapLink link);

// One point of the page's time-series plot per frame received.
struct TimingPoint {
  std::uint64_t frame_id = 0;
  std::int64_t received_ms = 0;
  std::string prefix;
  std::uint64_t cycle = 0;
  double composite_ms = 0, encode_ms = 0;
  std::uint32_t missing_ranks = 0;  // simulation ranks whose tiles the frame lacks
  std::uint64_t lost = 0;           // frames lost just before this one (a gap in proto::TapHeader::seq)
};

struct FeedStatus {
  TapLink link = TapLink::waiting;
  std::int64_t link_since_ms = 0;
  bool quiet = false;              // connected, but no frame for FeedSettings::quiet_after_s
  std::int64_t last_frame_ms = 0;  // 0: none yet
  std::uint64_t frames = 0, lost = 0, incomplete = 0;
};

struct FeedSettings {
  HistoryLimits limits;
  std::string endpoint;  // the compositor's tap, named on the page
  std::string instance;  // part of frame URLs, so a browser never shows an earlier tap's frame
  double quiet_after_s = 30.0;
  bool count_lost = true;  // false when only some scenes are subscribed: gaps are the others
  std::size_t timing_points = 600;
  std::size_t event_backlog = 256;
};

struct FeedEvent {
  std::uint64_t id = 0;
  std::string name, data;  // data: one JSON object
};

struct FeedWait {
  std::vector<FeedEvent> events;
  bool resync = false;        // events after `after` are gone from the backlog: send a state
  std::uint64_t last_id = 0;  // pass as `after` next time
};

class TapFeed {
 public:
  explicit TapFeed(FeedSettings settings);

  // From the thread reading the tap.
  void add_frame(const std::string& topic, proto::TapHeader header, std::vector<std::uint8_t> png, std::int64_t now_ms);
  void set_link(TapLink link, std::int64_t now_ms);
  void tick(std::int64_t now_ms);  // notices a quiet compositor

  // From the web server's threads.
  // All a fresh page needs; `last_event`: the last event it already includes (a stream
  // continues after that one, so nothing arrives twice).
  std::string state_json(std::int64_t now_ms, std::uint64_t* last_event = nullptr) const;
  FeedWait wait_events(std::uint64_t after, std::chrono::milliseconds timeout) const;
  FrameHistory::FramePtr frame(std::uint64_t id) const;
  FrameHistory::FramePtr latest_frame(const std::string& prefix) const;  // null when none kept
  FeedStatus status() const;
  const FeedSettings& settings() const { return settings_; }

 private:
  void push_event(const char* name, std::string data);  // holds mutex_

  const FeedSettings settings_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  FrameHistory history_;
  std::deque<TimingPoint> points_;
  std::deque<FeedEvent> events_;
  std::uint64_t next_event_ = 1;
  FeedStatus status_;
  std::uint64_t last_seq_ = 0;
};

}  // namespace helio
