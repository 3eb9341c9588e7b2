// bench-compositor: frame times and bytes through `mpiexec -n K helio-compositor`, for the
// two tree encodings (float32, half). This program plays N simulation ranks over tcp on
// loopback; every rank's tile covers the whole region (the worst case: a view along the
// decomposition's long axis), half transparent, rgba8 on the wire.
//   bench-compositor [--ranks N] [--compositors K] [--size S] [--frames F]
// Prints per encoding: median composite (local reduce + MPI tree), encode and write times
// from the daemon's frame lines, tree bytes into the root, wire bytes per frame, and the
// wall time from the first tile to the last PNG (frames are pipelined).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "compositor/contact_file.hpp"
#include "proto/routing.hpp"
#include "proto/messages.hpp"
#include "proto/pixel_codec.hpp"
#include "proto/token.hpp"
#include "tests/daemon/child_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Figures {
  double composite_ms = 0, encode_ms = 0, write_ms = 0, tree_kib = 0, received_kib = 0, wall_s = 0;
  int frames = 0;
};

Figures run(const std::string& encoding, std::uint32_t n, std::uint32_t k, std::uint32_t size, int frames,
            const std::string& exe_dir, const std::string& work) {
  Figures f;
  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work);
  std::mt19937 rng(static_cast<unsigned>(Clock::now().time_since_epoch().count()));
  const int port = 20000 + static_cast<int>(rng() % 30000);
  helio::testing::Child mpi({MPIEXEC, "-n", std::to_string(k), "--oversubscribe", exe_dir + "/helio-compositor",
                             "--listen", "tcp://127.0.0.1:" + std::to_string(port), "--contact", work + "/contact",
                             "--output-root", work, "--tree-encoding", encoding, "--max-frames", "16",
                             "--verbose"},  // the figures come from the per-frame lines
                            work + "/out.txt", work + "/err.txt");
  const auto until = Clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(work + "/contact") && mpi.running() && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const helio::ContactReadResult c = helio::read_contact_file(work + "/contact");
  if (!c.ok()) {
    std::fprintf(stderr, "compositor did not start: %s\n%s", c.error.c_str(), slurp(work + "/err.txt").c_str());
    return f;
  }
  const helio::proto::SessionToken token = *helio::proto::token_from_hex(c.info.token_hex);

  zmq::context_t ctx;
  std::vector<std::vector<zmq::socket_t>> push(n);
  for (auto& row : push)
    for (const std::string& e : c.info.endpoints) {
      row.emplace_back(ctx, zmq::socket_type::dealer);
      row.back().set(zmq::sockopt::linger, 5000);
      row.back().connect(e);
    }
  helio::proto::SessionBegin s;
  s.session_id = 1;
  s.simulation_name = "bench";
  s.output_folder = ".";
  s.sim_ranks = n;
  s.region_width = s.canvas_width = size;
  s.region_height = s.canvas_height = size;
  helio::proto::SceneInfo scene;
  scene.prefix = "f_";
  s.scenes = {scene};
  for (std::uint32_t comp = 0; comp < k; ++comp)
    push[0][comp].send(zmq::buffer(helio::proto::encode(s, token).bytes), zmq::send_flags::none);

  // One payload per rank (a smooth ramp differing by rank), reused for every frame.
  std::vector<std::vector<std::uint8_t>> pixels(n);
  for (std::uint32_t r = 0; r < n; ++r) {
    std::vector<float> rgba(4 * std::size_t{size} * size);
    for (std::size_t i = 0; i < rgba.size() / 4; ++i) {
      const float a = 0.5f, v = static_cast<float>((i + r * 97) % size) / static_cast<float>(size);
      rgba[4 * i + 0] = a * v;
      rgba[4 * i + 1] = a * (1 - v);
      rgba[4 * i + 2] = a * 0.5f;
      rgba[4 * i + 3] = a;
    }
    helio::proto::encode_pixels(rgba.data(), rgba.size() / 4, helio::proto::PixelEncoding::rgba8, pixels[r]);
  }
  const auto t0 = Clock::now();
  for (int frame = 0; frame < frames; ++frame) {
    for (std::uint32_t r = 0; r < n; ++r) {
      helio::proto::Tile t;
      t.session_id = 1;
      t.cycle = static_cast<std::uint64_t>(frame);
      t.sim_rank = r;
      t.order_position = r;
      t.canvas_width = t.canvas_height = size;
      t.box = {0, 0, size, size};
      t.pixels = pixels[r];
      push[r][helio::proto::compositor_rank_for(r, n, k)].send(zmq::buffer(helio::proto::encode(t, token).bytes),
                                                        zmq::send_flags::none);
    }
    helio::proto::FrameOverlay o;
    o.session_id = 1;
    o.cycle = static_cast<std::uint64_t>(frame);
    push[0][0].send(zmq::buffer(helio::proto::encode(o, token).bytes), zmq::send_flags::none);
  }
  char last[64];
  std::snprintf(last, sizeof last, "/bench/renders/f_%08d.png", frames - 1);
  while (!std::filesystem::exists(work + last) && Clock::now() - t0 < std::chrono::seconds(300))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  f.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  ::kill(static_cast<pid_t>(c.info.pid), SIGTERM);
  mpi.wait_for(std::chrono::seconds(30));

  std::vector<double> comp, enc, wr, tree, recv;
  std::istringstream log(slurp(work + "/err.txt"));
  for (std::string line; std::getline(log, line);) {
    const auto at = line.find("received ");
    if (line.find("frame cycle") == std::string::npos || at == std::string::npos) continue;
    double rk = 0, tk = 0, cm = 0, em = 0, wm = 0;
    if (std::sscanf(line.c_str() + at, "received %lf KiB, tree %lf KiB, composite %lf ms, encode %lf ms, write %lf ms",
                    &rk, &tk, &cm, &em, &wm) == 5) {
      recv.push_back(rk);
      tree.push_back(tk);
      comp.push_back(cm);
      enc.push_back(em);
      wr.push_back(wm);
    }
  }
  f.frames = static_cast<int>(comp.size());
  f.composite_ms = median(comp);
  f.encode_ms = median(enc);
  f.write_ms = median(wr);
  f.tree_kib = median(tree);
  f.received_kib = median(recv);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t n = 8, k = 2, size = 512;
  int frames = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const long v = std::atol(argv[i + 1]);
    if (v < 1) {
      std::fprintf(stderr, "bench-compositor: %s needs a positive number\n", a.c_str());
      return 2;
    }
    if (a == "--ranks") n = static_cast<std::uint32_t>(v);
    else if (a == "--compositors") k = static_cast<std::uint32_t>(v);
    else if (a == "--size") size = static_cast<std::uint32_t>(v);
    else if (a == "--frames") frames = static_cast<int>(v);
    else {
      std::fprintf(stderr, "bench-compositor: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const std::string exe_dir = std::filesystem::canonical("/proc/self/exe").parent_path().string();
  const std::string work = std::filesystem::temp_directory_path().string() + "/bench-compositor-" + std::to_string(::getpid());
  std::printf("%u simulation ranks -> %u compositor ranks, %ux%u region, %d frames, rgba8 tiles covering the region\n",
              n, k, size, size, frames);
  std::printf("%-8s %8s %12s %12s %10s %10s %10s %12s\n", "tree", "frames", "wire KiB/fr", "tree KiB/fr",
              "composite", "encode", "write", "wall fr/s");
  for (const char* enc : {"float32", "half"}) {
    const Figures f = run(enc, n, k, size, frames, exe_dir, work);
    std::printf("%-8s %8d %12.1f %12.1f %8.2f ms %7.2f ms %7.2f ms %12.1f\n", enc, f.frames, f.received_kib,
                f.tree_kib, f.composite_ms, f.encode_ms, f.write_ms, f.wall_s > 0 ? frames / f.wall_s : 0.0);
  }
  std::filesystem::remove_all(work);
  return 0;
}
