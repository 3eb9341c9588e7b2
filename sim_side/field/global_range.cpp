#include "sim_side/field/global_range.hpp"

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
    if (p && ((*p)[0] > 0.0 || (*p)[1] < 100.0) && lo < hi) clipped.push_back(i);
  }
  if (clipped.empty()) return out;  // the same on every rank: all skip the second reduction
  std::vector<HistogramAxis> axes;
  for (std::size_t i : clipped) axes.push_back(histogram_axis(out[i]->lo, out[i]->hi, requests[i].log));
  std::vector<std::uint64_t> counts(clipped.size() * static_cast<std::size_t>(axes[0].bins), 0);
  for (std::size_t c = 0; c < clipped.size(); ++c) {
    const std::span<std::uint64_t> mine(counts.data() + c * axes[c].bins, axes[c].bins);
    for (const ScalarBlock& b : *requests[clipped[c]].blocks) add_to_histogram(b, axes[c], mine);
  }
  halo.sum_in_place(counts);
  for (std::size_t c = 0; c < clipped.size(); ++c) {
    const std::span<const std::uint64_t> all(counts.data() + c * axes[c].bins, axes[c].bins);
    const auto& p = *requests[clipped[c]].percentiles;
    ValueRange& r = *out[clipped[c]];
    r = {histogram_quantile(axes[c], all, p[0] / 100.0), histogram_quantile(axes[c], all, p[1] / 100.0)};
  }
  return out;
}

}  // namespace helio
