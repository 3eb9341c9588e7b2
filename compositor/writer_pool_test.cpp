#include "compositor/writer_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <set>
#include <stdexcept>

namespace helio {
namespace {

using namespace std::chrono_literals;

// A gate the jobs wait on, so the test decides when workers may proceed.
struct Gate {
  std::mutex m;
  std::condition_variable cv;
  bool open = false;
  void wait() {
    std::unique_lock l(m);
    cv.wait(l, [&] { return open; });
  }
  void release() {
    { std::lock_guard l(m); open = true; }
    cv.notify_all();
  }
};

// With both workers blocked and the queue full, try_submit refuses and submit waits until a
// worker frees a slot: the queue never holds more than its capacity.
TEST(WriterPool, QueueIsBounded) {
  Gate gate;
  std::atomic<int> started{0}, done{0};
  WriterPool pool(2, 3);
  auto job = [&](int) { ++started; gate.wait(); ++done; };
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(pool.submit(job));
  while (started < 2) std::this_thread::sleep_for(1ms);  // both workers now hold a job
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(pool.try_submit(job));
  EXPECT_EQ(pool.queued(), 3u);
  EXPECT_FALSE(pool.try_submit(job)) << "a fourth queued job exceeds the capacity";

  auto blocked = std::async(std::launch::async, [&] { return pool.submit(job); });
  EXPECT_EQ(blocked.wait_for(100ms), std::future_status::timeout) << "submit must wait while full";
  gate.release();
  EXPECT_EQ(blocked.wait_for(10s), std::future_status::ready);
  EXPECT_TRUE(blocked.get());
  pool.shutdown();
  EXPECT_EQ(done, 6);
}

// shutdown() runs every job still queued before it returns, and refuses new ones afterwards.
TEST(WriterPool, ShutdownDrainsQueuedJobs) {
  std::atomic<int> done{0};
  WriterPool pool(2, 64);
  for (int i = 0; i < 40; ++i)
    ASSERT_TRUE(pool.submit([&](int) { std::this_thread::sleep_for(1ms); ++done; }));
  pool.shutdown();
  EXPECT_EQ(done, 40);
  EXPECT_EQ(pool.in_progress(), 0u);
  EXPECT_FALSE(pool.submit([&](int) { ++done; }));
  EXPECT_FALSE(pool.try_submit([&](int) { ++done; }));
  EXPECT_EQ(done, 40);
}

TEST(WriterPool, DestructorDrainsToo) {
  std::atomic<int> done{0};
  {
    WriterPool pool(1, 16);
    for (int i = 0; i < 10; ++i) pool.submit([&](int) { std::this_thread::sleep_for(1ms); ++done; });
  }
  EXPECT_EQ(done, 10);
}

// Worker indices are in range and distinct workers really run in parallel (two jobs that
// each wait for the other to start can only both finish on two threads).
TEST(WriterPool, WorkersRunConcurrentlyWithDistinctIndices) {
  std::mutex m;
  std::set<int> seen;
  std::atomic<int> arrived{0};
  WriterPool pool(2, 4);
  for (int i = 0; i < 2; ++i)
    pool.submit([&](int w) {
      { std::lock_guard l(m); seen.insert(w); }
      ++arrived;
      const auto deadline = std::chrono::steady_clock::now() + 10s;
      while (arrived < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
    });
  pool.shutdown();
  EXPECT_EQ(arrived, 2);
  EXPECT_EQ(seen, (std::set<int>{0, 1}));
}

TEST(WriterPool, ThrowingJobIsCountedAndTheWorkerSurvives) {
  std::atomic<int> done{0};
  WriterPool pool(1, 4);
  pool.submit([](int) { throw std::runtime_error("disk full"); });
  pool.submit([&](int) { ++done; });
  pool.shutdown();
  EXPECT_EQ(done, 1);
  EXPECT_EQ(pool.failed_jobs(), 1u);
}

}  // namespace
}  // namespace helio
