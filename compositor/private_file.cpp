#include "compositor/private_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/atomic_file.hpp"

namespace helio {

std::string write_private_file(const std::string& path, const std::string& text) {
  return write_file_atomically(path, [&](std::FILE* f) -> std::string {
    if (::fchmod(::fileno(f), S_IRUSR | S_IWUSR) != 0)
      return std::string("cannot set mode 0600: ") + std::strerror(errno);
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size())
      return std::string("short write: ") + std::strerror(errno);
    return {};
  });
}

}  // namespace helio
