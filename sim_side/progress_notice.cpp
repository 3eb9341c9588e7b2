#include "sim_side/progress_notice.hpp"

#include <condition_variable>
#include <cstdio>
#include <mutex>

namespace helio {
namespace {

std::string seconds_since(std::chrono::steady_clock::time_point t0) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return buf;
}

}  // namespace

ProgressNotice::ProgressNotice(Say say, std::string what, std::string why, std::function<std::string()> status,
                               std::chrono::milliseconds after, std::chrono::milliseconds every)
    : say_(std::move(say)), what_(std::move(what)), start_(std::chrono::steady_clock::now()) {
  watcher_ = std::jthread([this, why = std::move(why), status = std::move(status), after, every](std::stop_token stop) {
    std::mutex m;
    std::condition_variable_any cv;
    std::unique_lock lock(m);
    // Woken early only by the stop request (the phase ended).
    if (cv.wait_for(lock, stop, after, [] { return false; }), stop.stop_requested()) return;
    announced_ = true;
    say_(what_ + " (" + seconds_since(start_) + " so far" + (why.empty() ? "" : "; " + why) + ")" +
         (status ? ": " + status() : std::string()));
    while (cv.wait_for(lock, stop, every, [] { return false; }), !stop.stop_requested())
      say_(what_ + ", " + seconds_since(start_) + (status ? ": " + status() : std::string()));
  });
}

ProgressNotice::~ProgressNotice() {
  watcher_.request_stop();
  watcher_.join();
  if (announced_) say_(what_ + ": done in " + seconds_since(start_));
}

}  // namespace helio
