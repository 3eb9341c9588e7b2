#include "proto/answer.hpp"

#include <gtest/gtest.h>

#include "proto/crc32c.hpp"
#include "proto/messages.hpp"

namespace helio::proto {
namespace {

TEST(Answer, RoundTripsEveryKind) {
  for (AnswerKind k : {AnswerKind::accepted, AnswerKind::wrong_token, AnswerKind::too_many_sessions,
                       AnswerKind::foreign_version, AnswerKind::progress}) {
    const std::vector<std::uint8_t> b = encode_answer(k, 0x0123456789abcdefull, 77);
    ASSERT_EQ(b.size(), kAnswerSize);
    const std::optional<Answer> a = decode_answer(b);
    ASSERT_TRUE(a) << to_string(k);
    EXPECT_EQ(a->kind, k);
    EXPECT_EQ(a->version, kProtocolVersion);
    EXPECT_EQ(a->session_id, 0x0123456789abcdefull);
    EXPECT_EQ(a->received, 77u);
  }
}

// The layout proto/README.md gives, spelled out byte by byte.
TEST(Answer, BytesAreThoseTheReadmeSpecifies) {
  const std::vector<std::uint8_t> b = encode_answer(AnswerKind::progress, 0x0807060504030201ull, 0x1122);
  const std::vector<std::uint8_t> head = {'H', 'L', 'I', 'A', static_cast<std::uint8_t>(kProtocolVersion), 0x00,
                                          0x05, 0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08,
                                          0x22, 0x11, 0, 0, 0, 0, 0, 0};
  ASSERT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 24), head);
  const std::uint32_t crc = crc32c(std::span(head.data(), head.size()));
  EXPECT_EQ(b[24] | b[25] << 8 | b[26] << 16 | static_cast<std::uint32_t>(b[27]) << 24, crc);
}

TEST(Answer, AnythingElseIsNotAnAnswer) {
  const std::vector<std::uint8_t> good = encode_answer(AnswerKind::wrong_token, 7);
  EXPECT_FALSE(decode_answer(std::span(good.data(), good.size() - 1)));  // short
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_FALSE(decode_answer(longer));
  for (std::size_t i = 0; i < good.size(); ++i) {  // any flipped bit: magic, fields or CRC
    std::vector<std::uint8_t> b = good;
    b[i] ^= 0x10;
    EXPECT_FALSE(decode_answer(b)) << "byte " << i;
  }
  for (int kind : {0, 6, 255}) {  // a kind outside the enum, with a correct CRC
    std::vector<std::uint8_t> b = good;
    b[6] = static_cast<std::uint8_t>(kind);
    const std::uint32_t crc = crc32c(std::span(b.data(), 24));
    for (int i = 0; i < 4; ++i) b[24 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    EXPECT_FALSE(decode_answer(b)) << kind;
  }
}

}  // namespace
}  // namespace helio::proto
