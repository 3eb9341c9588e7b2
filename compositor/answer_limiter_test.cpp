#include "compositor/answer_limiter.hpp"

#include <gtest/gtest.h>

#include <string>

namespace helio {
namespace {

using K = proto::AnswerKind;
using std::chrono::milliseconds;

TEST(AnswerLimiter, AnswersAConnectionOncePerSecondForEachKind) {
  AnswerLimiter l;
  const AnswerLimiter::Clock::time_point t0{std::chrono::hours(1)};
  EXPECT_TRUE(l.allow("a", K::wrong_token, t0));
  EXPECT_FALSE(l.allow("a", K::wrong_token, t0 + milliseconds(999)));
  EXPECT_TRUE(l.allow("a", K::accepted, t0 + milliseconds(10)));  // another kind is its own
  EXPECT_TRUE(l.allow("b", K::wrong_token, t0 + milliseconds(20)));  // another connection too
  EXPECT_TRUE(l.allow("a", K::wrong_token, t0 + milliseconds(1000)));
}

TEST(AnswerLimiter, CapsTheAnswersOfASecondWhateverTheSenders) {
  AnswerLimiter l(5);
  const AnswerLimiter::Clock::time_point t0{std::chrono::hours(1)};
  int sent = 0;
  for (int i = 0; i < 100; ++i) sent += l.allow("peer" + std::to_string(i), K::wrong_token, t0 + milliseconds(i));
  EXPECT_EQ(sent, 5);
  EXPECT_TRUE(l.allow("late", K::wrong_token, t0 + milliseconds(1001)));  // a new second
}

TEST(AnswerLimiter, ForgetsOldConnectionsSoItsMemoryStaysBounded) {
  AnswerLimiter l(1000000, 64);
  const AnswerLimiter::Clock::time_point t0{std::chrono::hours(1)};
  for (int i = 0; i < 10000; ++i) {
    l.allow("peer" + std::to_string(i), K::wrong_token, t0 + milliseconds(i));
    ASSERT_LE(l.peers(), 64u);
  }
  // A full table of recent connections is cleared rather than grown.
  AnswerLimiter burst(1000000, 8);
  for (int i = 0; i < 100; ++i) {
    std::string peer = "p";  // appended: "p" + std::to_string(i) draws a false GCC 12 warning
    peer += std::to_string(i);
    burst.allow(peer, K::wrong_token, t0);
  }
  EXPECT_LE(burst.peers(), 8u);
}

}  // namespace
}  // namespace helio
