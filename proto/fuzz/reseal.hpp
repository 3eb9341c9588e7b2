#pragma once
// Makes an edited message self-consistent again: total length = its size, CRC32C recomputed
// (token left as it is). Tests and the fuzzer use it to get edits past the integrity checks
// and into the body parser.
#include <cstdint>
#include <vector>

#include "proto/crc32c.hpp"
#include "proto/messages.hpp"

namespace helio::proto {

inline void put_le32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline void put_le64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline void reseal(std::vector<std::uint8_t>& b) {
  if (b.size() < kHeaderSize) return;
  put_le32(b, 8, static_cast<std::uint32_t>(b.size()));
  put_le32(b, 12, 0);
  put_le32(b, 12, crc32c(b));
}

}  // namespace helio::proto
