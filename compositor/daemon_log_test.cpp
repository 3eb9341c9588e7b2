#include "compositor/daemon_log.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace helio {
namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// A flood of 1000 rejections in one second gives the burst, then one line per interval
// that reports how many were left out.
TEST(DaemonLog, RateLimitPerCategory) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  DaemonLog log(f, 3);
  log.set_limit(5, std::chrono::seconds(10));
  const auto t0 = DaemonLog::Clock::time_point{} + std::chrono::hours(1);
  int written = 0;
  for (int i = 0; i < 1000; ++i) written += log.limited("bad", "rejected", t0 + std::chrono::milliseconds(i)) ? 1 : 0;
  EXPECT_EQ(written, 5);
  EXPECT_TRUE(log.limited("other", "different category", t0));
  EXPECT_TRUE(log.limited("bad", "rejected", t0 + std::chrono::seconds(11)));
  const std::string text = read_all(f);
  EXPECT_EQ(count(text, "rejected"), 6);
  EXPECT_NE(text.find("(995 similar lines suppressed)"), std::string::npos) << text;
  EXPECT_NE(text.find("helio-compositor[3]: different category\n"), std::string::npos) << text;
  std::fclose(f);
}

}  // namespace
}  // namespace helio
