// helio-loadgen: one process that plays N simulation ranks against a running compositor group.
//   helio-loadgen CONFIG.toml --contact FILE --output-root DIR [options]
// For each N of --ranks, the global grid of CONFIG (a helio-demo configuration) is split into
// N blocks, rendered once by the real Renderer (kept in --cache), and the frame is replayed
// --frames times through ZeroMQ as N ranks, each with its own connection, sim rank and order
// position. Every written PNG is compared with the one-rank frame (N = 1 runs first). Prints
// one CSV row per N; --frames-csv adds one row per frame.
#include <mpi.h>
#include <sys/types.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/loadgen/captured_frame.hpp"
#include "bench/loadgen/frame_log.hpp"
#include "bench/loadgen/local_costs.hpp"
#include "bench/loadgen/session_replay.hpp"
#include "bench/loadgen/wire_stats.hpp"
#include "bench/proc_memory.hpp"
#include "compositor/output_paths.hpp"
#include "compositor/png_reader.hpp"
#include "examples/demo_options.hpp"
#include "proto/contact.hpp"
#include "proto/token.hpp"
#include "sim_side/config/config.hpp"

namespace {

using namespace helio;

constexpr const char* kUsage =
    "usage: helio-loadgen CONFIG.toml --contact FILE --output-root DIR [options]\n"
    "  --contact FILE        the compositor group's contact file (endpoints, token, root pid)\n"
    "  --output-root DIR     the compositor's --output-root (where the PNGs appear)\n"
    "  --ranks LIST          emulated simulation ranks, comma separated (default 1,8,64)\n"
    "  --frames F            frames per N after one warm-up frame (default 6)\n"
    "  --window W            frames in flight: frame f is sent once frame f - W is on disk (default 1)\n"
    "  --pool S              sockets per compositor rank (default 0: one per emulated rank)\n"
    "  --size S              image width and height (default: the configuration's)\n"
    "  --wire rgba8|rgba16f  wire pixels (default: the configuration's)\n"
    "  --cache DIR           keep rendered frames here, one file per configuration and N\n"
    "  --compositor-log FILE the compositor's stderr, for its per-frame composite times\n"
    "  --frames-csv FILE     append one row per frame\n"
    "  --tag TEXT            first column of every row (default: \"scale\")\n"
    "  --max-lsb L           exit 1 when a frame differs from the one-rank frame by more (default 1)\n";

struct Args {
  std::string config, contact, output_root, cache, log, frames_csv, tag = "scale", wire;
  std::vector<int> ranks{1, 8, 64};
  int frames = 6, window = 1, size = 0, max_lsb = 1;
  std::uint32_t pool = 0;
  std::string error;
};

bool to_int(const std::string& s, int& out, int lo) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < lo || v > (1 << 24)) return false;
  out = static_cast<int>(v);
  return true;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc && a.error.empty(); ++i) {
    const std::string s = argv[i];
    if (s == "-h" || s == "--help") {
      a.error = "help";
      break;
    }
    if (s.rfind("--", 0) != 0) {
      if (!a.config.empty()) a.error = "more than one configuration file given";
      a.config = s;
      continue;
    }
    if (i + 1 >= argc) {
      a.error = s + " needs a value";
      break;
    }
    const std::string v = argv[++i];
    int n = 0;
    const auto number = [&](int& dst, int lo) {
      if (!to_int(v, dst, lo)) a.error = s + ": expected a whole number >= " + std::to_string(lo) + ", got \"" + v + "\"";
    };
    if (s == "--contact") a.contact = v;
    else if (s == "--output-root") a.output_root = v;
    else if (s == "--cache") a.cache = v;
    else if (s == "--compositor-log") a.log = v;
    else if (s == "--frames-csv") a.frames_csv = v;
    else if (s == "--tag") a.tag = v;
    else if (s == "--frames") number(a.frames, 1);
    else if (s == "--window") number(a.window, 1);
    else if (s == "--size") number(a.size, 8);
    else if (s == "--max-lsb") number(a.max_lsb, 0);
    else if (s == "--pool") {
      number(n, 0);
      a.pool = static_cast<std::uint32_t>(n);
    } else if (s == "--wire") {
      if (v != "rgba8" && v != "rgba16f") a.error = "--wire: expected rgba8 or rgba16f, got \"" + v + "\"";
      a.wire = v;
    } else if (s == "--ranks") {
      a.ranks.clear();
      std::stringstream ss(v);
      for (std::string item; std::getline(ss, item, ',');) {
        if (!to_int(item, n, 1)) {
          a.error = "--ranks: \"" + item + "\" is not a whole number >= 1";
          break;
        }
        a.ranks.push_back(n);
      }
    } else {
      a.error = "unknown option " + s;
    }
  }
  if (a.error.empty() && a.config.empty()) a.error = "no configuration file given";
  if (a.error.empty() && (a.contact.empty() || a.output_root.empty())) a.error = "--contact and --output-root are required";
  return a;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

int max_difference(const DecodedPng& a, const DecodedPng& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) return 256;
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(int{a.pixels[i]} - int{b.pixels[i]}));
  return worst;
}

