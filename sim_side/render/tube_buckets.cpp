#include "sim_side/render/tube_buckets.hpp"

#include <algorithm>

namespace helio {

TubeColours tube_colours(const VolumeTubes* tubes) {
  TubeColours out;
  if (tubes && !tubes->style.mono) out.lut = lut_floats(tubes->style.lut, /*opaque=*/true);
  if (out.lut.empty()) out.lut.assign(8, 0.0f);
  out.norm = normalization_arg(tubes ? tubes->style.norm : ValueNormalization{false, 0.0, 0.0}, out.lut.size() / 4);
  return out;
}

std::array<int, 3> tube_bricks(const CellBox& block) {
  constexpr std::int64_t brick = std::int64_t{1} << kTubeBrickShift;
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = static_cast<int>((block.n[a] + brick - 1) / brick);
  return n;
}

SegmentBuckets bucket_block_tubes(std::span<const LineSegment> segments, const MetricGeometry& grid,
                                  const CellBox& block, const Vec3& centre, const TubeScale& s, double far,
                                  double ds) {
  BucketGrid g;
  const std::array<int, 3> n = tube_bricks(block);
  double slop = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double h = (grid.hi[a] - grid.lo[a]) / grid.cells[a];
    g.origin[a] = physical_from_code(grid, a, static_cast<double>(block.lo[a])) - centre[a];
    g.cell[a] = (1 << kTubeBrickShift) * h;
    g.n[a] = n[a];
    slop = std::min(slop, 0.01 * h);
  }
  // An event's closest approach lies within half a step of its sample, so up to far + ds / 2.
  const double deepest = far + 0.5 * ds;
  const double r_max = std::max(s.min_radius, s.radius + s.radius_per_t * deepest);
  const double m = r_max + 0.5 * (s.px0 + s.px_per_t * deepest) + 0.5 * ds + slop;
  return bucket_segments(segments, g, {m, m, m}, nullptr, SegmentLayout::ends_and_neighbours);
}

}  // namespace helio
