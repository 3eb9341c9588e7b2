#include "compositor/writer_pool.hpp"

#include <algorithm>

namespace helio {

WriterPool::WriterPool(int workers, std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {
  workers = std::max(workers, 1);
  threads_.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) threads_.emplace_back([this, w] { work(w); });
}

WriterPool::~WriterPool() { shutdown(); }

bool WriterPool::submit(Job job) {
  std::unique_lock lock(mutex_);
  has_room_.wait(lock, [&] { return closing_ || queue_.size() < capacity_; });
  if (closing_) return false;
  queue_.push_back(std::move(job));
  has_job_.notify_one();
  return true;
}

bool WriterPool::try_submit(Job job) {
  std::lock_guard lock(mutex_);
  if (closing_ || queue_.size() >= capacity_) return false;
  queue_.push_back(std::move(job));
  has_job_.notify_one();
  return true;
}

void WriterPool::shutdown() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  has_job_.notify_all();
  has_room_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

std::size_t WriterPool::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

std::size_t WriterPool::in_progress() const {
  std::lock_guard lock(mutex_);
  return queue_.size() + running_;
}

std::size_t WriterPool::failed_jobs() const {
  std::lock_guard lock(mutex_);
  return failed_;
}

void WriterPool::work(int worker) {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      // Closing does not end a worker while jobs remain: shutdown drains the queue.
      has_job_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      ++running_;
    }
    has_room_.notify_one();
    bool threw = false;
    try {
      job(worker);
    } catch (...) {
      threw = true;
    }
    std::lock_guard lock(mutex_);
    --running_;
    if (threw) ++failed_;
  }
}

}  // namespace helio
