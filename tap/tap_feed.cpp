#include "tap/tap_feed.hpp"

#include "tap/tap_feed_json.hpp"

namespace helio {

const char* tap_link_name(TapLink link) {
  switch (link) {
    case TapLink::waiting: return "waiting";
    case TapLink::connected: return "connected";
    case TapLink::disconnected: return "disconnected";
  }
  return "?";
}

TapFeed::TapFeed(FeedSettings settings) : settings_(std::move(settings)), history_(settings_.limits) {}

void TapFeed::add_frame(const std::string& topic, proto::TapHeader header, std::vector<std::uint8_t> png, std::int64_t now_ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  TimingPoint p;
  if (settings_.count_lost && header.seq > 0) {
    // A smaller number than the last one: a new compositor numbering from 1 again.
    if (last_seq_ > 0 && header.seq > last_seq_ + 1) p.lost = header.seq - last_seq_ - 1;
    last_seq_ = header.seq;
  }
  const FrameHistory::FramePtr f = history_.add(topic, std::move(header), std::move(png), now_ms);
  p.frame_id = f->id;
  p.received_ms = now_ms;
  p.prefix = topic;
  p.cycle = f->header.cycle;
  p.composite_ms = f->header.composite_ms;
  p.encode_ms = f->header.encode_ms;
  p.missing_ranks = static_cast<std::uint32_t>(f->header.missing_ranks.size());
  points_.push_back(p);
  while (points_.size() > settings_.timing_points) points_.pop_front();

  ++status_.frames;
  status_.lost += p.lost;
  if (p.missing_ranks > 0) ++status_.incomplete;
  status_.last_frame_ms = now_ms;
  status_.quiet = false;
  if (status_.link == TapLink::waiting) {  // a frame proves the link, even before the monitor says so
    status_.link = TapLink::connected;
    status_.link_since_ms = now_ms;
  }

  std::string kept;
  for (std::uint64_t id : history_.ids(topic)) kept += (kept.empty() ? "" : ", ") + std::to_string(id);
  push_event("frame", "{\"frame\": " + frame_json(*f, topic, settings_.instance) + ", \"point\": " + timing_json(p) +
                          ", \"kept\": [" + kept + "], \"kept_bytes\": " + std::to_string(history_.bytes()) +
                          ", \"status\": " + status_json(status_, now_ms) + "}");
}

void TapFeed::set_link(TapLink link, std::int64_t now_ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (link == status_.link) return;
  status_.link = link;
  status_.link_since_ms = now_ms;
  status_.quiet = false;
  if (link == TapLink::disconnected) last_seq_ = 0;  // whoever comes back numbers anew
  push_event("status", status_json(status_, now_ms));
}

void TapFeed::tick(std::int64_t now_ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.link != TapLink::connected || status_.quiet) return;
  const std::int64_t since = status_.last_frame_ms > status_.link_since_ms ? status_.last_frame_ms : status_.link_since_ms;
  if (static_cast<double>(now_ms - since) < settings_.quiet_after_s * 1000.0) return;
  status_.quiet = true;
  push_event("status", status_json(status_, now_ms));
}

void TapFeed::push_event(const char* name, std::string data) {
  events_.push_back({next_event_++, name, std::move(data)});
  while (events_.size() > settings_.event_backlog) events_.pop_front();
  changed_.notify_all();
}

std::string TapFeed::state_json(std::int64_t now_ms, std::uint64_t* last_event) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (last_event) *last_event = next_event_ - 1;
  return helio::state_json(settings_, status_, history_.scenes(), history_.bytes(),
                           std::vector<TimingPoint>(points_.begin(), points_.end()), now_ms);
}

FeedWait TapFeed::wait_events(std::uint64_t after, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return next_event_ - 1 != after; });
  FeedWait w;
  w.last_id = next_event_ - 1;
  if (after > w.last_id || (after < w.last_id && (events_.empty() || events_.front().id > after + 1))) {
    w.resync = true;  // fell behind the backlog, or an id this feed never gave out
    return w;
  }
  for (const FeedEvent& e : events_)
    if (e.id > after) w.events.push_back(e);
  return w;
}

FrameHistory::FramePtr TapFeed::frame(std::uint64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_.find(id);
}

FrameHistory::FramePtr TapFeed::latest_frame(const std::string& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_.latest(prefix);
}

FeedStatus TapFeed::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

}  // namespace helio
