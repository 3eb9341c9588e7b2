#pragma once
// Which of the compositor's answers (proto/answer.hpp) go out. A connection is answered at
// most once per second for each kind of answer, and a rank sends at most `per_second` answers
// in all: a flood of bad messages, or of new connections sending them, never turns into a
// flood of answers. What is not answered now is answered by the sender's next message.
#include <chrono>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "proto/answer.hpp"

namespace helio {

class AnswerLimiter {
 public:
  using Clock = std::chrono::steady_clock;

  explicit AnswerLimiter(std::size_t per_second = 100, std::size_t max_peers = 4096)
      : per_second_(per_second), max_peers_(max_peers) {}

  // True when an answer of `kind` to the connection `peer` (its ZeroMQ routing id) may go now;
  // it is then counted as sent.
  bool allow(std::string_view peer, proto::AnswerKind kind, Clock::time_point now);

  std::size_t peers() const { return last_.size(); }

 private:
  std::size_t per_second_, max_peers_;
  Clock::time_point window_{};  // start of the current second
  std::size_t in_window_ = 0;
  std::map<std::pair<std::string, proto::AnswerKind>, Clock::time_point> last_;
};

}  // namespace helio
