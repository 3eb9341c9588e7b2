#include "compositor/answer_limiter.hpp"

namespace helio {

bool AnswerLimiter::allow(std::string_view peer, proto::AnswerKind kind, Clock::time_point now) {
  const auto second = std::chrono::seconds(1);
  if (now - window_ >= second) {
    window_ = now;
    in_window_ = 0;
  }
  if (in_window_ >= per_second_) return false;
  auto key = std::make_pair(std::string(peer), kind);
  if (auto it = last_.find(key); it != last_.end() && now - it->second < second) return false;
  if (last_.size() >= max_peers_) {
    // Entries older than a second hold nothing back; forget them, or all if none is.
    std::erase_if(last_, [&](const auto& e) { return now - e.second >= second; });
    if (last_.size() >= max_peers_) last_.clear();
  }
  last_[std::move(key)] = now;
  ++in_window_;
  return true;
}

}  // namespace helio
