#pragma once
// Says so when a phase outlasts `after` (the kernels' first build, finish() draining the
// queue): one line then, a status line every `every` while it goes on, and how long it took
// once it ends, if it said anything. A phase that ends in time prints nothing. The lines
// come from a thread of the notice's own, so the phase runs untouched.
#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>

namespace helio {

class ProgressNotice {
 public:
  using Say = std::function<void(const std::string&)>;
  // `what` names the phase; `why` (optional) is added to its announcement only; `status`
  // (optional) gives the status lines' text.
  ProgressNotice(Say say, std::string what, std::string why, std::function<std::string()> status,
                 std::chrono::milliseconds after, std::chrono::milliseconds every);
  ~ProgressNotice();  // ends the phase: "<what>: done in X s" when it had been announced
  ProgressNotice(const ProgressNotice&) = delete;
  ProgressNotice& operator=(const ProgressNotice&) = delete;

 private:
  Say say_;
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<bool> announced_{false};
  std::jthread watcher_;  // last: joined before the members it reads go
};

}  // namespace helio
