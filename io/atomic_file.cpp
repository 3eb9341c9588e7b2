#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>

namespace helio {
namespace {

struct SplitPath {
  std::string dir;   // never empty: "." for a bare name
  std::string name;  // empty when the path ends in '/'
};

SplitPath split(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

std::string errno_text(int err) { return std::strerror(err); }

// Owns the temporary while it is being written: closes the stream and removes the file unless
// it was committed (renamed), so every early return and exception cleans up.
class TemporaryFile {
 public:
  TemporaryFile(std::string path, std::FILE* stream) : path_(std::move(path)), stream_(stream) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (stream_) std::fclose(stream_);
    if (!committed_) ::unlink(path_.c_str());
  }
  std::FILE* stream() const { return stream_; }
  const std::string& path() const { return path_; }
  // Closes the stream; returns 0 or the errno of the failure.
  int close() {
    std::FILE* s = stream_;
    stream_ = nullptr;
    return std::fclose(s) == 0 ? 0 : errno;
  }
  void committed() { committed_ = true; }

 private:
  std::string path_;
  std::FILE* stream_;
  bool committed_ = false;
};

// Makes the rename itself durable. Best effort: some file systems refuse fsync on a folder,
// and by now the new file is already complete under its final name.
void sync_folder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string temporary_name_for(const std::string& path, int attempt) {
  const SplitPath p = split(path);
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on `"literal" + std::string`.
  std::string name = p.dir;
  name.append("/.").append(p.name).append(".tmp.");
  name.append(std::to_string(::getpid())).append(".").append(std::to_string(::gettid()));
  if (attempt > 0) name.append(".").append(std::to_string(attempt));
  return name;
}

std::string write_file_atomically(const std::string& path,
                                  const std::function<std::string(std::FILE*)>& fill) {
  const std::string where = "cannot write \"" + path + "\": ";
  const SplitPath p = split(path);
  if (p.name.empty()) return where + "the path names a folder, not a file";

  constexpr int kAttempts = 64;
  int fd = -1;
  std::string temp;
  for (int attempt = 0; attempt < kAttempts && fd < 0; ++attempt) {
    temp = temporary_name_for(path, attempt);
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) {
      const int err = errno;
      return where + "cannot create a temporary file in \"" + p.dir + "\": " + errno_text(err);
    }
  }
  if (fd < 0) return where + "every temporary name in \"" + p.dir + "\" is taken";
  std::FILE* stream = ::fdopen(fd, "wb");
  if (!stream) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    return where + "cannot open a stream on \"" + temp + "\": " + errno_text(err);
  }
  TemporaryFile file(temp, stream);

  std::string failure;
  try {
    failure = fill(file.stream());
  } catch (const std::exception& e) {
    failure = e.what();
  } catch (...) {
    failure = "unknown exception while writing";
  }
  if (!failure.empty()) return where + failure;

  // The data must be on disk before the rename publishes it; otherwise a crash could leave
  // a complete-looking name with missing content.
  if (std::fflush(file.stream()) != 0) {
    const int err = errno;
    return where + "flushing failed: " + errno_text(err);
  }
  if (::fsync(::fileno(file.stream())) != 0) {
    const int err = errno;
    return where + "fsync failed: " + errno_text(err);
  }
  if (const int err = file.close(); err != 0) return where + "closing failed: " + errno_text(err);
  if (::rename(file.path().c_str(), path.c_str()) != 0) {
    const int err = errno;
    return where + "renaming the temporary into place failed: " + errno_text(err);
  }
  file.committed();
  sync_folder(p.dir);
  return "";
}

}  // namespace helio
