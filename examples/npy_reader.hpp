#pragma once
// Reading NumPy .npy arrays block by block. The format (numpy.lib.format): the magic
// "\x93NUMPY", a version byte pair (1.0: 2-byte header length; 2.0 and 3.0: 4-byte, 3.0 with
// a UTF-8 header), all little-endian, then a Python dict literal
// {'descr': '<f4', 'fortran_order': False, 'shape': (n1, n2, n3), } padded with spaces and a
// newline, then the data. Accepted here: little-endian float32 ('<f4') or float64 ('<f8'),
// C order (the last index fastest). The header is checked completely, and against the file
// size, before any data is read; every error names the file and what is wrong.
//
// Cost of a block read: an array indexed [i1, i2, i3] keeps i3 contiguous, so a rank's block
// is n1 * n2 runs of n3 values, each one seek and one read. A rank reads exactly its own
// cells, never whole rows or planes of the global array; the price is many small reads
// (a 64 x 64 x 128 block of a 128^3 array: 4096 reads of 512 bytes).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim_side/field/block.hpp"

namespace helio::demo {

enum class NpyType { float32, float64 };

struct NpyHeader {
  int major = 1, minor = 0;
  NpyType type = NpyType::float32;
  std::vector<std::int64_t> shape;  // C order: shape[0] is the slowest index
  std::uint64_t data_offset = 0;    // bytes before the data
  std::size_t item_size() const { return type == NpyType::float32 ? 4 : 8; }
  std::uint64_t data_bytes() const;
};

struct NpyParse {
  std::optional<NpyHeader> header;
  std::string error;  // "FILE: what is wrong" when header is empty
};

// Checks the header in `bytes` (the file's first bytes, as many as are there) for a file of
// `file_size` bytes called `name`.
NpyParse parse_npy_header(std::string_view bytes, std::uint64_t file_size, const std::string& name);

// "FILE: shape (a, b) does not match [grid] resolution [c, d]" or empty.
std::string check_npy_shape(const NpyHeader& h, const std::vector<std::int64_t>& resolution, const std::string& name);

class NpyFile {
 public:
  // Opens and validates; check error() before reading.
  explicit NpyFile(const std::string& path);
  const std::string& error() const { return error_; }
  const NpyHeader& header() const { return header_; }
  const std::string& path() const { return path_; }

  // Reads the cells of `box` (global indices; the array's axis a is heliograph's axis a, axes
  // the array does not have are n = 1) into `out`, x1 fastest. False with error() set on a
  // read failure or a box outside the array.
  bool read_block(const CellBox& box, std::vector<float>& out);

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_, error_;
  NpyHeader header_;
  std::unique_ptr<std::FILE, Close> file_;
};

}  // namespace helio::demo
