#include "bench/peers/npy_file.hpp"

#include <bit>
#include <cstdio>
#include <fstream>

namespace helio::bench {
namespace {

static_assert(std::endian::native == std::endian::little, "the .npy writer assumes a little-endian machine");

bool write(const std::string& path, const char* descr, const std::vector<std::int64_t>& shape, const void* data,
           std::size_t bytes) {
  std::string dict = std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (";
  for (std::size_t i = 0; i < shape.size(); ++i) dict += (i ? ", " : "") + std::to_string(shape[i]);
  dict += shape.size() == 1 ? ",), }" : "), }";
  // magic (6) + version (2) + header length (2) + dict + newline, padded to 64 bytes.
  while ((10 + dict.size() + 1) % 64) dict += ' ';
  dict += '\n';
  std::ofstream f(path, std::ios::binary);
  const unsigned char head[10] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<unsigned char>(dict.size() & 0xff),
                                  static_cast<unsigned char>(dict.size() >> 8)};
  f.write(reinterpret_cast<const char*>(head), sizeof head);
  f << dict;
  f.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  if (!f) {
    std::fprintf(stderr, "bench-peers: cannot write %s\n", path.c_str());
    return false;
  }
  return true;
}

}  // namespace

bool write_npy(const std::string& path, const std::vector<std::int64_t>& shape, std::span<const float> values) {
  return write(path, "<f4", shape, values.data(), values.size_bytes());
}

bool write_npy(const std::string& path, const std::vector<std::int64_t>& shape, std::span<const std::uint8_t> values) {
  return write(path, "|u1", shape, values.data(), values.size_bytes());
}

}  // namespace helio::bench
