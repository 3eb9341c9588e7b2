#pragma once
// A file only its owner may read (mode 0600), written atomically (io/atomic_file.hpp):
// the contact file with its session token, the CURVE key files with their secret keys. The
// temporary is restricted before the content goes in, and the rename keeps the mode, so the
// secret is never readable by anyone else, not even for a moment.
#include <string>

namespace helio {

// Returns "" or a message naming `path` and the reason.
std::string write_private_file(const std::string& path, const std::string& text);

}  // namespace helio
