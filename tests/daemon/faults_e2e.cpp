// Faults against the real daemon (`mpiexec -n 2 helio-compositor`, started by the test):
//  - the disk fills while a frame is written (a small tmpfs filled up, or a file-size limit
//    put on the running daemon): that frame fails with a log line, no partial file is left,
//    earlier frames are intact, and writing resumes once there is room again;
//  - a session's output folder is removed, then made read-only (a tmpfs remounted, or the
//    folder swapped for a file where mounting is not allowed): the daemon makes a removed
//    folder again, fails the frames it cannot write with a line naming the file, and keeps
//    writing the other session's frames throughout;
//  - the compositor group is killed with SIGKILL while simulation ranks (tests/daemon/
//    fault_sim.cpp under mpiexec) stream frames into it, and restarted on the same address:
//    no rank hangs or crashes, and the frames after the restart are complete;
//  - one simulation rank is killed mid-run: the frames in flight are written after the
//    timeout marked incomplete, and the daemon goes on serving the next run.
// Every wait is bounded; every process, mount and limit the test sets up is undone when it ends.
// The figures each test prints ("figures: ...") are the ones docs/RELIABILITY.md quotes.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>

#include "tests/daemon/e2e_harness.hpp"

namespace helio {
namespace {

using namespace e2e;
namespace fs = std::filesystem;

// A tmpfs of `size` mounted on `path` (which must exist) for the test's lifetime. Needs
// CAP_SYS_ADMIN (root in a container that allows mounts); ok() says whether it worked.
class TmpfsMount {
 public:
  TmpfsMount(std::string path, const std::string& size) : path_(std::move(path)) {
    const std::string opts = "size=" + size + ",mode=0755";
    if (::mount("tmpfs", path_.c_str(), "tmpfs", 0, opts.c_str()) == 0) mounted_ = true;
    else error_ = std::strerror(errno);
  }
  ~TmpfsMount() {
    if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  bool ok() const { return mounted_; }
  const std::string& error() const { return error_; }
  bool read_only(bool ro) {
    const unsigned long flags = ro ? MS_REMOUNT | MS_RDONLY : MS_REMOUNT;
    return ::mount(nullptr, path_.c_str(), nullptr, flags, nullptr) == 0;
  }

 private:
  std::string path_, error_;
  bool mounted_ = false;
};

// Writes into `path` until the file system says ENOSPC; the file is removed with the object.
class Filler {
 public:
  explicit Filler(std::string path) : path_(std::move(path)) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) return;
    std::setvbuf(f, nullptr, _IONBF, 0);
    const std::vector<char> chunk(4096, 'x');
    while (std::fwrite(chunk.data(), 1, chunk.size(), f) == chunk.size()) bytes_ += chunk.size();
    full_ = errno == ENOSPC;
    std::fclose(f);
  }
  ~Filler() { release(); }
  void release() { ::unlink(path_.c_str()); }
  bool full() const { return full_; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  std::string path_;
  std::uint64_t bytes_ = 0;
  bool full_ = false;
};

// The soft RLIMIT_FSIZE of a running process, lowered and restored (the daemon ignores
// SIGXFSZ, so an over-limit write fails with EFBIG instead of killing it).
class FileSizeLimit {
 public:
  FileSizeLimit(pid_t pid, rlim_t bytes) : pid_(pid) {
    if (::prlimit(pid_, RLIMIT_FSIZE, nullptr, &old_) != 0) return;
    rlimit lowered = old_;
    lowered.rlim_cur = bytes;
    set_ = ::prlimit(pid_, RLIMIT_FSIZE, &lowered, nullptr) == 0;
  }
  ~FileSizeLimit() { restore(); }
  void restore() {
    if (set_) ::prlimit(pid_, RLIMIT_FSIZE, &old_, nullptr);
    set_ = false;
  }
  bool ok() const { return set_; }

