#include "sim_side/field/global_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim_side/field/value_histogram.hpp"

namespace helio {

std::vector<std::optional<ValueRange>> global_ranges(std::span<const RangeRequest> requests,
                                                     const HaloExchange& halo) {
  // Both ends in one minimum: lo and -hi per request.
  std::vector<double> ends(2 * requests.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < requests.size(); ++i)
    for (const ScalarBlock& b : *requests[i].blocks) {
      const BlockScan s = scan_active(b, requests[i].log);
      ends[2 * i] = std::min(ends[2 * i], static_cast<double>(s.lo));
      ends[2 * i + 1] = std::min(ends[2 * i + 1], -static_cast<double>(s.hi));
    }
  halo.min_in_place(ends);
  std::vector<std::optional<ValueRange>> out(requests.size());
  std::vector<std::size_t> clipped;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const double lo = ends[2 * i], hi = -ends[2 * i + 1];
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) continue;  // no usable value anywhere
    out[i] = ValueRange{lo, hi};
    const auto& p = requests[i].percentiles;
    if (clips(p) && lo < hi) clipped.push_back(i);
  }
  if (clipped.empty()) return out;  // the same on every rank: all skip the histograms
  // Two passes, each one reduction for every clipped scene: a coarse histogram over the whole
  // range finds the bin of each end, a fine one of that bin alone places the end within it
  // (to a 4096th of a 4096th of the range's ordinals: a few hundred float ulps at most).
  constexpr int kBins = 4096;
  std::vector<HistogramAxis> axes;
  for (std::size_t i : clipped)
    axes.push_back(histogram_axis(static_cast<float>(out[i]->lo), static_cast<float>(out[i]->hi), requests[i].log, kBins));
  std::vector<std::uint64_t> coarse(clipped.size() * kBins, 0);
  for (std::size_t c = 0; c < clipped.size(); ++c)
    for (const ScalarBlock& b : *requests[clipped[c]].blocks)
      add_to_histogram(b, axes[c], std::span<std::uint64_t>(coarse.data() + c * kBins, kBins));
  halo.sum_in_place(coarse);
  struct End {
    HistogramAxis fine;
    int coarse_bin = 0;
    std::uint64_t below = 0, total = 0;
    double q = 0.0;
  };
  std::vector<End> ends_at;  // two per clipped scene: its low and its high end
  for (std::size_t c = 0; c < clipped.size(); ++c) {
    const std::span<const std::uint64_t> all(coarse.data() + c * kBins, kBins);
    std::uint64_t total = 0;
    for (std::uint64_t n : all) total += n;
    for (double pct : *requests[clipped[c]].percentiles) {
      const double q = pct / 100.0;
      const QuantileBin at = locate_quantile(axes[c], all, q, total);
      const int bin = static_cast<int>(std::min<std::size_t>(at.bin, kBins - 1));
      ends_at.push_back({HistogramAxis{at.lo, std::max(at.lo, at.hi), requests[clipped[c]].log, kBins}, bin, at.below,
                         total, q});
    }
  }
  std::vector<std::uint64_t> fine(ends_at.size() * kBins, 0);
  for (std::size_t e = 0; e < ends_at.size(); ++e)
    for (const ScalarBlock& b : *requests[clipped[e / 2]].blocks)
      add_to_histogram(b, ends_at[e].fine, std::span<std::uint64_t>(fine.data() + e * kBins, kBins), &axes[e / 2],
                       ends_at[e].coarse_bin);
  halo.sum_in_place(fine);
  for (std::size_t e = 0; e < ends_at.size(); ++e) {
    const End& at = ends_at[e];
    if (at.q <= 0.0 || at.q >= 1.0) continue;  // 0 and 100: the exact extremes, already there
    const double v = histogram_quantile(at.fine, std::span<const std::uint64_t>(fine.data() + e * kBins, kBins), at.q,
                                        at.total, at.below);
    ValueRange& r = *out[clipped[e / 2]];
    (e % 2 == 0 ? r.lo : r.hi) = v;
  }
  return out;
}

}  // namespace helio
