// helio-compositor: the MPI compositing daemon (see compositor/daemon.hpp).
//   mpirun -n K helio-compositor --listen tcp://127.0.0.1:5700 [--tap tcp://127.0.0.1:5701] ...
//   helio-compositor --keygen DIR [--force]     CURVE keys for it and its simulations (no MPI)
// Stop it with SIGINT or SIGTERM sent to any rank (the root's pid is in the contact file): the
// group writes the frames in flight and exits 0. A second signal exits at once.
#include <mpi.h>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include <zmq.hpp>

#include "compositor/curve_keygen.hpp"
#include "compositor/daemon.hpp"

namespace {

constexpr const char* kUsage =
    "usage: mpirun -n K helio-compositor [options]\n"
    "       helio-compositor --keygen DIR [--force]\n"
    "  --listen ENDPOINT      rank c binds ENDPOINT's port + c (default tcp://127.0.0.1:5700)\n"
    "  --tap ENDPOINT         publish every finished frame on this PUB endpoint (root)\n"
    "  --frame-timeout S      write a frame as incomplete S seconds after its first tile\n"
    "                         (default: the timeout each simulation session asks for)\n"
    "  --contact PATH         where root writes the contact file (default ./compositor.contact)\n"
    "  --output-root DIR      confine every session's output folder to DIR\n"
    "  --curve-secret FILE    encrypt and authenticate with CURVE: the server.key that\n"
    "                         --keygen wrote (the simulations get client.key, server.pub)\n"
    "  --insecure             allow non-loopback addresses without CURVE\n"
    "  --verbose              a log line per written frame (default: a session's first frame,\n"
    "                         the incomplete or early ones, and a summary every 10 s)\n"
    "  --max-frames N         frames in flight per session before its oldest is written as\n"
    "                         is (default: no count; --max-fragment-mib bounds the memory)\n"
    "  --max-sessions N       open sessions; more are refused (default 16)\n"
    "  --max-fragment-mib N   decoded tiles held per rank, a quarter of it for sessions not\n"
    "                         yet begun; beyond it the biggest session's oldest frame is\n"
    "                         written early (default: an eighth of this machine's memory,\n"
    "                         256 to 4096)\n"
    "  --queue N              messages ZeroMQ queues per connection (default 1000)\n"
    "  --writers N            PNG writer threads on the root (default 2)\n"
    "  --png-threads N        threads deflating one frame's strips (default 4; 1: one stream)\n"
    "  --writer-queue N       frames queued for the writers (default 4)\n"
    "  --tree-encoding E      float32 (default) or half: pixels between compositor ranks\n"
    "  --max-message-mib N    drop larger incoming messages (default 1024); a tile longer\n"
    "                         than its session's largest legal tile is refused anyway\n"
    "  --keygen DIR           write DIR/server.key, server.pub, client.key (mode 0600) and exit;\n"
    "                         --force replaces existing ones\n"
    "  --version, --help\n";

struct Parsed {
  helio::CompositorOptions options;
  int exit_code = -1;  // >= 0: exit now with it
  std::string message;
};

template <class T>
bool parse_number(const char* s, T& out) {
  const char* end = s + std::strlen(s);
  auto r = std::from_chars(s, end, out);
  return r.ec == std::errc() && r.ptr == end && s != end;
}

Parsed parse(int argc, char** argv) {
  Parsed p;
  p.options.max_fragment_bytes = helio::default_fragment_bytes();  // --max-fragment-mib overrides it
  auto usage_error = [&](const std::string& why) {
    p.exit_code = 2;
    p.message = "helio-compositor: " + why + "\n" + kUsage;
    return p;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      p.exit_code = 0;
      p.message = kUsage;
      return p;
    }
    if (flag == "--version") {
      p.exit_code = 0;
      p.message = "helio-compositor 0.1.0\n";
      return p;
    }
    if (flag == "--insecure") {
      p.options.insecure = true;
      continue;
    }
    if (flag == "--verbose") {
      p.options.verbose = true;
      continue;
    }
    static const char* kWithValue[] = {"--listen", "--tap", "--frame-timeout", "--contact", "--output-root",
                                       "--max-frames", "--writers", "--png-threads", "--writer-queue", "--tree-encoding",
                                       "--max-message-mib", "--curve-secret", "--max-sessions",
                                       "--max-fragment-mib", "--queue"};
    bool known = false;
    for (const char* k : kWithValue) known = known || flag == k;
    if (!known) return usage_error("unknown option " + flag);
    if (i + 1 >= argc) return usage_error(flag + " needs a value");
    const char* v = argv[++i];
    helio::CompositorOptions& o = p.options;
    if (flag == "--listen") {
      o.listen = v;
    } else if (flag == "--tap") {
      o.tap = v;
    } else if (flag == "--contact") {
      o.contact_path = v;
    } else if (flag == "--output-root") {
      o.output_root = v;
    } else if (flag == "--curve-secret") {
      const helio::CurveServerLoad keys = helio::load_curve_server_keys(v);
      if (!keys.ok()) return usage_error("--curve-secret: " + keys.error);
      o.curve = keys.keys;
    } else if (flag == "--frame-timeout") {
      double s = 0;
      if (!parse_number(v, s)) return usage_error("--frame-timeout: expected seconds, got \"" + std::string(v) + "\"");
      o.frame_timeout_s = s;
    } else if (flag == "--tree-encoding") {
      if (!std::strcmp(v, "float32")) o.tree_encoding = helio::TreeEncoding::float32;
      else if (!std::strcmp(v, "half")) o.tree_encoding = helio::TreeEncoding::half;
      else return usage_error("--tree-encoding: expected float32 or half, got \"" + std::string(v) + "\"");
    } else {
      long n = 0;
      if (!parse_number(v, n) || n < 1)
        return usage_error(flag + ": expected a whole number of at least 1, got \"" + std::string(v) + "\"");
      if (flag == "--max-frames") o.max_frames_in_flight = static_cast<std::size_t>(n);
      else if (flag == "--writers") o.writer_threads = static_cast<int>(std::min(n, 64L));
      else if (flag == "--png-threads") o.png_threads = static_cast<int>(std::min(n, 64L));
      else if (flag == "--writer-queue") o.writer_queue = static_cast<std::size_t>(n);
      else if (flag == "--max-sessions") o.max_sessions = static_cast<std::size_t>(n);
      else if (flag == "--max-fragment-mib") o.max_fragment_bytes = static_cast<std::uint64_t>(std::min(n, 1L << 30)) << 20;
      else if (flag == "--queue") o.receive_queue = static_cast<int>(std::min(n, 1L << 24));
      else o.max_message_bytes = static_cast<std::size_t>(std::min(n, 1L << 20)) << 20;
    }
  }
  if (std::string e = helio::check_options(p.options); !e.empty()) return usage_error(e);
  return p;
}