 private:
  pid_t pid_;
  rlimit old_{};
  bool set_ = false;
};

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool png_ok(const std::string& path) { return read_png(path).ok(); }

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// --------------------------------------------------------------------------------------------
// Disk full.

enum class Full { tmpfs, file_size_limit };
void PrintTo(Full f, std::ostream* os) { *os << (f == Full::tmpfs ? "tmpfs" : "file size limit"); }

class DiskFull : public ::testing::TestWithParam<Full> {};

TEST_P(DiskFull, FrameFailsWithALineNothingPartialIsLeftAndWritingResumes) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  fs::create_directories(g.dir.file("out"));
  std::unique_ptr<TmpfsMount> disk;
  bool use_tmpfs = GetParam() == Full::tmpfs;
  if (use_tmpfs) {
    disk = std::make_unique<TmpfsMount>(g.dir.file("out"), "256k");
    if (!disk->ok()) {
      // Where mounting is not allowed the same path is taken with a file-size limit.
      std::printf("note: cannot mount a tmpfs (%s); filling the disk with a file-size limit instead\n",
                  disk->error().c_str());
      use_tmpfs = false;
    }
  }
  ASSERT_TRUE(g.start(30.0, 0));
  Simulation sim(g.contact, g.token);
  send_session(sim);
  std::vector<proto::Tile> sent;
  for (std::uint32_t scene : {0u, 1u}) send_frame(sim, 10, scene, sent);
  const std::string first = g.renders() + "/N_00000010.png", second = g.renders() + "/Bx_00000010.png";
  ASSERT_TRUE(wait_until([&] { return fs::exists(first) && fs::exists(second); }, 30s)) << g.log();
  const std::string first_bytes = slurp(first), second_bytes = slurp(second);

  std::unique_ptr<Filler> filler;
  std::unique_ptr<FileSizeLimit> limit;
  if (use_tmpfs) {
    filler = std::make_unique<Filler>(g.dir.file("out/filler"));
    ASSERT_TRUE(filler->full()) << "the tmpfs did not fill up";
  } else {
    limit = std::make_unique<FileSizeLimit>(static_cast<pid_t>(g.contact.pid), 64);
    ASSERT_TRUE(limit->ok()) << std::strerror(errno);
  }
  const auto full_at = Clock::now();
  send_frame(sim, 20, 0, sent);
  const std::string failed = g.renders() + "/N_00000020.png";
  ASSERT_TRUE(wait_until([&] { return g.log().find("frame cycle 00000020 scene 0") != std::string::npos; }, 30s)) << g.log();
  const std::string log = g.log();
  const std::string line = log.substr(log.find("frame cycle 00000020 scene 0"));
  EXPECT_NE(line.find("NOT WRITTEN: cannot write \"" + failed + "\""), std::string::npos) << line;
  EXPECT_NE(line.find(std::strerror(use_tmpfs ? ENOSPC : EFBIG)), std::string::npos) << line;
  // Nothing partial: neither the final name nor a temporary; the earlier frames untouched.
  EXPECT_EQ(entries(g.renders()), (std::vector<std::string>{"Bx_00000010.png", "N_00000010.png"}));
  EXPECT_EQ(slurp(first), first_bytes);
  EXPECT_EQ(slurp(second), second_bytes);
  EXPECT_TRUE(png_ok(first));
  EXPECT_TRUE(g.mpi->running()) << "the daemon died on a full disk\n" << g.log();

