#include "sim_side/progress_notice.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <vector>

namespace helio {
namespace {

using namespace std::chrono_literals;

struct Lines {
  std::mutex m;
  std::vector<std::string> got;
  ProgressNotice::Say say() {
    return [this](const std::string& s) {
      std::lock_guard lock(m);
      got.push_back(s);
    };
  }
};

TEST(ProgressNotice, APhaseThatEndsInTimeSaysNothing) {
  Lines l;
  { ProgressNotice n(l.say(), "building kernels", "", nullptr, 2000ms, 1000ms); }
  EXPECT_TRUE(l.got.empty());
}

TEST(ProgressNotice, ALongPhaseIsAnnouncedGivesItsStatusAndSaysWhenItEnds) {
  Lines l;
  int left = 3;
  {
    ProgressNotice n(l.say(), "finishing", "the queue drains", [&] { return std::to_string(left) + " frame(s) left"; }, 50ms,
                     100ms);
    std::this_thread::sleep_for(400ms);
  }
  ASSERT_GE(l.got.size(), 3u);  // the announcement, at least one status line, the end
  EXPECT_EQ(l.got.front().rfind("finishing (", 0), 0u) << l.got.front();
  EXPECT_NE(l.got.front().find("so far; the queue drains): 3 frame(s) left"), std::string::npos) << l.got.front();
  EXPECT_EQ(l.got[1].rfind("finishing, ", 0), 0u) << l.got[1];
  EXPECT_EQ(l.got.back().rfind("finishing: done in ", 0), 0u) << l.got.back();
}

}  // namespace
}  // namespace helio
