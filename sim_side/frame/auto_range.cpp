#include "sim_side/frame/auto_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helio {
namespace {

bool automatic(const SceneConfig& s) { return s.auto_min || s.auto_max; }

// A range around c for a field with one value: a decade for log, ±half of |c| (or ±0.5 at 0).
// Kept within the float range the kernels normalize in.
ValueRange around(double c, bool log) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (log) return {c / std::sqrt(10.0), std::min(c * std::sqrt(10.0), kMax)};
  const double half = c != 0.0 ? 0.5 * std::abs(c) : 0.5;
  return {std::max(c - half, -kMax), std::min(c + half, kMax)};
}

// A range a policy can keep: one with some width (a constant first frame is not).
bool settled(const std::optional<ValueRange>& r) { return r && r->lo < r->hi; }

}  // namespace

RangeNeed range_need(const SceneConfig& s, const AutoRangeState& state) {
  if (!automatic(s)) return RangeNeed::none;
  if (s.range_policy == RangePolicy::first && settled(state.held)) return RangeNeed::none;
  return clips(s.range_percentiles) ? RangeNeed::percentiles : RangeNeed::extremes;
}

ValueRange resolve_range(const SceneConfig& s, const std::optional<ValueRange>& data, AutoRangeState& state) {
  if (!automatic(s)) return {s.min, s.max};
  std::optional<ValueRange> usable = data;
  if (usable && !(std::isfinite(usable->lo) && std::isfinite(usable->hi) && usable->lo <= usable->hi &&
                  (!s.log || usable->lo > 0.0)))
    usable.reset();
  if (usable) switch (s.range_policy) {
      case RangePolicy::frame: state.held = usable; break;
      case RangePolicy::grow:
        state.held = state.held ? ValueRange{std::min(state.held->lo, usable->lo), std::max(state.held->hi, usable->hi)}
                                : *usable;
        break;
      case RangePolicy::first:  // the first frame with some spread: a field that starts at zero is not fixed there
        if (!settled(state.held)) state.held = usable;
        break;
    }
  // Before any usable value: the old fixed defaults, a decade from 1 for log.
  const ValueRange from_data = state.held.value_or(s.log ? ValueRange{1.0, 10.0} : ValueRange{0.0, 1.0});
  ValueRange r{s.auto_min ? from_data.lo : s.min, s.auto_max ? from_data.hi : s.max};
  if (r.lo < r.hi) return r;
  if (s.auto_min && s.auto_max) return around(r.lo, s.log);
  // One end fixed, the data beyond it: the automatic end steps past it by a decade or a unit.
  const double fixed = s.auto_min ? r.hi : r.lo;
  const double unit = fixed != 0.0 ? std::abs(fixed) : 1.0;
  if (s.auto_min) r.lo = s.log ? r.hi / 10.0 : r.hi - unit;
  else r.hi = s.log ? r.lo * 10.0 : r.lo + unit;
  return r;
}

}  // namespace helio
