#pragma once
// When each frame's PNG appears on disk: an inotify watch on the renders folder. The
// compositor writes a frame under a temporary name and renames it into place, so a file's
// IN_MOVED_TO (or IN_CLOSE_WRITE) event is the moment a reader can open the whole frame.
#include <chrono>
#include <map>
#include <optional>
#include <string>

namespace helio::loadgen {

class PngWatch {
 public:
  using Clock = std::chrono::steady_clock;
  explicit PngWatch(const std::string& folder);  // the folder must exist
  ~PngWatch();
  PngWatch(const PngWatch&) = delete;
  PngWatch& operator=(const PngWatch&) = delete;

  bool ok() const { return wd_ >= 0; }
  // The time `name` appeared (waits up to `limit`); nullopt when it did not.
  std::optional<Clock::time_point> wait_for(const std::string& name, Clock::duration limit);

 private:
  void read_events(int timeout_ms);
  int fd_ = -1, wd_ = -1;
  std::map<std::string, Clock::time_point> seen_;
};

}  // namespace helio::loadgen
