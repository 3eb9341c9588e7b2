#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "compositor/png_reader.hpp"
#include "compositor/png_writer.hpp"
#include "tests/support/temp_dir.hpp"

namespace helio {
namespace {

using testing::TempDir;

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

Rgb8Image noise(int w, int h, unsigned seed) {
  Rgb8Image img{w, h, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(w) * h)};
  unsigned s = seed;
  for (auto& v : img.pixels) {
    s = s * 1664525u + 1013904223u;
    v = static_cast<std::uint8_t>(s >> 24);
  }
  return img;
}

std::string write_bytes(std::FILE* f, const std::vector<std::uint8_t>& bytes) {
  return std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() ? "" : "short write";
}

TEST(AtomicFile, WritesTheContentAndLeavesNoTemporary) {
  TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::vector<std::uint8_t> bytes = {1, 2, 3, 4, 5};
  EXPECT_EQ(write_file_atomically(dir.file("x.bin"), [&](std::FILE* f) { return write_bytes(f, bytes); }), "");
  EXPECT_EQ(slurp(dir.file("x.bin")), bytes);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"x.bin"});
}

TEST(AtomicFile, UnwritableFolderGivesAClearErrorAndNoFile) {
  // /proc refuses new files even to root, unlike a chmod'ed folder.
  const std::string err = write_file_atomically("/proc/frame.png", [](std::FILE*) { return std::string(); });
  EXPECT_NE(err.find("/proc/frame.png"), std::string::npos) << err;
  EXPECT_NE(err.find("temporary file in \"/proc\""), std::string::npos) << err;
  EXPECT_FALSE(exists("/proc/frame.png"));

  TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string missing = dir.file("no-such-folder/frame.png");
  const PngWriteResult w = write_png(missing, noise(4, 4, 1));
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error.find(missing), std::string::npos) << w.error;
  EXPECT_NE(w.error.find(std::strerror(ENOENT)), std::string::npos) << w.error;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, PathThatIsAFolderIsRefused) {
  TempDir dir;
  ASSERT_TRUE(dir.ok());
  EXPECT_NE(write_file_atomically(dir.path() + "/", [](std::FILE*) { return std::string(); }).find("folder"),
            std::string::npos);
  std::filesystem::create_directory(dir.file("taken"));
  const std::string err = write_file_atomically(dir.file("taken"), [](std::FILE*) { return std::string(); });
  EXPECT_NE(err.find("renaming"), std::string::npos) << err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken"});  // temporary removed
}

TEST(AtomicFile, FailureMidwayKeepsTheOldFileAndRemovesTheTemporary) {
  TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string path = dir.file("frame.png");
  ASSERT_TRUE(write_png(path, noise(32, 32, 1)).ok());
  const std::vector<std::uint8_t> old = slurp(path);

  const PngEncodeResult next = encode_png(noise(32, 32, 2));
  ASSERT_TRUE(next.ok());
  const std::string err = write_file_atomically(path, [&](std::FILE* f) {
    std::fwrite(next.bytes.data(), 1, next.bytes.size() / 2, f);
    std::fflush(f);
    EXPECT_TRUE(exists(temporary_name_for(path, 0)));  // the half file is under the temporary name
    return std::string("simulated failure");
  });
  EXPECT_NE(err.find("simulated failure"), std::string::npos);
  EXPECT_NE(err.find(path), std::string::npos);
  EXPECT_EQ(slurp(path), old);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.png"});

  // The same through a real libpng error while overwriting, and through an exception.
  EXPECT_FALSE(write_png(path, noise(32, 32, 3), {{"", "empty keyword"}}).ok());
  EXPECT_NE(write_file_atomically(path, [](std::FILE*) -> std::string { throw std::runtime_error("boom"); })
                .find("boom"),
            std::string::npos);
  EXPECT_EQ(slurp(path), old);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.png"});
}

TEST(AtomicFile, TakenTemporaryNameIsSkipped) {
  TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string path = dir.file("f.bin");
  { std::ofstream(temporary_name_for(path, 0)) << "stale"; }
  EXPECT_EQ(write_file_atomically(path, [](std::FILE* f) { return write_bytes(f, {9}); }), "");
  EXPECT_EQ(slurp(path), std::vector<std::uint8_t>{9});
}

