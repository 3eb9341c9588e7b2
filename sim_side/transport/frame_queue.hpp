#pragma once
// The bounded hand-off between the time step and the background render/send thread. It
// always admits `capacity` jobs, and more while the jobs waiting hold at most `max_bytes`
// (their field data: a small run can wait out a slow spell, a large one keeps to the few
// jobs). The renderer asks has_room() of every rank together before it captures a frame, so
// a frame is queued everywhere or nowhere (renderer.cpp); should a push find the queue
// full all the same, the oldest waiting job is dropped (and counted): the simulation never
// waits for the renderer.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>

namespace helio {

template <class Job>
class FrameQueue {
 public:
  // max_bytes 0: no budget, `capacity` jobs at most.
  explicit FrameQueue(std::size_t capacity, std::uint64_t max_bytes = 0)
      : capacity_(capacity == 0 ? 1 : capacity), max_bytes_(max_bytes) {}

  // Whether `jobs` more jobs of `bytes` in all would be admitted without dropping any.
  bool has_room(std::size_t jobs, std::uint64_t bytes) const {
    std::lock_guard lock(mutex_);
    return queue_.size() + jobs <= capacity_ || within_budget(bytes);
  }

  // Never blocks. Returns false when an older job had to be dropped to make room.
  bool push(Job job, std::uint64_t bytes = 0) {
    std::lock_guard lock(mutex_);
    bool dropped = false;
    while (!queue_.empty() && queue_.size() >= capacity_ && !within_budget(bytes)) {
      bytes_ -= queue_.front().second;
      queue_.pop_front();
      ++dropped_;
      dropped = true;
    }
    bytes_ += bytes;
    queue_.emplace_back(std::move(job), bytes);
    ready_.notify_one();
    return !dropped;
  }

  // Blocks until a job is there or close() was called and the queue has drained.
  std::optional<Job> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || closed_; });
    if (queue_.empty()) return std::nullopt;
    Job job = std::move(queue_.front().first);
    bytes_ -= queue_.front().second;
    queue_.pop_front();
    ++busy_;
    return job;
  }

  // The worker reports a popped job finished; wait_idle() waits for that.
  void done() {
    std::lock_guard lock(mutex_);
    --busy_;
    idle_.notify_all();
  }

  // Waits until every pushed job has been popped and finished.
  void wait_idle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
  }

  // Jobs waiting or being worked on.
  std::size_t pending() const {
    std::lock_guard lock(mutex_);
    return queue_.size() + busy_;
  }

  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_all();
  }

  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  bool within_budget(std::uint64_t more) const { return max_bytes_ > 0 && bytes_ + more <= max_bytes_; }

  const std::size_t capacity_;
  const std::uint64_t max_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable ready_, idle_;
  std::deque<std::pair<Job, std::uint64_t>> queue_;  // with the bytes each holds
  std::uint64_t bytes_ = 0;
  std::size_t busy_ = 0;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace helio