  // Room again: the next frame is written, whole.
  if (filler) filler->release();
  if (limit) limit->restore();
  send_frame(sim, 30, 0, sent);
  const std::string resumed = g.renders() + "/N_00000030.png";
  ASSERT_TRUE(wait_until([&] { return fs::exists(resumed); }, 30s)) << g.log();
  const PngReadResult png = read_png(resumed);
  ASSERT_TRUE(png.ok()) << png.error;
  EXPECT_EQ(text_of(png.image).count("incomplete"), 0u);
  EXPECT_EQ(entries(g.renders()), (std::vector<std::string>{"Bx_00000010.png", "N_00000010.png", "N_00000030.png"}));
  std::printf("log: %s\n", line.substr(0, line.find('\n')).c_str());
  std::printf("figures: %s: 1 frame failed (logged %.2f s after the disk filled), 3 written, 0 partial files; "
              "filler %llu KiB\n",
              use_tmpfs ? "tmpfs 256 KiB" : "RLIMIT_FSIZE 64 B", std::chrono::duration<double>(Clock::now() - full_at).count(),
              static_cast<unsigned long long>(filler ? filler->bytes() / 1024 : 0));
}

INSTANTIATE_TEST_SUITE_P(Ways, DiskFull, ::testing::Values(Full::tmpfs, Full::file_size_limit),
                         [](const ::testing::TestParamInfo<Full>& i) {
                           return std::string(i.param == Full::tmpfs ? "Tmpfs" : "FileSizeLimit");
                         });

// --------------------------------------------------------------------------------------------
// Output folder removed, then read-only.

TEST(OutputFolder, RemovedIsMadeAgainReadOnlyFailsItsFramesOtherSessionsGoOn) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  const std::string a_root = g.dir.file("out/e2e-sim");
  fs::create_directories(a_root);
  TmpfsMount disk(a_root, "1m");
  if (!disk.ok()) std::printf("note: cannot mount a tmpfs (%s); the read-only folder is played by a file in its place\n",
                              disk.error().c_str());
  ASSERT_TRUE(g.start(30.0, 0));
  Simulation sim(g.contact, g.token);
  constexpr std::uint64_t kOther = 5353;
  send_session(sim, session_begin(kSession, "e2e-sim"));
  send_session(sim, session_begin(kOther, "other-sim"));
  std::vector<proto::Tile> sent;
  auto both = [&](std::uint64_t cycle) {
    send_frame(sim, cycle, 0, sent, std::nullopt, kSession);
    send_frame(sim, cycle, 0, sent, std::nullopt, kOther);
  };
  auto frame = [&](const std::string& sim_name, std::uint64_t cycle) {
    char name[32];
    std::snprintf(name, sizeof name, "/N_%08llu.png", static_cast<unsigned long long>(cycle));
    return g.renders(sim_name) + name;
  };
  both(10);
  ASSERT_TRUE(wait_until([&] { return fs::exists(frame("e2e-sim", 10)) && fs::exists(frame("other-sim", 10)); }, 30s))
      << g.log();

  // Removed: the daemon makes the folder again and the frame is not lost.
  fs::remove_all(g.renders("e2e-sim"));
  both(20);
  ASSERT_TRUE(wait_until([&] { return fs::exists(frame("e2e-sim", 20)) && fs::exists(frame("other-sim", 20)); }, 30s))
      << g.log();
  EXPECT_TRUE(png_ok(frame("e2e-sim", 20)));
  EXPECT_NE(g.log().find("warning: the renders folder of " + frame("e2e-sim", 20) + " had been removed; it was created again"),
            std::string::npos)
      << g.log();

  // Read-only: session A's frame fails with a line naming the file; B's is written.
  const std::string away = g.renders("e2e-sim") + ".away";
  if (disk.ok()) {
    ASSERT_TRUE(disk.read_only(true)) << std::strerror(errno);
  } else {
    fs::rename(g.renders("e2e-sim"), away);
    std::ofstream(g.renders("e2e-sim")) << "not a folder";
  }
  both(30);
  const std::string refused = "NOT WRITTEN: cannot write \"" + frame("e2e-sim", 30) + "\"";
  ASSERT_TRUE(wait_until([&] { return g.log().find(refused) != std::string::npos && fs::exists(frame("other-sim", 30)); }, 30s))
      << g.log();
  const std::string log = g.log();
  const std::string line = log.substr(log.find(refused));
  EXPECT_NE(line.find(std::strerror(disk.ok() ? EROFS : ENOTDIR)), std::string::npos) << line.substr(0, line.find('\n'));
  EXPECT_TRUE(png_ok(frame("other-sim", 30)));
  EXPECT_TRUE(g.mpi->running());

  // Writable again: both sessions write.
  if (disk.ok()) {
    ASSERT_TRUE(disk.read_only(false)) << std::strerror(errno);
  } else {
    fs::remove(g.renders("e2e-sim"));
    fs::rename(away, g.renders("e2e-sim"));
  }
  both(40);
  ASSERT_TRUE(wait_until([&] { return fs::exists(frame("e2e-sim", 40)) && fs::exists(frame("other-sim", 40)); }, 30s))
      << g.log();
  EXPECT_EQ(entries(g.renders("e2e-sim")), (std::vector<std::string>{"N_00000020.png", "N_00000040.png"}));
  EXPECT_EQ(entries(g.renders("other-sim")),
            (std::vector<std::string>{"N_00000010.png", "N_00000020.png", "N_00000030.png", "N_00000040.png"}));

