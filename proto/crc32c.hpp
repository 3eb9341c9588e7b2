#pragma once
// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78, init and final xor 0xFFFFFFFF), the
// checksum of every wire message. Table-driven, slicing by 8 bytes, so a multi-megabyte tile
// costs about as much to check as to copy.
#include <cstddef>
#include <cstdint>
#include <span>

namespace helio::proto {

// Continues a running CRC: crc32c_extend(crc32c(a), b) == crc32c(a followed by b).
// Start from 0 (the CRC of no bytes).
std::uint32_t crc32c_extend(std::uint32_t crc, std::span<const std::uint8_t> bytes);
inline std::uint32_t crc32c(std::span<const std::uint8_t> bytes) { return crc32c_extend(0, bytes); }

}  // namespace helio::proto
