#pragma once
// The range of a scalar over every rank's blocks, for automatic colour ranges: each rank scans
// its active cells, and one reduction carries every scene's ends (a second, of histograms,
// when a scene asks for percentile ends). Collective over the halo's communicator.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/field/halo_exchange.hpp"

namespace helio {

struct ValueRange {
  double lo = 0.0, hi = 0.0;
  bool operator==(const ValueRange&) const = default;
};

struct RangeRequest {
  const std::vector<ScalarBlock>* blocks = nullptr;  // this rank's blocks of the scene
  bool log = false;                                   // the range of the values > 0 only
  std::optional<std::array<double, 2>> percentiles;   // ends at these percentiles (0..100)
};

// Whether percentiles other than [0, 100] are asked for: the histograms run then. One test for
// the renderer's plan and this, which must agree on every rank.
inline bool clips(const std::optional<std::array<double, 2>>& percentiles) {
  return percentiles && ((*percentiles)[0] > 0.0 || (*percentiles)[1] < 100.0);
}

// One result per request, the same on every rank: unset when no rank holds a usable value.
std::vector<std::optional<ValueRange>> global_ranges(std::span<const RangeRequest> requests,
                                                     const HaloExchange& halo);

}  // namespace helio