  // The sessions' own tallies, when they end.
  for (std::uint64_t id : {kSession, kOther}) {
    proto::SessionEnd end;
    end.session_id = id;
    end.last_cycle = 40;
    end.frames_sent = 4;
    for (std::uint32_t c = 0; c < kCompositors; ++c) sim.send(0, c, end);
  }
  ASSERT_TRUE(wait_until([&] { return g.log().find("session 5353 finished") != std::string::npos &&
                                      g.log().find("session 4242 finished") != std::string::npos; }, 20s))
      << g.log();
  EXPECT_NE(g.log().find("session 4242 finished: 3 frame(s) written, 0 incomplete, 1 failed"), std::string::npos) << g.log();
  EXPECT_NE(g.log().find("session 5353 finished: 4 frame(s) written, 0 incomplete, 0 failed"), std::string::npos) << g.log();
  std::printf("log: %s\n", line.substr(0, line.find('\n')).c_str());
  std::printf("figures: %s; session A 3 written / 1 failed (read-only), session B 4/4 written\n",
              disk.ok() ? "tmpfs remounted read-only" : "folder replaced by a file");
}

// --------------------------------------------------------------------------------------------
// Real simulation ranks (fault_sim) streaming into the group.

struct SimRun {
  std::unique_ptr<testing::Child> job;
  std::string out, stop, stdout_path, stderr_path;

  // `contact`: the contact file the ranks read (default: the group's own).
  SimRun(const Group& g, const std::string& name, int ranks, int pace_ms, int max_steps,
         const std::vector<std::string>& extra = {}, const std::string& contact = "") {
    out = g.dir.file(name);
    stop = g.dir.file(name + ".stop");
    stdout_path = g.dir.file(name + ".out");
    stderr_path = g.dir.file(name + ".err");
    ::setenv("HELIO_COMPOSITOR", (contact.empty() ? g.dir.file("compositor.contact") : contact).c_str(), 1);
    std::vector<std::string> argv{MPIEXEC_EXE, "-n", std::to_string(ranks), "--oversubscribe", FAULT_SIM_EXE, out, stop,
                                  "--pace-ms", std::to_string(pace_ms), "--max-steps", std::to_string(max_steps)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    job = std::make_unique<testing::Child>(argv, stdout_path, stderr_path);
    ::unsetenv("HELIO_COMPOSITOR");
  }
  std::string renders() const { return out + "/faults/renders"; }
  std::vector<std::string> frames() const {
    std::vector<std::string> pngs;
    for (const std::string& e : entries(renders()))
      if (e.rfind("N_", 0) == 0) pngs.push_back(e);
    return pngs;
  }
  std::string log() const { return slurp(stderr_path); }
  std::string summary() const { return slurp(stdout_path); }
  pid_t rank_pid(int r) const { return static_cast<pid_t>(std::atol(slurp(out + "/rank" + std::to_string(r) + ".pid").c_str())); }
};

// "fault_sim: steps=S rendered=R dropped=D refused=F rejected=J" -> {S, R, D, F, J}
std::array<long, 5> sim_figures(const std::string& summary) {
  std::array<long, 5> f{-1, -1, -1, -1, -1};
  const std::size_t at = summary.find("fault_sim: steps=");
  if (at != std::string::npos)
    std::sscanf(summary.c_str() + at, "fault_sim: steps=%ld rendered=%ld dropped=%ld refused=%ld rejected=%ld", &f[0],
                &f[1], &f[2], &f[3], &f[4]);
  return f;
}

// The session-end line the daemon logs: "session ID ended by the simulation: last cycle C,
// N frame(s) sent, D dropped ..."; false when `log` has none for `last_cycle` (any when < 0).
struct SessionEndLine {
  unsigned long long id = 0;
  long last_cycle = -1, sent = -1, dropped = -1;
};
bool session_end_line(const std::string& log, long last_cycle, SessionEndLine& out) {
  for (std::size_t at = log.find("session "); at != std::string::npos; at = log.find("session ", at + 1)) {
    SessionEndLine l;
    if (std::sscanf(log.c_str() + at, "session %llu ended by the simulation: last cycle %ld, %ld frame(s) sent, %ld dropped",
                    &l.id, &l.last_cycle, &l.sent, &l.dropped) == 4 &&
        (last_cycle < 0 || l.last_cycle == last_cycle)) {
      out = l;
      return true;
    }
  }
  return false;
}

TEST(CompositorKilled, WithSigkillMidStreamAndRestartedNoRankHangsAndLaterFramesAreComplete) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  ASSERT_TRUE(g.start(2.0, 0));
  SimRun sim(g, "run", 4, 40, 3000);
  ASSERT_TRUE(wait_until([&] { return sim.frames().size() >= 5 || !sim.job->running(); }, 90s))
      << sim.log() << "\n" << g.log();
  ASSERT_TRUE(sim.job->running()) << sim.log();

