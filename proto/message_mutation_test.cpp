// Random damage to valid messages: the decoder must never crash and must either reject with
// a typed error or accept a message that re-encodes to exactly the same bytes (the encoding
// is canonical, so anything accepted is something an encoder could have sent).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "proto/fuzz/reseal.hpp"
#include "proto/fuzz/sample_messages.hpp"
#include "proto/messages.hpp"

namespace helio::proto {
namespace {

using Bytes = std::vector<std::uint8_t>;

void mutate(Bytes& b, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  switch (pick(7)) {
    case 0:  // bit flip
      if (!b.empty()) b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << pick(8));
      break;
    case 1:  // byte replaced, often by an edge value
      if (!b.empty()) {
        static constexpr std::uint8_t kEdges[] = {0x00, 0x01, 0x02, 0x7F, 0x80, 0xFF};
        b[pick(b.size())] = pick(2) ? kEdges[pick(6)] : static_cast<std::uint8_t>(rng());
      }
      break;
    case 2:  // insertion of 1..8 bytes
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(pick(b.size() + 1)), 1 + pick(8),
               static_cast<std::uint8_t>(rng()));
      break;
    case 3:  // deletion of 1..8 bytes
      if (!b.empty()) {
        const std::size_t at = pick(b.size());
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                b.begin() + static_cast<std::ptrdiff_t>(std::min(b.size(), at + 1 + pick(8))));
      }
      break;
    case 4:  // truncation
      b.resize(pick(b.size() + 1));
      break;
    case 5:  // the total length field edited
      if (b.size() >= 12) {
        static constexpr std::uint32_t kLengths[] = {0, 1, 55, 56, 0x7FFFFFFF, 0xFFFFFFFF};
        put_le32(b, 8, pick(2) ? kLengths[pick(6)]
                               : static_cast<std::uint32_t>(b.size() + pick(17) - 8));
      }
      break;
    default:  // a 32-bit field in the body set to a large or edge count
      if (b.size() >= kHeaderSize + 4) {
        static constexpr std::uint32_t kCounts[] = {0, 1, 255, 256, 257, 4096, 4097, 65536,
                                                    65537, 100001, 1000001, 0xFFFFFFFF};
        put_le32(b, kHeaderSize + pick(b.size() - kHeaderSize - 3), kCounts[pick(12)]);
      }
  }
}

TEST(MessageMutation, RandomDamageIsRejectedOrReencodesIdentically) {
  std::mt19937 rng(20240601);
  const SessionToken token = samples::token();
  std::map<DecodeErrorKind, int> kinds;
  int accepted = 0, total = 0;
  for (const auto& [name, msg] : samples::all()) {
    const Bytes good = encode(msg, token).bytes;
    for (int trial = 0; trial < 5000; ++trial) {
      Bytes b = good;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int k = 0; k < edits; ++k) mutate(b, rng);
      // Half the trials are resealed so the damage reaches the body parser.
      if (trial % 2 == 0) reseal(b);
      ++total;
      const DecodeResult r = decode(b, token);
      if (const auto* e = std::get_if<DecodeError>(&r)) {
        ASSERT_FALSE(e->message.empty()) << name << " trial " << trial;
        ++kinds[e->kind];
        continue;
      }
      ++accepted;
      const EncodeResult again = std::visit(
          [&](const auto& m) -> EncodeResult {
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, DecodeError>) return {};
            else return encode(m, token);
          },
          r);
      ASSERT_TRUE(again.ok()) << name << " trial " << trial << ": " << again.error;
      ASSERT_EQ(again.bytes, b) << name << " trial " << trial;
    }
  }
  // The damage reached all layers: integrity checks and body checks both fired.
  EXPECT_GT(kinds[DecodeErrorKind::crc_mismatch], 0);
  EXPECT_GT(kinds[DecodeErrorKind::truncated], 0);
  EXPECT_GT(kinds[DecodeErrorKind::malformed], 0);
  EXPECT_GT(kinds[DecodeErrorKind::limit_exceeded], 0);
  std::string summary;
  for (const auto& [k, n] : kinds) summary += std::string(to_string(k)) + "=" + std::to_string(n) + " ";
  std::cout << "[mutation] " << total << " trials, " << accepted << " accepted; " << summary << "\n";
}

}  // namespace
}  // namespace helio::proto