// --keygen DIR [--force]: returns the exit code, or -1 when the command line is not a keygen.
int keygen(int argc, char** argv) {
  int at = 0;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--keygen")) at = i;
  if (at == 0) return -1;
  if (at + 1 >= argc) {
    std::fprintf(stderr, "helio-compositor: --keygen needs a folder\n%s", kUsage);
    return 2;
  }
  const std::string dir = argv[at + 1];
  bool force = false;
  for (int i = 1; i < argc; ++i) {
    if (i == at || i == at + 1) continue;
    if (std::strcmp(argv[i], "--force") != 0) {
      std::fprintf(stderr, "helio-compositor: --keygen takes a folder and --force only, not %s\n", argv[i]);
      return 2;
    }
    force = true;
  }
  const helio::KeygenResult r = helio::write_curve_keys(dir, force);
  if (!r.ok()) {
    std::fprintf(stderr, "helio-compositor: --keygen: %s\n", r.error.c_str());
    return 1;
  }
  for (const std::string& p : r.written) std::printf("wrote %s (mode 0600)\n", p.c_str());
  std::printf("compositor:  helio-compositor --curve-secret %s/%s ...\n"
              "simulation:  [render.compositor] client_key = \"%s/%s\", server_key = \"%s/%s\"\n",
              dir.c_str(), helio::kServerKeyFile, dir.c_str(), helio::kClientKeyFile, dir.c_str(),
              helio::kServerPublicFile);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Key generation needs no MPI: it runs as a plain command.
  if (const int rc = keygen(argc, argv); rc >= 0) return rc;

  // Signals go to one waiting thread, not to whichever thread (MPI's, ZeroMQ's, a writer)
  // happens to run: blocked here, before any thread exists, so every thread inherits it.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  // A file-size limit (ulimit -f) must fail the frame that crosses it (EFBIG, logged), not
  // kill the daemon with every frame in flight.
  ::signal(SIGXFSZ, SIG_IGN);
  // Static: the detached waiter may outlive main's frame while the process exits.
  static std::atomic<bool> stop{false};
  std::thread([signals] {
    for (int count = 0;; ++count) {
      int sig = 0;
      if (sigwait(&signals, &sig) != 0) continue;
      if (count > 0) std::_Exit(1);  // asked twice: leave without writing
      std::fprintf(stderr, "helio-compositor: %s received, writing the frames in flight\n",
                   sig == SIGINT ? "SIGINT" : "SIGTERM");
      stop = true;
    }
  }).detach();

  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const Parsed p = parse(argc, argv);
  if (p.exit_code >= 0) {
    if (rank == 0) std::fputs(p.message.c_str(), p.exit_code == 0 ? stdout : stderr);
    MPI_Finalize();
    return p.exit_code;
  }
  int rc = 1;
  {
    zmq::context_t context;
    rc = helio::run_compositor(p.options, MPI_COMM_WORLD, context, stop);
  }
  MPI_Finalize();
  return rc;
}
