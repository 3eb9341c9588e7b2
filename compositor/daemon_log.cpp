#include "compositor/daemon_log.hpp"

namespace helio {

void DaemonLog::line(const std::string& text) {
  if (!stream_) return;
  // One fputs per line so lines of different ranks sharing a terminal do not interleave.
  const std::string full = "helio-compositor[" + std::to_string(rank_) + "]: " + text + "\n";
  std::fputs(full.c_str(), stream_);
  std::fflush(stream_);
}

bool DaemonLog::limited(const std::string& category, const std::string& text, Clock::time_point now) {
  Budget& b = budgets_[category];
  if (b.used < burst_) {
    ++b.used;
    b.last = now;
    line(text);
    return true;
  }
  if (now - b.last >= every_) {
    b.last = now;
    line(text + " (" + std::to_string(b.suppressed) + " similar lines suppressed)");
    b.suppressed = 0;
    return true;
  }
  ++b.suppressed;
  return false;
}

}  // namespace helio
