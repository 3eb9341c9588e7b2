#include "compositor/contact_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "compositor/atomic_file.hpp"

namespace helio {

std::string write_contact_file(const std::string& path, const ContactInfo& info) {
  const std::string text = format_contact(info);
  return write_file_atomically(path, [&](std::FILE* f) -> std::string {
    // Restrict the temporary before the token goes in; the rename keeps the mode.
    if (::fchmod(::fileno(f), S_IRUSR | S_IWUSR) != 0)
      return std::string("cannot set mode 0600: ") + std::strerror(errno);
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size())
      return std::string("short write: ") + std::strerror(errno);
    return {};
  });
}

}  // namespace helio
