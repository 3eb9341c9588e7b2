#pragma once
// Test-only (a header, so no library picks it up): .npy files assembled byte by byte, with
// no code shared with the reader, so the tests can make valid files of every version and
// dtype and files broken in one chosen way.
#include <bit>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace helio::demo::testing {

struct NpySpec {
  int major = 1, minor = 0;
  std::string descr = "<f4";
  bool fortran_order = false;
  std::vector<std::int64_t> shape;
  std::string dict;        // non-empty: this header text instead of the one built from the fields
  std::size_t cut = 0;     // bytes removed from the end of the file
  std::string magic = "\x93NUMPY";
};

inline void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
inline void put_be(std::string& out, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// `values` in C order (last index fastest), encoded as `descr` says (<f4, <f8, >f4, >f8, <i4).
inline std::string npy_bytes(const NpySpec& s, const std::vector<double>& values) {
  std::string dict = s.dict;
  if (dict.empty()) {
    dict = "{'descr': '" + s.descr + "', 'fortran_order': " + (s.fortran_order ? "True" : "False") + ", 'shape': (";
    for (std::size_t i = 0; i < s.shape.size(); ++i) dict += (i ? ", " : "") + std::to_string(s.shape[i]);
    if (s.shape.size() == 1) dict += ",";
    dict += "), }";
  }
  const std::size_t prefix = s.major == 1 ? 10 : 12;
  std::size_t total = prefix + dict.size() + 1;  // + the newline
  while (total % 64) ++total, dict += ' ';      // numpy pads the header to 64 bytes
  dict += '\n';
  std::string out = s.magic;
  out.push_back(static_cast<char>(s.major));
  out.push_back(static_cast<char>(s.minor));
  put_le(out, dict.size(), s.major == 1 ? 2 : 4);
  out += dict;
  for (double v : values) {
    if (s.descr == "<f4") put_le(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)), 4);
    else if (s.descr == ">f4") put_be(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)), 4);
    else if (s.descr == "<f8") put_le(out, std::bit_cast<std::uint64_t>(v), 8);
    else if (s.descr == ">f8") put_be(out, std::bit_cast<std::uint64_t>(v), 8);
    else put_le(out, static_cast<std::uint32_t>(static_cast<std::int32_t>(v)), 4);
  }
  out.resize(out.size() - std::min(s.cut, out.size()));
  return out;
}

inline void write_npy(const std::string& path, const NpySpec& s, const std::vector<double>& values) {
  std::ofstream f(path, std::ios::binary);
  const std::string b = npy_bytes(s, values);
  f.write(b.data(), static_cast<std::streamsize>(b.size()));
}

}  // namespace helio::demo::testing