  // SIGKILL to the root rank while tiles stream in; mpiexec then ends the group's other rank.
  const pid_t root = static_cast<pid_t>(g.contact.pid);
  ASSERT_EQ(::kill(root, SIGKILL), 0);
  const auto killed_at = Clock::now();
  const std::optional<int> group_rc = g.mpi->wait_for(30s);
  EXPECT_TRUE(group_rc.has_value()) << "mpiexec did not end after its root rank was killed";
  const std::string first_log = g.log();
  const std::size_t written_before = sim.frames().size();
  std::size_t leftovers = 0;
  for (const std::string& e : entries(sim.renders())) {
    if (e.rfind("N_", 0) == 0) {
      EXPECT_TRUE(png_ok(sim.renders() + "/" + e)) << e << " is damaged";
    } else {
      EXPECT_EQ(e.rfind(".N_", 0), 0u) << "unexpected file " << e;  // only a killed writer's hidden temporary
      ++leftovers;
    }
  }
  std::this_thread::sleep_for(1500ms);  // the simulation runs on without a compositor
  ASSERT_TRUE(sim.job->running()) << "the simulation died with the compositor\n" << sim.log();

  // The same command again: same address, same contact file (overwritten), a new token.
  g.mpi.reset();
  ASSERT_TRUE(g.start(2.0, 0, {}, g.port));
  const double down_s = std::chrono::duration<double>(Clock::now() - killed_at).count();
  ASSERT_TRUE(wait_until([&] { return count(g.log(), ", complete,") >= 10 || !sim.job->running(); }, 90s))
      << sim.log() << "\n" << g.log();
  std::ofstream(sim.stop) << "stop\n";
  const std::optional<int> sim_rc = sim.job->wait_for(60s);
  ASSERT_TRUE(sim_rc.has_value()) << "a simulation rank hangs\n" << sim.log();
  EXPECT_EQ(*sim_rc, 0) << sim.log();
  const std::array<long, 5> f = sim_figures(sim.summary());
  ASSERT_GE(f[0], 0) << sim.summary() << sim.log();
  // Every rank reconnected to the new group.
  EXPECT_EQ(count(sim.log(), "connected to 2 compositor rank(s)"), 8u) << sim.log();

