#include "sim_side/field/block.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>
#include <vector>

namespace helio {

CellBox intersect(const CellBox& a, const CellBox& b) {
  CellBox r;
  for (int ax = 0; ax < 3; ++ax) {
    const std::int64_t lo = std::max(a.lo[ax], b.lo[ax]);
    const std::int64_t hi = std::min(a.lo[ax] + a.n[ax], b.lo[ax] + b.n[ax]);
    r.lo[ax] = lo;
    r.n[ax] = std::max<std::int64_t>(0, hi - lo);
  }
  return r;
}

ScalarBlock::ScalarBlock(const CellBox& b, int dimension) : box(b), dim(dimension) {
  const auto e = extent();
  data.assign(static_cast<std::size_t>(e[0] * e[1] * e[2]), 0.0f);
}

ScalarBlock::ScalarBlock(const CellBox& b, int dimension, std::vector<float>&& storage)
    : box(b), dim(dimension), data(std::move(storage)) {
  const auto e = extent();
  data.resize(static_cast<std::size_t>(e[0] * e[1] * e[2]));
}

BlockView ScalarBlock::active() {
  const auto e = extent();
  BlockView v;
  v.box = box;
  v.stride = {1, e[0], e[0] * e[1]};
  v.data = data.data() + index(box.lo);
  return v;
}

namespace {

// Range and non-finite count of one row, into `s` (the count returned). In lanes of 16: the
// selects of a min/max reduction stay scalar for GCC (NaN rules), the same selects per lane
// do not. `Positive`: the range of the positive values only (a log scene's), the count as before.
template <bool Positive = false>
inline int scan_row(const float* row, std::int64_t n, BlockScan& s) {
  constexpr int kLanes = 16;
  constexpr float kMax = std::numeric_limits<float>::max();
  float lo[kLanes], hi[kLanes];
  int bad[kLanes];
  for (int l = 0; l < kLanes; ++l) lo[l] = s.lo, hi[l] = s.hi, bad[l] = 0;
  const auto lane = [&](int l, float v) {
    const bool ok = std::fabs(v) <= kMax;  // false for NaN and Inf
    const bool in = Positive ? ok & (v > 0.0f) : ok;
    lo[l] = in & (v < lo[l]) ? v : lo[l];
    hi[l] = in & (v > hi[l]) ? v : hi[l];
    bad[l] += !ok;
  };
  std::int64_t i = 0;
  for (; i + kLanes <= n; i += kLanes)
    for (int l = 0; l < kLanes; ++l) lane(l, row[i + l]);
  for (int l = 0; i + l < n; ++l) lane(l, row[i + l]);
  int total = 0;
  for (int l = 0; l < kLanes; ++l) {
    s.lo = std::min(s.lo, lo[l]);
    s.hi = std::max(s.hi, hi[l]);
    total += bad[l];
  }
  return total;
}

// Planes k0 .. k1 - 1 of the storage. Built for AVX2 beside the baseline (picked at load
// time): the selects per lane bound it.
__attribute__((target_clones("avx2", "default"))) BlockScan scan_planes(const ScalarBlock& b, std::int64_t k0,
                                                                        std::int64_t k1) {
  BlockScan s;
  const auto e = b.extent();
  const std::int64_t g[3] = {b.ghost(0), b.ghost(1), b.ghost(2)};
  for (std::int64_t k = k0; k < k1; ++k)
    for (std::int64_t j = 0; j < e[1]; ++j) {
      const float* row = b.data.data() + static_cast<std::size_t>(e[0] * (j + e[1] * k));
      std::int64_t bad = scan_row(row, e[0], s);
      const bool active_row = j >= g[1] && j < e[1] - g[1] && k >= g[2] && k < e[2] - g[2];
      if (!active_row || bad == 0) continue;
      for (std::int64_t i = 0; i < g[0]; ++i) bad -= std::isfinite(row[i]) ? 0 : 1;  // ghosts off the count
      for (std::int64_t i = e[0] - g[0]; i < e[0]; ++i) bad -= std::isfinite(row[i]) ? 0 : 1;
      s.non_finite += bad;
    }
  return s;
}

}  // namespace

BlockScan scan_in_parts(int parts, const std::function<BlockScan(int)>& part) {
  std::vector<BlockScan> got(static_cast<std::size_t>(std::max(parts, 1)));
  const auto run = [&](int t) { got[static_cast<std::size_t>(t)] = part(t); };
  {
    std::vector<std::jthread> helpers;
    for (int t = 1; t < parts; ++t) helpers.emplace_back(run, t);
    run(0);
  }  // joined here
  BlockScan s;
  for (const BlockScan& p : got) {
    s.non_finite += p.non_finite;
    s.lo = std::min(s.lo, p.lo);
    s.hi = std::max(s.hi, p.hi);
  }
  return s;
}

BlockScan scan_block(const ScalarBlock& b, int threads) {
  const std::int64_t planes = b.extent()[2];
  const int parts = static_cast<int>(std::clamp<std::int64_t>(threads, 1, std::max<std::int64_t>(planes, 1)));
  return scan_in_parts(parts, [&](int t) { return scan_planes(b, planes * t / parts, planes * (t + 1) / parts); });
}

__attribute__((target_clones("avx2", "default"))) BlockScan scan_active(const ScalarBlock& b, bool positive_only) {
  BlockScan s;
  for_each_active_row(b, [&](const float* row, std::int64_t n) {
    s.non_finite += positive_only ? scan_row<true>(row, n, s) : scan_row(row, n, s);
  });
  return s;
}

}  // namespace helio
