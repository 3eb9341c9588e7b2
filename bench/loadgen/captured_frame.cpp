#include "bench/loadgen/captured_frame.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <variant>

#include "examples/analytic_source.hpp"
#include "examples/demo_layout.hpp"
#include "examples/problem.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/renderer.hpp"
#include "tests/mpi/collecting_sink.hpp"

namespace helio::loadgen {
namespace {

constexpr std::uint8_t kCacheTokenByte = 0x5c;

proto::SessionToken cache_token() {
  proto::SessionToken t;
  t.fill(kCacheTokenByte);
  return t;
}

// Sorts decoded messages into the frame; the first problem found wins.
std::string take(proto::DecodeResult&& r, CapturedFrame& f) {
  if (auto* e = std::get_if<proto::DecodeError>(&r)) return std::string(proto::to_string(e->kind)) + ": " + e->message;
  if (auto* s = std::get_if<proto::SessionBegin>(&r)) f.session = std::move(*s);
  else if (auto* t = std::get_if<proto::Tile>(&r)) f.tiles.push_back(std::move(*t));
  else if (auto* o = std::get_if<proto::FrameOverlay>(&r)) f.overlay = std::move(*o);
  return {};
}

std::string check_complete(CapturedFrame& f) {
  if (f.session.sim_ranks == 0 || f.tiles.size() != f.session.sim_ranks)
    return "expected one tile per rank, got " + std::to_string(f.tiles.size()) + " for " +
           std::to_string(f.session.sim_ranks) + " ranks";
  std::sort(f.tiles.begin(), f.tiles.end(), [](const auto& a, const auto& b) { return a.sim_rank < b.sim_rank; });
  for (std::uint32_t r = 0; r < f.tiles.size(); ++r)
    if (f.tiles[r].sim_rank != r) return "sim rank " + std::to_string(r) + " has no tile";
  return {};
}

}  // namespace

CaptureResult capture_frame(const Config& config, const demo::DemoOptions& demo_options, int ranks) {
  CaptureResult out;
  demo::DemoOptions options = demo_options;
  options.decomposition.clear();  // the emulated rank count decides the split
  const demo::Layout layout = demo::choose_layout(config.simulation.grid, options, ranks);
  if (layout.error) {
    out.error = layout.error->key + ": " + layout.error->message;
    return out;
  }
  const MetricBuild mb = make_metric_geometry(config.simulation.grid);
  if (mb.error) {
    out.error = mb.error->key + ": " + mb.error->message;
    return out;
  }
  demo::ProblemSetup setup;
  setup.grid = mb.geometry;
  setup.species = options.species;
  setup.seed = static_cast<std::uint64_t>(options.seed);
  setup.front_speed = options.front_speed;
  const std::unique_ptr<demo::Problem> problem = demo::make_problem(options.problem, setup);
  demo::AnalyticSource source(*problem, mb.geometry, config.simulation.engine, options.species);
  source.set_time(0.0);

  Config one = config;
  one.render.scenes.resize(1);  // one scene: a frame is one PNG
  auto sink = std::make_shared<test::CollectingSink>(1);
  RendererOptions ro;
  ro.sink = sink;
  ro.output_folder = ".";
  std::mutex log_mutex;
  std::string problems;
  ro.log = [&](Severity s, const std::string& m) {
    if (s == Severity::info) return;
    std::lock_guard lock(log_mutex);
    problems += (problems.empty() ? "" : "; ") + m;
  };
  const auto t0 = std::chrono::steady_clock::now();
  {
    Renderer r(one, layout.boxes, MPI_COMM_SELF, ro);
    if (!r.active()) {
      out.error = "the renderer is inactive: " + problems;
      return out;
    }
    if (!r.due(0, 0.0)) {
      out.error = "step 0 is not due: set [render] interval = 1";
      return out;
    }
    r.render(0, 0.0, source);
    r.finish();
  }
  out.frame.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& [rank, bytes] : sink->sent) {
    if (std::string e = take(proto::decode(bytes, sink->tok), out.frame); !e.empty()) {
      out.error = "renderer message: " + e;
      return out;
    }
  }
  if (std::string e = check_complete(out.frame); !e.empty()) out.error = e + (problems.empty() ? "" : " (" + problems + ")");
  return out;
}

std::string save_frame(const CapturedFrame& f, const std::string& path) {
  const proto::SessionToken token = cache_token();
  std::vector<std::uint8_t> file;
  const auto put = [&](const proto::EncodeResult& e) {
    if (!e.ok()) return false;
    for (int i = 0; i < 8; ++i) file.push_back(static_cast<std::uint8_t>(std::uint64_t{e.bytes.size()} >> (8 * i)));
    file.insert(file.end(), e.bytes.begin(), e.bytes.end());
    return true;
  };
  bool ok = put(proto::encode(f.session, token));
  for (const proto::Tile& t : f.tiles) ok = ok && put(proto::encode(t, token));
  ok = ok && put(proto::encode(f.overlay, token));
  if (!ok) return path + ": a captured message does not encode";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o.write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
    if (!o) return "cannot write " + tmp;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return "cannot rename " + tmp + " to " + path;
  return {};
}

CaptureResult load_frame(const std::string& path) {
  CaptureResult out;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.error = "cannot open " + path;
    return out;
  }
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const proto::SessionToken token = cache_token();
  for (std::size_t at = 0; at < file.size();) {
    if (file.size() - at < 8) {
      out.error = path + ": truncated at byte " + std::to_string(at);
      return out;
    }
    std::uint64_t n = 0;
    for (int i = 0; i < 8; ++i) n |= std::uint64_t{file[at + i]} << (8 * i);
    at += 8;
    if (n > file.size() - at) {
      out.error = path + ": truncated at byte " + std::to_string(at);
      return out;
    }
    const std::span<const std::uint8_t> msg(file.data() + at, static_cast<std::size_t>(n));
    if (std::string e = take(proto::decode(msg, token), out.frame); !e.empty()) {
      out.error = path + ": " + e;
      return out;
    }
    at += static_cast<std::size_t>(n);
  }
  if (std::string e = check_complete(out.frame); !e.empty()) out.error = path + ": " + e;
  return out;
}

}  // namespace helio::loadgen
