#include "bench/loadgen/local_costs.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

#include "compositor/ordered_reduce.hpp"
#include "compositor/over.hpp"
#include "compositor/tile_decode.hpp"

namespace helio::loadgen {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace

LocalCosts local_costs(const CapturedFrame& frame, int repeats) {
  LocalCosts best;
  best.encode_ms = best.decode_ms = best.fold_ms = best.over_ms = best.header_us = std::numeric_limits<double>::max();
  proto::SessionToken token{};
  for (int rep = 0; rep < repeats; ++rep) {
    auto t0 = Clock::now();
    std::vector<std::vector<std::uint8_t>> wire;
    for (const proto::Tile& t : frame.tiles) wire.push_back(proto::encode(t, token).bytes);
    best.encode_ms = std::min(best.encode_ms, ms_since(t0));

    t0 = Clock::now();
    std::vector<std::pair<std::uint32_t, FloatTile>> decoded;
    for (const auto& bytes : wire) {
      proto::DecodeResult r = proto::decode(bytes, token);
      if (auto* t = std::get_if<proto::Tile>(&r)) decoded.emplace_back(t->order_position, to_float_tile(*t).tile);
    }
    best.decode_ms = std::min(best.decode_ms, ms_since(t0));

    std::sort(decoded.begin(), decoded.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<FloatTile> run;
    for (auto& d : decoded) run.push_back(std::move(d.second));
    t0 = Clock::now();
    FloatTile folded = ordered_reduce(std::move(run));
    best.fold_ms = std::min(best.fold_ms, ms_since(t0));
    best.frame_px = folded.box.area();

    const FloatTile peer = folded;
    t0 = Clock::now();
    FloatTile joined = over(std::move(folded), FloatTile(peer));
    best.over_ms = std::min(best.over_ms, ms_since(t0));

    proto::Tile empty = frame.tiles.front();
    empty.box = {};
    empty.pixels.clear();
    const std::vector<std::uint8_t> header = proto::encode(empty, token).bytes;
    constexpr int kHeaders = 2000;
    t0 = Clock::now();
    for (int i = 0; i < kHeaders; ++i) {
      proto::DecodeResult r = proto::decode(header, token);
      if (auto* t = std::get_if<proto::Tile>(&r)) (void)to_float_tile(*t);
    }
    best.header_us = std::min(best.header_us, 1e3 * ms_since(t0) / kHeaders);
  }
  return best;
}

}  // namespace helio::loadgen
