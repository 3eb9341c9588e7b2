#pragma once
// Writing a file so that a reader (a movie script, a viewer polling the folder) sees either
// the previous complete file or the new complete one, never a partial one: the content goes to
// a hidden temporary in the same folder, is flushed to disk, and is renamed over the final
// name. rename(2) within one file system replaces the name atomically.
#include <cstdio>
#include <functional>
#include <string>

namespace helio {

// `fill` writes the whole content to the stream and returns "" on success or why it failed.
// Returns "" on success, otherwise a message naming `path` and the reason. On failure the
// temporary is removed and whatever was at `path` before is left untouched.
std::string write_file_atomically(const std::string& path,
                                  const std::function<std::string(std::FILE*)>& fill);

// The temporary name used for `path` by the calling thread, attempt `attempt` (0 first):
// "<dir>/.<name>.tmp.<pid>.<tid>[.<attempt>]". Process and thread id make it unique among
// concurrent writers, so no shared counter is needed; a leftover from a killed process with
// the same ids only costs a retry. Exposed so tests can recognise leftovers.
std::string temporary_name_for(const std::string& path, int attempt);

}  // namespace helio
