#pragma once
// Writes .npy files (format 1.0, C order, little-endian) for the peers: the field they render
// and the images they are compared on. Only the two element types the bench needs.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace helio::bench {

// False (and a message on stderr naming the path) when the file cannot be written.
bool write_npy(const std::string& path, const std::vector<std::int64_t>& shape, std::span<const float> values);
bool write_npy(const std::string& path, const std::vector<std::int64_t>& shape, std::span<const std::uint8_t> values);

}  // namespace helio::bench
