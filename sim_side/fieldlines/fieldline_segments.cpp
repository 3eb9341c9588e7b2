#include "sim_side/fieldlines/fieldline_segments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helio {
namespace {

// Bucket index range [lo, hi] on one axis met by [a, b] grown by m; false when none.
bool bucket_range(const BucketGrid& g, int axis, double a, double b, double m, int& lo, int& hi) {
  const double x0 = (std::min(a, b) - m - g.origin[axis]) / g.cell[axis];
  const double x1 = (std::max(a, b) + m - g.origin[axis]) / g.cell[axis];
  if (!(x1 >= 0.0) || !(x0 < g.n[axis])) return false;
  lo = x0 <= 0.0 ? 0 : static_cast<int>(x0);
  hi = x1 >= g.n[axis] ? g.n[axis] - 1 : static_cast<int>(x1);
  return lo <= hi;
}

}  // namespace

SegmentBuckets bucket_segments(std::span<const LineSegment> segments, const BucketGrid& grid, const Vec3& margin,
                               bool* truncated, SegmentLayout layout) {
  SegmentBuckets out;
  out.grid = grid;
  out.layout = layout;
  if (truncated) *truncated = false;
  const std::int64_t nb = grid.buckets();
  out.offsets.assign(static_cast<std::size_t>(std::max<std::int64_t>(nb, 0) + 1), 0);
  if (nb <= 0) return out;
  struct Range {
    int lo[3], hi[3];
  };
  std::vector<Range> ranges;
  std::vector<std::uint32_t> kept;  // input index of each kept segment
  std::vector<std::uint64_t> count(static_cast<std::size_t>(nb), 0);
  std::uint64_t total = 0;
  const std::uint64_t limit = std::numeric_limits<std::uint32_t>::max();
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const LineSegment& seg = segments[s];
    bool ok = true;
    Range r{};
    for (int a = 0; a < 3 && ok; ++a)
      ok = std::isfinite(seg.a[a]) && std::isfinite(seg.b[a]) &&
           bucket_range(grid, a, seg.a[a], seg.b[a], margin[a], r.lo[a], r.hi[a]);
    if (!ok) continue;
    const std::uint64_t cells =
        static_cast<std::uint64_t>(r.hi[0] - r.lo[0] + 1) * (r.hi[1] - r.lo[1] + 1) * (r.hi[2] - r.lo[2] + 1);
    if (total + cells > limit) {
      if (truncated) *truncated = true;
      break;
    }
    total += cells;
    for (int k = r.lo[2]; k <= r.hi[2]; ++k)
      for (int j = r.lo[1]; j <= r.hi[1]; ++j)
        for (int i = r.lo[0]; i <= r.hi[0]; ++i)
          ++count[static_cast<std::size_t>(i + grid.n[0] * (j + static_cast<std::int64_t>(grid.n[1]) * k))];
    ranges.push_back(r);
    kept.push_back(static_cast<std::uint32_t>(s));
  }
  for (std::int64_t b = 0; b < nb; ++b)
    out.offsets[static_cast<std::size_t>(b + 1)] = out.offsets[static_cast<std::size_t>(b)] +
                                                   static_cast<std::uint32_t>(count[static_cast<std::size_t>(b)]);
  out.items.resize(static_cast<std::size_t>(total));
  std::vector<std::uint32_t> fill(out.offsets.begin(), out.offsets.end() - 1);
  out.segments.reserve(out.floats_per_segment() * kept.size());
  const bool neighbours = layout == SegmentLayout::ends_and_neighbours;
  auto finite = [](const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); };
  auto push = [&](const Vec3& p, float w) {
    for (int a = 0; a < 3; ++a) out.segments.push_back(static_cast<float>(p[a]));
    out.segments.push_back(w);
  };
  for (std::size_t id = 0; id < kept.size(); ++id) {
    const LineSegment& seg = segments[kept[id]];
    const bool prev = neighbours && seg.has_prev && finite(seg.prev);
    const bool next = neighbours && seg.has_next && finite(seg.next);
    push(seg.a, prev ? 1.0f : 0.0f);
    push(seg.b, next ? 1.0f : 0.0f);
    if (neighbours) {
      push(prev ? seg.prev : seg.a, 0.0f);
      push(next ? seg.next : seg.b, 0.0f);
    }
    const Range& r = ranges[id];
    for (int k = r.lo[2]; k <= r.hi[2]; ++k)
      for (int j = r.lo[1]; j <= r.hi[1]; ++j)
        for (int i = r.lo[0]; i <= r.hi[0]; ++i)
          out.items[fill[static_cast<std::size_t>(i + grid.n[0] * (j + static_cast<std::int64_t>(grid.n[1]) * k))]++] =
              static_cast<std::uint32_t>(id);
  }
  return out;
}

}  // namespace helio