  // The restarted group's frames: after the first one per rank switch-over, every one complete.
  ASSERT_TRUE(wait_until([&] { return g.log().find("ended by the simulation") != std::string::npos; }, 20s)) << g.log();
  std::this_thread::sleep_for(500ms);
  ASSERT_EQ(::kill(static_cast<pid_t>(g.contact.pid), SIGTERM), 0);
  const std::optional<int> rc = g.mpi->wait_for(30s);
  ASSERT_TRUE(rc.has_value()) << g.log();
  EXPECT_EQ(*rc, 0) << g.log();
  const std::string second_log = g.log();
  std::vector<std::string> lines;
  {
    std::istringstream in(second_log);
    for (std::string l; std::getline(in, l);)
      if (l.find("frame cycle ") != std::string::npos) lines.push_back(l);
  }
  // By cycle, not by log position: a switch-over frame that misses a rank is logged only when
  // it times out or the group shuts down, after later frames that came complete.
  const auto cycle_of = [](const std::string& l) {
    unsigned long long c = 0;
    std::sscanf(l.c_str() + l.find("frame cycle ") + 12, "%llu", &c);
    return c;
  };
  std::size_t incomplete = 0, complete = 0;
  unsigned long long first_complete = ~0ull;
  for (const std::string& l : lines)
    if (l.find(", complete") != std::string::npos) {
      ++complete;
      first_complete = std::min(first_complete, cycle_of(l));
    }
  for (const std::string& l : lines) {
    if (l.find(", complete") != std::string::npos) continue;
    ++incomplete;
    EXPECT_LT(cycle_of(l), first_complete) << "an incomplete frame after the restart had settled:\n" << l;
  }
  EXPECT_GE(complete, 10u);
  EXPECT_LE(incomplete, 1u) << second_log;
  for (const std::string& e : entries(sim.renders())) {
    if (e.rfind("N_", 0) == 0) {
      EXPECT_TRUE(png_ok(sim.renders() + "/" + e)) << e;
    }
  }
  const long written = static_cast<long>(sim.frames().size());
  // Rank 0's own count of frames it handed to a live connection, from the session's end.
  SessionEndLine end;
  ASSERT_TRUE(session_end_line(second_log, -1, end)) << second_log;
  const long sent = end.sent, dropped0 = end.dropped;
  // The simulation kept stepping while no compositor ran: its frames were dropped, not held
  // (a refused send on a connection that had delivered used to spin out the handshake grace,
  // stalling the render thread and the steps waiting on it for the whole outage).
  EXPECT_GE(dropped0, 10) << "rank 0 dropped too few frames for a " << down_s << " s outage";
  // Messages the restarted group refused: tiles still carrying the old token, sent by ranks
  // whose old connection found the new group on the same port before they read its contact file.
  long rejected = -1;
  if (const std::size_t at = second_log.find("message(s) received ("); at != std::string::npos)
    std::sscanf(second_log.c_str() + at, "message(s) received (%*f KiB), %ld rejected", &rejected);
  std::string last_line;  // what the killed root wrote last
  {
    std::istringstream in(first_log);
    for (std::string l; std::getline(in, l);)
      if (l.rfind("helio-compositor[0]: ", 0) == 0) last_line = l;
  }
  std::printf("figures: %ld steps; rank 0 sent %ld frames and dropped %ld (no live connection); %ld written "
              "(%zu by the killed group, %ld after the restart), %zu incomplete after it; sent but never written "
              "%ld (in flight at the kill, or sent with the old token: %ld message(s) rejected by the new group); "
              "compositor down %.1f s (kill to new contact file); hidden temporaries left by the killed writer %zu; "
              "all ranks: %ld frames rendered, %ld dropped\n",
              f[0], sent, dropped0, written, written_before, written - static_cast<long>(written_before), incomplete,
              sent - written, rejected, down_s, leftovers, f[1], f[2]);
  std::printf("the killed root's last line: %s\n", last_line.c_str());
}

