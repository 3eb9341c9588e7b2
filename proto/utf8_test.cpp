#include "proto/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace helio::proto {
namespace {

TEST(Utf8, WellFormedTextIsWhole) {
  for (const std::string s : {"", "plain ascii", "\xce\xb8 = \xcf\x80/2", "\xe2\x82\xac", "\xf0\x9f\x8c\x9e"})
    EXPECT_EQ(utf8_valid_prefix(s), s.size()) << s;
}

// The offset is where the first bad sequence starts, whatever is wrong with it.
TEST(Utf8, OffsetOfTheFirstBadSequence) {
  EXPECT_EQ(utf8_valid_prefix("caf\xe9"), 3u);                 // Latin-1
  EXPECT_EQ(utf8_valid_prefix("ab\xe2\x82"), 2u);              // cut at the end
  EXPECT_EQ(utf8_valid_prefix("a\xc0\xafz"), 1u);              // overlong '/'
  EXPECT_EQ(utf8_valid_prefix("xy\xed\xa0\x80"), 2u);          // a surrogate
  EXPECT_EQ(utf8_valid_prefix("\xf4\x90\x80\x80"), 0u);        // above U+10FFFF
  EXPECT_EQ(utf8_valid_prefix("ok\x80"), 2u);                  // a lone continuation byte
  EXPECT_EQ(utf8_valid_prefix("\xce\xb8\xe2(\xa1"), 2u);       // a lead byte without its tail
  EXPECT_FALSE(valid_utf8("caf\xe9"));
  EXPECT_TRUE(valid_utf8("caf\xc3\xa9"));
}

}  // namespace
}  // namespace helio::proto
