#pragma once
// The bounded hand-off between the time step and the background render/send thread. When it
// is full the oldest waiting job is dropped (and counted): the simulation never waits for the
// renderer, and what is shown is as fresh as possible.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

namespace helio {

template <class Job>
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  // Never blocks. Returns false when an older job had to be dropped to make room.
  bool push(Job job) {
    std::lock_guard lock(mutex_);
    bool dropped = false;
    if (queue_.size() >= capacity_) {
      queue_.pop_front();
      ++dropped_;
      dropped = true;
    }
    queue_.push_back(std::move(job));
    ready_.notify_one();
    return !dropped;
  }

  // Blocks until a job is there or close() was called and the queue has drained.
  std::optional<Job> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || closed_; });
    if (queue_.empty()) return std::nullopt;
    Job job = std::move(queue_.front());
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
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_, idle_;
  std::deque<Job> queue_;
  std::size_t busy_ = 0;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace helio
