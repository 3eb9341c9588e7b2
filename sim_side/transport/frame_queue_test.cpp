#include "sim_side/transport/frame_queue.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace helio {
namespace {

TEST(FrameQueue, DropsTheOldestWhenFullAndCountsIt) {
  FrameQueue<int> q(2);
  EXPECT_TRUE(q.push(1));
  EXPECT_TRUE(q.push(2));
  EXPECT_FALSE(q.push(3));  // 1 goes
  EXPECT_EQ(q.dropped(), 1u);
  EXPECT_EQ(*q.pop(), 2);
  q.done();
  EXPECT_EQ(*q.pop(), 3);
  q.done();
  q.close();
  EXPECT_FALSE(q.pop().has_value());
}

TEST(FrameQueue, CloseDrainsWhatIsQueuedAndWaitIdleWaitsForTheWorker) {
  FrameQueue<int> q(4);
  std::vector<int> seen;
  std::thread worker([&] {
    while (auto j = q.pop()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      seen.push_back(*j);
      q.done();
    }
  });
  for (int i = 0; i < 3; ++i) q.push(i);
  q.wait_idle();
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2}));
  q.close();
  worker.join();
}

TEST(FrameQueue, PushNeverBlocksEvenWithoutAConsumer) {
  FrameQueue<int> q(1);
  for (int i = 0; i < 1000; ++i) q.push(i);
  EXPECT_EQ(q.dropped(), 999u);
}

}  // namespace
}  // namespace helio
