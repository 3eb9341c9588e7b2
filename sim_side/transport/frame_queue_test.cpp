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

// Beyond its capacity in jobs it admits more while their bytes stay within the budget; it
// answers has_room() by the same rule, so the renderer can ask every rank before capturing.
TEST(FrameQueue, AdmitsMoreWithinItsByteBudget) {
  FrameQueue<int> q(1, 100);
  EXPECT_TRUE(q.has_room(1, 1000));  // the one job is always admitted
  EXPECT_TRUE(q.push(1, 60));
  EXPECT_TRUE(q.has_room(1, 40));
  EXPECT_FALSE(q.has_room(1, 41));
  EXPECT_TRUE(q.push(2, 40));       // 100 bytes: within
  EXPECT_FALSE(q.has_room(1, 1));
  EXPECT_FALSE(q.push(3, 30));      // 130 > 100: job 1 goes (60), 70 left
  EXPECT_EQ(q.dropped(), 1u);
  EXPECT_EQ(*q.pop(), 2);
  q.done();
  EXPECT_TRUE(q.has_room(2, 70));   // 30 waiting
  EXPECT_FALSE(q.has_room(2, 71));
  EXPECT_EQ(*q.pop(), 3);
  q.done();
  EXPECT_TRUE(q.has_room(1, 100));
  FrameQueue<int> jobs_only(2);     // no budget: the capacity alone
  EXPECT_TRUE(jobs_only.has_room(2, 1u << 30));
  EXPECT_FALSE(jobs_only.has_room(3, 0));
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