TEST(SimulationRankKilled, FramesInFlightAreWrittenIncompleteAndTheNextRunIsServed) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  // No group-wide timeout: each run's session brings its own. The crashed run's 4 s is well
  // above a loaded (or sanitizer) build's frame time, so only the dead rank's frames time out.
  ASSERT_TRUE(g.start(0, 0));
  {
    // Rank 2 dies right after handing step 40 to its render thread; the others send theirs.
    SimRun sim(g, "crash", 4, 40, 3000, {"--die-rank", "2", "--die-at", "40", "--frame-timeout", "4"});
    ASSERT_TRUE(wait_until([&] { return sim.log().find("killing itself mid-frame") != std::string::npos || !sim.job->running(); }, 120s))
        << sim.log() << g.log();
    const auto killed_at = Clock::now();
    const std::size_t before = sim.frames().size();
    // The frame the dead rank never sent is timed out, written with what came, marked in its
    // text chunk, and logged with the ranks missing; meanwhile mpiexec ends the job.
    const std::string head = "frame cycle 00000040 scene 0 (N_): tiles ";
    std::optional<double> to_written, to_ended;
    std::optional<int> rc;
    wait_until([&] {
      const double t = std::chrono::duration<double>(Clock::now() - killed_at).count();
      if (!to_written && g.log().find(head) != std::string::npos) to_written = t;
      if (!to_ended && !sim.job->running()) {
        to_ended = t;
        rc = sim.job->wait_for(0s);
      }
      return to_written && to_ended;
    }, 90s);
    ASSERT_TRUE(to_ended.has_value()) << "the other simulation ranks hang after rank 2 was killed\n" << sim.log();
    EXPECT_NE(*rc, 0) << "mpiexec reports the killed rank";
    ASSERT_TRUE(to_written.has_value()) << g.log();
    std::this_thread::sleep_for(1500ms);
    const std::string log = g.log();
    const std::string line = log.substr(log.find(head), log.find('\n', log.find(head)) - log.find(head));
    EXPECT_NE(line.find("INCOMPLETE (timed out after 4.0 s), missing sim ranks "), std::string::npos) << line;
    const PngReadResult torn = read_png(sim.renders() + "/N_00000040.png");
    ASSERT_TRUE(torn.ok()) << torn.error;
    EXPECT_NE(text_of(torn.image)["incomplete"].find("missing sim ranks: "), std::string::npos);
    EXPECT_NE(text_of(torn.image)["incomplete"].find('2'), std::string::npos) << text_of(torn.image)["incomplete"];
    const std::size_t incomplete = count(log, "INCOMPLETE (timed out");
    std::printf("log: %s\n", line.c_str());
    for (const std::string& e : sim.frames()) {
      const PngReadResult png = read_png(sim.renders() + "/" + e);
      ASSERT_TRUE(png.ok()) << e << ": " << png.error;
    }
    EXPECT_TRUE(g.mpi->running()) << log;
    std::printf("figures: %zu frame(s) written before the kill, %zu written incomplete after it (timeout 4 s; frame 40 "
                "%.1f s after the kill); the simulation job ended %.1f s after the kill, rc %d\n",
                before, incomplete, *to_written, *to_ended, *rc);
  }
  // The daemon serves the next run as if nothing had happened: every frame the new session
  // sends is written, complete (frames dropped on the simulation side while its kernels
  // compile are the renderer's own back-pressure, counted in the session's end).
  // Its 30 s timeout covers a first frame that waits on a rank still compiling its kernels on a
  // machine busy with other tests: "complete" here is about the daemon, not the machine.
  SimRun next(g, "next", 4, 40, 12, {"--frame-timeout", "30"});
  const std::optional<int> rc = next.job->wait_for(90s);
  ASSERT_TRUE(rc.has_value()) << next.log();
  EXPECT_EQ(*rc, 0) << next.log();
  SessionEndLine end;
  ASSERT_TRUE(wait_until([&] { return session_end_line(g.log(), 11, end); }, 20s)) << g.log();
  const std::string id = std::to_string(end.id), sent = std::to_string(end.sent);
  const std::string finished = "session " + id + " finished: " + sent + " frame(s) written, 0 incomplete, 0 failed";
  EXPECT_TRUE(wait_until([&] { return g.log().find(finished) != std::string::npos; }, 20s)) << finished << "\n" << g.log();
  EXPECT_EQ(std::to_string(next.frames().size()), sent);
  for (const std::string& e : next.frames()) {
    const PngReadResult png = read_png(next.renders() + "/" + e);
    ASSERT_TRUE(png.ok()) << png.error;
    EXPECT_EQ(text_of(png.image).count("incomplete"), 0u) << e;
  }
}

// --------------------------------------------------------------------------------------------
// Refusals the simulation hears (the compositor's answers, proto/answer.hpp).

// Lines of `log` holding `what`.
std::vector<std::string> lines_with(const std::string& log, const std::string& what) {
  std::vector<std::string> out;
  std::istringstream in(log);
  for (std::string l; std::getline(in, l);)
    if (l.find(what) != std::string::npos) out.push_back(l);
  return out;
}

