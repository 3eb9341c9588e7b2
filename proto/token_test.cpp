#include "proto/token.hpp"

#include <gtest/gtest.h>

namespace helio::proto {
namespace {

TEST(Token, HexRoundTrip) {
  SessionToken t{};
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<std::uint8_t>(i * 8 + 1);
  const std::string hex = to_hex(t);
  ASSERT_EQ(hex.size(), 64u);
  EXPECT_EQ(hex.substr(0, 8), "01091119");
  EXPECT_EQ(token_from_hex(hex), t);
  std::string upper = hex;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  EXPECT_EQ(token_from_hex(upper), t);
}

TEST(Token, RejectsMalformedHex) {
  const std::string good(64, 'a');
  EXPECT_TRUE(token_from_hex(good));
  EXPECT_FALSE(token_from_hex(good.substr(1)));
  EXPECT_FALSE(token_from_hex(good + "a"));
  std::string bad = good;
  bad[17] = 'g';
  EXPECT_FALSE(token_from_hex(bad));
  EXPECT_FALSE(token_from_hex(""));
}

TEST(Token, DrawnTokensDiffer) {
  // Two 256-bit draws collide with probability 2^-256; equal ones mean no entropy.
  const SessionToken a = make_token(), b = make_token();
  EXPECT_FALSE(tokens_equal(a, b));
  EXPECT_TRUE(tokens_equal(a, a));
  SessionToken c = a;
  c[31] ^= 1;
  EXPECT_FALSE(tokens_equal(a, c));
}

}  // namespace
}  // namespace helio::proto
