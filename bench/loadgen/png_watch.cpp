#include "bench/loadgen/png_watch.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

namespace helio::loadgen {

PngWatch::PngWatch(const std::string& folder) {
  fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ >= 0) wd_ = ::inotify_add_watch(fd_, folder.c_str(), IN_MOVED_TO | IN_CLOSE_WRITE);
}

PngWatch::~PngWatch() {
  if (fd_ >= 0) ::close(fd_);
}

void PngWatch::read_events(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return;
  const Clock::time_point now = Clock::now();
  alignas(inotify_event) char buf[16384];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n <= 0) return;
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
      if (e->len > 0) seen_.emplace(std::string(e->name, ::strnlen(e->name, e->len)), now);
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
}

std::optional<PngWatch::Clock::time_point> PngWatch::wait_for(const std::string& name, Clock::duration limit) {
  if (!ok()) return std::nullopt;
  const Clock::time_point until = Clock::now() + limit;
  for (;;) {
    if (auto it = seen_.find(name); it != seen_.end()) return it->second;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (left <= 0) return std::nullopt;
    read_events(static_cast<int>(std::min<long long>(left, 100)));
  }
}

}  // namespace helio::loadgen