// Kills the child however the test ends.
struct Child {
  pid_t pid = -1;
  ~Child() { stop(); }
  void stop() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      pid = -1;
    }
  }
};

bool is_temporary_of(const std::string& entry, const std::string& name) {
  return entry.rfind("." + name + ".tmp.", 0) == 0;
}

TEST(AtomicFile, KilledWriterNeverLeavesAPartialFileUnderTheFinalName) {
  TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string path = dir.file("frame.png");
  // Two distinct contents; level 9 with adaptive filters makes each write take a while.
  const Rgb8Image a = noise(256, 256, 11), b = noise(256, 256, 12);
  const PngOptions slow{9, PngFilter::all, PngStrategy::default_strategy};
  int rounds_with_leftover = 0;
  for (int round = 0; round < 5; ++round) {
    int done[2];
    ASSERT_EQ(::pipe(done), 0);
    Child child;
    child.pid = ::fork();
    ASSERT_GE(child.pid, 0);
    if (child.pid == 0) {
      ::close(done[0]);
      for (unsigned i = 0;; ++i) {
        if (!write_png(path, i % 2 ? b : a, {}, slow).ok()) ::_exit(3);
        const char c = 1;
        if (::write(done[1], &c, 1) != 1) ::_exit(4);
      }
    }
    ::close(done[1]);
    // Round 0 kills during the very first write; later rounds after `round` complete writes,
    // at a different point of the next one.
    char c;
    for (int k = 0; k < round; ++k) ASSERT_EQ(::read(done[0], &c, 1), 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(3 + 7 * round));
    child.stop();
    ::close(done[0]);

    bool leftover = false;
    for (const std::string& e : dir.entries()) {
      if (e == "frame.png") continue;
      ASSERT_TRUE(is_temporary_of(e, "frame.png")) << "unexpected file " << e;
      leftover = true;
      std::filesystem::remove(dir.file(e));  // what a killed writer leaves is only its temporary
    }
    rounds_with_leftover += leftover;
    if (round > 0) {
      ASSERT_TRUE(exists(path)) << "a completed write vanished";
    }
    if (exists(path)) {
      const PngReadResult r = read_png(path);
      ASSERT_TRUE(r.ok()) << "round " << round << ": " << r.error;
      EXPECT_TRUE(r.image.pixels == a.pixels || r.image.pixels == b.pixels) << "round " << round;
    }
  }
  // The kills must have landed mid-write at least once, or the test proved nothing.
  EXPECT_GT(rounds_with_leftover, 0);
}

TEST(AtomicFile, KilledMidWriteKeepsThePreviousFile) {
  TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string path = dir.file("frame.png");
  const Rgb8Image a = noise(64, 64, 21);
  ASSERT_TRUE(write_png(path, a).ok());
  const std::vector<std::uint8_t> old = slurp(path);
  const PngEncodeResult next = encode_png(noise(64, 64, 22));
  ASSERT_TRUE(next.ok());

  int half[2];
  ASSERT_EQ(::pipe(half), 0);
  Child child;
  child.pid = ::fork();
  ASSERT_GE(child.pid, 0);
  if (child.pid == 0) {
    ::close(half[0]);
    write_file_atomically(path, [&](std::FILE* f) {
      std::fwrite(next.bytes.data(), 1, next.bytes.size() / 2, f);
      std::fflush(f);
      const char c = 1;
      if (::write(half[1], &c, 1) != 1) ::_exit(4);
      for (;;) ::pause();  // killed here, half written
      return std::string();
    });
    ::_exit(0);
  }
  ::close(half[1]);
  char c;
  ASSERT_EQ(::read(half[0], &c, 1), 1);
  const pid_t writer = child.pid;
  child.stop();
  ::close(half[0]);

  EXPECT_EQ(slurp(path), old);
  ASSERT_TRUE(read_png(path).ok());
  // The half-written temporary is the only other file (its name carries the writer's pid).
  const std::vector<std::string> entries = dir.entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_TRUE(is_temporary_of(entries[0], "frame.png")) << entries[0];
  EXPECT_NE(entries[0].find(".tmp." + std::to_string(writer) + "."), std::string::npos) << entries[0];
  EXPECT_EQ(std::filesystem::file_size(dir.file(entries[0])), next.bytes.size() / 2);
}

}  // namespace
}  // namespace helio
