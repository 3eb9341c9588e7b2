#pragma once
// A small fixed pool of worker threads with a bounded job queue: the root hands finished
// frames to it so that PNG encoding and file writes overlap with receiving the next frames.
// The bound keeps memory to a known number of queued frames; a full queue pushes back on the
// producer (submit waits, try_submit refuses) instead of growing.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace helio {

class WriterPool {
 public:
  // A job gets the index of the worker running it (0 .. workers-1), so callers can keep
  // per-worker state that is not thread-safe (a Font, say) without locks.
  using Job = std::function<void(int worker)>;

  // workers >= 1, capacity >= 1 (queued jobs, not counting those being run).
  WriterPool(int workers, std::size_t capacity);
  // Runs every job still queued, then joins the workers (see shutdown()).
  ~WriterPool();
  WriterPool(const WriterPool&) = delete;
  WriterPool& operator=(const WriterPool&) = delete;

  // Waits while the queue is full. Returns false (the job is dropped) after shutdown().
  bool submit(Job job);
  // Never waits: false when the queue is full or after shutdown().
  bool try_submit(Job job);

  // Stops accepting jobs, lets the workers finish every queued job, and joins them.
  // Idempotent. An exception escaping a job is caught and counted, never kills a worker.
  void shutdown();

  int workers() const { return static_cast<int>(threads_.size()); }
  std::size_t capacity() const { return capacity_; }
  std::size_t queued() const;      // waiting, not yet started
  std::size_t in_progress() const; // queued + running
  std::size_t failed_jobs() const; // jobs that threw

 private:
  void work(int worker);

  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable has_job_, has_room_;
  std::deque<Job> queue_;
  std::size_t running_ = 0, failed_ = 0;
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace helio