// A contact file that names the group's endpoints with another token (a stale one left by an
// earlier compositor on the same port): the simulation is refused, says so once, counts the
// frames, and is sending again once the file names the running group.
TEST(Refusals, AStaleTokenIsNamedOnceCountedAndLeftWhenTheContactFileIsRight) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  ASSERT_TRUE(g.start(2.0, 0));
  const std::string stale = g.dir.file("stale.contact");
  ContactInfo wrong = g.contact;
  wrong.token_hex = proto::to_hex(proto::make_token());
  ASSERT_EQ(write_contact_file(stale, wrong), "");
  SimRun sim(g, "stale", 2, 40, 3000, {}, stale);
  ASSERT_TRUE(wait_until([&] { return sim.log().find("refuses this simulation's frames") != std::string::npos ||
                                      !sim.job->running(); }, 90s))
      << sim.log() << g.log();
  std::this_thread::sleep_for(1500ms);  // some 30 frames refused meanwhile
  EXPECT_TRUE(sim.frames().empty()) << "no frame of a refused session is written";
  const std::vector<std::string> errors = lines_with(sim.log(), "refuses this simulation's frames");
  ASSERT_EQ(errors.size(), 1u) << sim.log();
  EXPECT_NE(errors[0].find("error:"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("the compositor of " + stale), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("session token is not its own"), std::string::npos) << errors[0];

  // The file is right again (a compositor rewrote it): frames come through, complete.
  ASSERT_EQ(write_contact_file(stale, g.contact), "");
  ASSERT_TRUE(wait_until([&] { return count(g.log(), ", complete,") >= 5 || !sim.job->running(); }, 60s))
      << sim.log() << g.log();
  std::ofstream(sim.stop) << "stop\n";
  const std::optional<int> rc = sim.job->wait_for(60s);
  ASSERT_TRUE(rc.has_value()) << sim.log();
  EXPECT_EQ(*rc, 0) << sim.log();
  const std::array<long, 5> f = sim_figures(sim.summary());
  EXPECT_GT(f[4], 10) << "frames refused are counted: " << sim.summary();
  EXPECT_GE(f[2], f[4]) << "and are part of the dropped ones: " << sim.summary();
  EXPECT_NE(sim.log().find("frames are sent to the compositor again"), std::string::npos) << sim.log();
  EXPECT_EQ(lines_with(sim.log(), "refuses this simulation's frames").size(), 1u) << sim.log();
  EXPECT_GE(sim.frames().size(), 5u);
  for (const std::string& e : sim.frames()) EXPECT_TRUE(png_ok(sim.renders() + "/" + e)) << e;
  std::printf("figures: %ld steps, %ld frames rejected (both ranks), %zu written after the contact file was fixed\n",
              f[0], f[4], sim.frames().size());
  std::printf("log: %s\n", errors[0].c_str());
}

// A group that takes one session: a second simulation is refused while the first runs, says
// so once, and gets in (within the retry interval) after the first one ends.
TEST(Refusals, AFullSessionTableIsNamedAndTheSessionGetsInOnceThereIsRoom) {
  Group g;
  ASSERT_TRUE(g.dir.ok());
  ASSERT_TRUE(g.start(2.0, 0, {"--max-sessions", "1"}));
  SimRun first(g, "first", 2, 40, 3000);
  ASSERT_TRUE(wait_until([&] { return first.frames().size() >= 2 || !first.job->running(); }, 90s)) << first.log();
  SimRun second(g, "second", 2, 40, 3000);
  ASSERT_TRUE(wait_until([&] { return second.log().find("refuses this simulation's frames") != std::string::npos ||
                                      !second.job->running(); }, 90s))
      << second.log() << g.log();
  EXPECT_TRUE(second.frames().empty());
  std::ofstream(first.stop) << "stop\n";
  ASSERT_TRUE(first.job->wait_for(60s).has_value()) << first.log();
  ASSERT_TRUE(wait_until([&] { return second.frames().size() >= 3 || !second.job->running(); }, 60s))
      << second.log() << g.log();
  std::ofstream(second.stop) << "stop\n";
  const std::optional<int> rc = second.job->wait_for(60s);
  ASSERT_TRUE(rc.has_value()) << second.log();
  EXPECT_EQ(*rc, 0) << second.log();
  const std::vector<std::string> errors = lines_with(second.log(), "refuses this simulation's frames");
  ASSERT_EQ(errors.size(), 1u) << second.log();
  EXPECT_NE(errors[0].find("session table is full (helio-compositor --max-sessions)"), std::string::npos) << errors[0];
  const std::array<long, 5> f = sim_figures(second.summary());
  EXPECT_GT(f[4], 0) << second.summary();
  std::printf("figures: the second simulation: %ld steps, %ld frames rejected, %zu written once the first ended\n", f[0],
              f[4], second.frames().size());
}

}  // namespace
}  // namespace helio
