#include "bench/loadgen/session_replay.hpp"

#include <filesystem>
#include <optional>

#include "bench/loadgen/png_watch.hpp"
#include "bench/loadgen/rank_sockets.hpp"
#include "compositor/output_paths.hpp"
#include "proto/routing.hpp"

namespace helio::loadgen {
namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

struct Message {
  std::uint32_t from = 0, to = 0;
  std::vector<std::uint8_t> bytes;
};

}  // namespace

ReplayResult replay(const CapturedFrame& frame, const ReplayPlan& plan) {
  ReplayResult out;
  const std::uint32_t n = frame.session.sim_ranks, k = static_cast<std::uint32_t>(plan.endpoints.size());
  std::error_code ec;
  std::filesystem::create_directories(plan.renders, ec);
  PngWatch watch(plan.renders);
  if (!watch.ok()) {
    out.error = "cannot watch " + plan.renders;
    return out;
  }
  RankSockets sockets(plan.endpoints, n, plan.pool == 0 ? n : plan.pool);

  proto::SessionBegin session = frame.session;
  session.session_id = plan.session_id;
  session.simulation_name = plan.simulation_name;
  session.output_folder = ".";
  const proto::EncodeResult begin = proto::encode(session, plan.token);
  if (!begin.ok()) {
    out.error = "session: " + begin.error;
    return out;
  }
  for (std::uint32_t c = 0; c < k; ++c) sockets.send(0, c, begin.bytes);
  const std::string prefix = session.scenes.empty() ? "" : session.scenes[0].prefix;

  std::vector<std::optional<Clock::time_point>> sent(static_cast<std::size_t>(plan.frames));
  const auto png_of = [&](int f) { return frame_file_name(prefix, static_cast<std::uint64_t>(f)); };
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(plan.png_timeout_s));
  std::vector<Message> messages(n + 1);
  const Clock::time_point start = Clock::now();
  std::optional<Clock::time_point> last_png;
  for (int f = 0; f < plan.frames; ++f) {
    if (f >= plan.window && !watch.wait_for(png_of(f - plan.window), limit)) {
      out.error = "frame " + std::to_string(f - plan.window) + " never reached " + plan.renders;
      break;
    }
    FrameTiming t;
    t.png = plan.renders + "/" + png_of(f);
    const Clock::time_point e0 = Clock::now();
    for (std::uint32_t r = 0; r < n; ++r) {
      proto::Tile tile = frame.tiles[r];
      tile.session_id = plan.session_id;
      tile.cycle = static_cast<std::uint64_t>(f);
      proto::EncodeResult e = proto::encode(tile, plan.token);
      if (!e.ok()) {
        out.error = "tile of rank " + std::to_string(r) + ": " + e.error;
        return out;
      }
      messages[r] = {r, proto::compositor_rank_for(tile.order_position, n, k), std::move(e.bytes)};
    }
    proto::FrameOverlay overlay = frame.overlay;
    overlay.session_id = plan.session_id;
    overlay.cycle = static_cast<std::uint64_t>(f);
    proto::EncodeResult e = proto::encode(overlay, plan.token);
    if (!e.ok()) {
      out.error = "overlay: " + e.error;
      return out;
    }
    messages[n] = {0, 0, std::move(e.bytes)};
    const Clock::time_point s0 = Clock::now();
    for (const Message& m : messages) {
      if (!sockets.send(m.from, m.to, m.bytes)) {
        out.error = "ZeroMQ refused a message of rank " + std::to_string(m.from);
        return out;
      }
      t.bytes += m.bytes.size();
    }
    const Clock::time_point s1 = Clock::now();
    t.encode_ms = ms(e0, s0);
    t.send_ms = ms(s0, s1);
    sent[static_cast<std::size_t>(f)] = s1;
    out.frames.push_back(std::move(t));
  }
  for (int f = 0; f < static_cast<int>(out.frames.size()); ++f) {
    const auto at = watch.wait_for(png_of(f), limit);
    if (!at) {
      if (out.error.empty()) out.error = "frame " + std::to_string(f) + " never reached " + plan.renders;
      continue;
    }
    out.frames[static_cast<std::size_t>(f)].latency_ms = ms(*sent[static_cast<std::size_t>(f)], *at);
    last_png = std::max(last_png.value_or(*at), *at);
  }
  if (last_png) out.wall_s = std::chrono::duration<double>(*last_png - start).count();
  proto::SessionEnd end;
  end.session_id = plan.session_id;
  end.last_cycle = out.frames.empty() ? 0 : out.frames.size() - 1;
  end.frames_sent = out.frames.size();
  const proto::EncodeResult eb = proto::encode(end, plan.token);
  for (std::uint32_t c = 0; c < k && eb.ok(); ++c) sockets.send(0, c, eb.bytes);
  out.sockets = sockets.sockets();
  return out;
}

}  // namespace helio::loadgen
