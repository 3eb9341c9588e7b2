#pragma once
// What must hold for any bytes given to the demo's .npy reader, shared by the libFuzzer target
// (npy_fuzzer.cpp) and the corpus replay in the normal build (examples/npy_fuzz_corpus_test.cpp):
//  - a rejected file gets a message that starts with the file's name;
//  - an accepted header describes an array of at most 3 axes whose data lies inside the file;
//  - reading the whole accepted array through NpyFile gives, cell by cell, the values decoded
//    here independently from the bytes (C order, little-endian), never reading out of bounds.
#include <sys/mman.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "examples/npy_reader.hpp"

namespace helio::fuzz {

// The bytes as a file with a path (an anonymous memory file), removed with the object.
class MemoryFile {
 public:
  explicit MemoryFile(std::string_view bytes) : fd_(::memfd_create("npy", MFD_CLOEXEC)) {
    if (fd_ < 0) return;
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) {
        ::close(fd_);
        fd_ = -1;
        return;
      }
      done += static_cast<std::size_t>(n);
    }
  }
  ~MemoryFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  bool ok() const { return fd_ >= 0; }
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

inline float element(std::string_view bytes, const demo::NpyHeader& h, std::uint64_t index) {
  const std::size_t at = static_cast<std::size_t>(h.data_offset + index * h.item_size());
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < h.item_size(); ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  return h.type == demo::NpyType::float32 ? std::bit_cast<float>(static_cast<std::uint32_t>(v))
                                          : static_cast<float>(std::bit_cast<double>(v));
}

// "" when every invariant holds, else what broke. Arrays of more than `max_cells` cells are
// checked for their header only (the fuzzer's inputs are small; a header may announce more).
inline std::string npy_invariant_violation(std::string_view bytes, std::uint64_t max_cells = 1u << 16) {
  const std::string name = "fuzz.npy";
  const demo::NpyParse p = demo::parse_npy_header(bytes, bytes.size(), name);
  if (!p.header) {
    if (p.error.rfind(name + ": ", 0) != 0) return "a rejection that does not name the file: " + p.error;
    return {};
  }
  const demo::NpyHeader& h = *p.header;
  if (h.shape.size() > 3) return "a header with " + std::to_string(h.shape.size()) + " axes was accepted";
  if (h.data_offset > bytes.size() || h.data_bytes() > bytes.size() - h.data_offset)
    return "an accepted header whose data runs past the end of the file";
  std::uint64_t cells = 1;
  for (std::int64_t d : h.shape) cells *= static_cast<std::uint64_t>(d);
  if (h.shape.empty() || cells == 0 || cells > max_cells) return {};

  MemoryFile file(bytes);
  if (!file.ok()) return {};  // no memory file here: nothing more to compare
  demo::NpyFile npy(file.path());
  if (!npy.error().empty()) return "the header parses from memory but not from the file: " + npy.error();
  CellBox box;
  for (std::size_t a = 0; a < 3; ++a) box.n[a] = a < h.shape.size() ? h.shape[a] : 1;
  std::vector<float> out;
  if (!npy.read_block(box, out)) return "reading the whole accepted array failed: " + npy.error();
  if (out.size() != cells) return "read_block returned " + std::to_string(out.size()) + " values for " + std::to_string(cells) + " cells";
  // out is x1 fastest; the file is C order (the last axis fastest).
  const std::int64_t n0 = box.n[0], n1 = box.n[1], n2 = box.n[2];
  const int rank = static_cast<int>(h.shape.size());
  for (std::int64_t k = 0; k < n2; ++k)
    for (std::int64_t j = 0; j < n1; ++j)
      for (std::int64_t i = 0; i < n0; ++i) {
        const std::int64_t c[3] = {i, j, k};
        std::uint64_t index = 0;
        for (int a = 0; a < rank; ++a) index = index * static_cast<std::uint64_t>(h.shape[static_cast<std::size_t>(a)]) + static_cast<std::uint64_t>(c[a]);
        const float want = element(bytes, h, index), got = out[static_cast<std::size_t>(i + n0 * (j + n1 * k))];
        if (!(want == got || (std::isnan(want) && std::isnan(got))))
          return "cell (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ") reads " +
                 std::to_string(got) + ", the bytes say " + std::to_string(want);
      }
  return {};
}

}  // namespace helio::fuzz
