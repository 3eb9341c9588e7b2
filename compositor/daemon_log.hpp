#pragma once
// The daemon's log: one line per event on stderr (or a given stream), prefixed with the rank,
// and a rate limit per category so a flood of bad messages cannot flood the log.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>

namespace helio {

class DaemonLog {
 public:
  using Clock = std::chrono::steady_clock;

  DaemonLog(std::FILE* stream, int rank) : stream_(stream), rank_(rank) {}

  void line(const std::string& text);

  // At most `burst` lines per category, then one per `every` that also says how many were
  // suppressed meanwhile. Returns whether the line was written.
  bool limited(const std::string& category, const std::string& text, Clock::time_point now);

  void set_limit(int burst, Clock::duration every) {
    burst_ = burst;
    every_ = every;
  }

 private:
  struct Budget {
    int used = 0;
    Clock::time_point last{};
    std::uint64_t suppressed = 0;
  };
  std::FILE* stream_;
  int rank_;
  int burst_ = 10;
  Clock::duration every_ = std::chrono::seconds(10);
  std::map<std::string, Budget> budgets_;
};

}  // namespace helio