// The captured frame for N ranks: from the cache when there, else rendered (and cached).
loadgen::CaptureResult frame_for(const Args& a, const Config& cfg, const demo::DemoOptions& demo, int n,
                                 const std::string& config_text) {
  std::string path;
  if (!a.cache.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.cache, ec);
    char key[64];
    std::snprintf(key, sizeof key, "%016zx", std::hash<std::string>{}(config_text + "|" + std::to_string(cfg.render.width) +
                                                                       "|" + a.wire + "|v2"));
    path = a.cache + "/frame-" + key + "-n" + std::to_string(n) + ".bin";
    if (std::filesystem::exists(path)) {
      loadgen::CaptureResult c = loadgen::load_frame(path);
      if (c.ok()) return c;
      std::fprintf(stderr, "helio-loadgen: ignoring the cache: %s\n", c.error.c_str());
    }
  }
  loadgen::CaptureResult c = loadgen::capture_frame(cfg, demo, n);
  if (c.ok() && !path.empty())
    if (std::string e = loadgen::save_frame(c.frame, path); !e.empty()) std::fprintf(stderr, "helio-loadgen: %s\n", e.c_str());
  return c;
}

int run(const Args& a) {
  LoadResult loaded = load_config_file(a.config);
  for (const Diagnostic& d : loaded.diagnostics)
    if (d.severity == Severity::error) {
      std::fprintf(stderr, "%s\n", format(d, a.config).c_str());
      return 2;
    }
  Config cfg = loaded.config;
  if (a.size > 0) cfg.render.width = cfg.render.height = a.size;
  if (!a.wire.empty()) cfg.render.wire = a.wire == "rgba16f" ? WireFormat::rgba16f : WireFormat::rgba8;
  const demo::DemoLoad demo = demo::load_demo_file(a.config, cfg.simulation);
  if (!demo.ok()) {
    for (const Diagnostic& d : demo.diagnostics) std::fprintf(stderr, "%s\n", format(d, a.config).c_str());
    return 2;
  }
  const proto::ContactReadResult contact = proto::read_contact_file(a.contact);
  const auto token = contact.ok() ? proto::token_from_hex(contact.info.token_hex) : std::nullopt;
  if (!contact.ok() || !token) {
    std::fprintf(stderr, "helio-loadgen: %s\n", contact.ok() ? "the contact file's token is not 64 hex digits" : contact.error.c_str());
    return 2;
  }
  const int k = static_cast<int>(contact.info.endpoints.size());
  const pid_t root_pid = static_cast<pid_t>(contact.info.pid);
  std::vector<int> ranks = a.ranks;
  if (std::find(ranks.begin(), ranks.end(), 1) == ranks.end()) ranks.insert(ranks.begin(), 1);
  std::stable_partition(ranks.begin(), ranks.end(), [](int n) { return n == 1; });
  const std::string config_text = slurp(a.config);

  std::FILE* frames_csv = a.frames_csv.empty() ? nullptr : std::fopen(a.frames_csv.c_str(), "a");
  if (frames_csv && std::ftell(frames_csv) == 0)
    std::fprintf(frames_csv, "tag,compositors,ranks,frame,encode_ms,send_ms,latency_ms,composite_ms,received_kib,tree_kib,max_lsb\n");
  std::printf("tag,compositors,ranks,window,frames,width,height,wire,render_s,sockets,tiles,empty_tiles,span_tiles,wire_bytes,"
              "box_px,active_px,runs,active8_px,runs8,rows,row_runs,rgba8_bytes,icet8_bytes,icet_float_bytes,spans8_bytes,"
              "spans16f_bytes,composite_ms,"
              "latency_ms,send_ms,encode_png_ms,received_kib,tree_kib,frames_per_s,max_lsb,root_base_kib,root_peak_kib,"
              "frames_ok,local_encode_ms,local_decode_ms,local_fold_ms,local_over_ms,local_header_us,frame_px\n");
  std::fflush(stdout);
  DecodedPng reference;
  int worst_overall = 0;
  std::mt19937_64 rng(std::random_device{}());
  for (int n : ranks) {
    loadgen::CaptureResult c = frame_for(a, cfg, demo.options, n, config_text);
    if (!c.ok()) {
      std::fprintf(stderr, "helio-loadgen: N = %d: %s\n", n, c.error.c_str());
      return 1;
    }
    const loadgen::WireStats w = loadgen::wire_stats(c.frame.tiles);
    const loadgen::LocalCosts local = loadgen::local_costs(c.frame);
    loadgen::ReplayPlan plan;
    plan.endpoints = contact.info.endpoints;
    plan.token = *token;
    plan.session_id = rng() | 1;
    plan.simulation_name = a.tag + "-k" + std::to_string(k) + "-n" + std::to_string(n);
    const RendersFolder folder = renders_folder(a.output_root, ".", plan.simulation_name);
    if (!folder.ok()) {
      std::fprintf(stderr, "helio-loadgen: %s\n", folder.error.c_str());
      return 2;
    }
    plan.renders = folder.path;
    std::error_code ec;
    std::filesystem::remove_all(plan.renders, ec);  // frames of an earlier run would be taken as this one's
    plan.frames = a.frames + 1;  // frame 0 warms the connections up and is left out of the figures
    plan.window = a.window;
    plan.pool = a.pool;
    const bench::ProcMemory root_before = bench::proc_memory(root_pid);
    const bool reset = bench::reset_peak(root_pid);
    const loadgen::ReplayResult r = loadgen::replay(c.frame, plan);
    const bench::ProcMemory root_mem = bench::proc_memory(root_pid);
    if (!r.ok()) {
      std::fprintf(stderr, "helio-loadgen: N = %d: %s\n", n, r.error.c_str());
      return 1;
    }
    // The compositor logs a frame after its PNG is renamed into place: give the lines a moment.
    std::map<std::string, loadgen::FrameLine> lines;
    for (int tries = 0; !a.log.empty() && tries < 200; ++tries) {
      lines = loadgen::frame_lines(slurp(a.log));
      if (lines.count(r.frames.back().png)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    std::vector<double> composite, latency, send, encode_png, received, tree;
    int worst = 0, ok_frames = 0;
    for (std::size_t f = 0; f < r.frames.size(); ++f) {
      const loadgen::FrameTiming& t = r.frames[f];
      const PngReadResult png = read_png(t.png);
      int diff = 256;
      if (png.ok()) {
        if (reference.pixels.empty()) reference = png.image;
        diff = max_difference(png.image, reference);
      }
      const auto line = lines.find(t.png);
      const bool complete = line != lines.end() && line->second.complete;
      ok_frames += png.ok() && (a.log.empty() || complete) && diff <= a.max_lsb;
      worst = std::max(worst, diff);
      if (frames_csv)
        std::fprintf(frames_csv, "%s,%d,%d,%zu,%.3f,%.3f,%.3f,%.3f,%.1f,%.1f,%d\n", a.tag.c_str(), k, n, f, t.encode_ms,
                     t.send_ms, t.latency_ms, line != lines.end() ? line->second.composite_ms : -1.0,
                     line != lines.end() ? line->second.received_kib : -1.0, line != lines.end() ? line->second.tree_kib : -1.0,
                     diff);
      if (f == 0) continue;  // the warm-up frame
      latency.push_back(t.latency_ms);
      send.push_back(t.send_ms);
      if (line != lines.end()) {
        composite.push_back(line->second.composite_ms);
        encode_png.push_back(line->second.encode_ms);
        received.push_back(line->second.received_kib);
        tree.push_back(line->second.tree_kib);
      }
    }
    worst_overall = std::max(worst_overall, worst);
    const double fps = r.frames.size() > 1 && r.wall_s > 0 ? static_cast<double>(r.frames.size()) / r.wall_s : 0;
    const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
    std::printf("%s,%d,%d,%d,%d,%d,%d,%s,%.2f,%zu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,"
                "%.3f,%.3f,%.3f,%.3f,"
                "%.1f,%.1f,%.2f,%d,%lld,%lld,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%llu\n",
                a.tag.c_str(), k, n, a.window, a.frames, cfg.render.width, cfg.render.height,
                cfg.render.wire == WireFormat::rgba16f ? "rgba16f" : "rgba8", c.frame.render_s, r.sockets, u(w.tiles),
                u(w.empty_tiles), u(w.span_tiles), u(r.frames.empty() ? 0 : r.frames.back().bytes), u(w.box_pixels), u(w.active), u(w.runs),
                u(w.active8), u(w.runs8), u(w.rows), u(w.row_runs), u(w.rgba8_bytes()), u(w.icet8_bytes()),
                u(w.icet_float_bytes()), u(w.spans_bytes(4)), u(w.spans_bytes(8)),
                median(composite), median(latency), median(send), median(encode_png), median(received), median(tree), fps,
                worst, static_cast<long long>(root_before.rss_kib), reset ? static_cast<long long>(root_mem.peak_kib) : -1LL,
                ok_frames, local.encode_ms, local.decode_ms, local.fold_ms, local.over_ms, local.header_us, u(local.frame_px));
    std::fflush(stdout);
    std::fprintf(stderr, "helio-loadgen: K = %d, N = %d: %zu frames, composite %.2f ms, latency %.2f ms, max %d LSB from the one-rank frame\n",
                 k, n, r.frames.size(), median(composite), median(latency), worst);
  }
  if (frames_csv) std::fclose(frames_csv);
  if (worst_overall > a.max_lsb) {
    std::fprintf(stderr, "helio-loadgen: a frame differs from the one-rank frame by %d LSB (allowed %d)\n", worst_overall,
                 a.max_lsb);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  if (!a.error.empty()) {
    if (a.error != "help") std::fprintf(stderr, "helio-loadgen: %s\n", a.error.c_str());
    std::fputs(kUsage, a.error == "help" ? stdout : stderr);
    return a.error == "help" ? 0 : 2;
  }
  MPI_Init(&argc, &argv);
  const int rc = run(a);
  MPI_Finalize();
  return rc;
}
