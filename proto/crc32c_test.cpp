#include "proto/crc32c.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string_view>
#include <vector>

namespace helio::proto {
namespace {

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// Bit-at-a-time CRC-32C straight from the polynomial definition, an independent reference
// for the sliced table implementation.
std::uint32_t bitwise_crc32c(std::span<const std::uint8_t> b) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::uint8_t x : b) {
    c ^= x;
    for (int i = 0; i < 8; ++i) c = (c >> 1) ^ (0x82F63B78u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32c, StandardCheckValue) {
  // The catalogued check value of CRC-32C (CRC-32/ISCSI): the CRC of ASCII "123456789".
  EXPECT_EQ(crc32c(bytes_of("123456789")), 0xE3069283u);
  EXPECT_EQ(crc32c({}), 0u);
}

TEST(Crc32c, Rfc3720TestVectors) {
  // iSCSI (RFC 3720, appendix B.4) CRC examples over 32-byte buffers.
  std::vector<std::uint8_t> b(32, 0x00);
  EXPECT_EQ(crc32c(b), 0x8A9136AAu);
  b.assign(32, 0xFF);
  EXPECT_EQ(crc32c(b), 0x62A8AB43u);
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(crc32c(b), 0x46DD794Eu);
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(31 - i);
  EXPECT_EQ(crc32c(b), 0x113FDB5Cu);
}

TEST(Crc32c, MatchesBitwiseReferenceAtEveryLengthAndAlignment) {
  std::mt19937 rng(7);
  std::vector<std::uint8_t> data(300);
  for (auto& x : data) x = static_cast<std::uint8_t>(rng());
  for (std::size_t start = 0; start < 9; ++start)
    for (std::size_t n = 0; start + n <= data.size(); n += 1 + n / 7) {
      const std::span<const std::uint8_t> s(data.data() + start, n);
      ASSERT_EQ(crc32c(s), bitwise_crc32c(s)) << "start " << start << " length " << n;
    }
}

TEST(Crc32c, ExtendEqualsCrcOfConcatenation) {
  const auto all = bytes_of("The quick brown fox jumps over the lazy dog, twice over.");
  for (std::size_t cut = 0; cut <= all.size(); ++cut)
    EXPECT_EQ(crc32c_extend(crc32c(all.first(cut)), all.subspan(cut)), crc32c(all)) << cut;
}

}  // namespace
}  // namespace helio::proto
