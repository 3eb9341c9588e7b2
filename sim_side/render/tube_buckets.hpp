#pragma once
// One block's field-line tube segments bucketed by its bricks, for the marches that test tube
// events per brick (kernels/tubes.cl: the volume march and the dome). volume_tubes.hpp has the
// definition both follow.
#include <array>
#include <span>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/fieldlines/fieldline_segments.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/vec3.hpp"
#include "sim_side/render/device/kernel_args.hpp"
#include "sim_side/render/volume_tubes.hpp"

namespace helio {

// Cells per brick edge of the tube buckets: 1 << kTubeBrickShift.
inline constexpr int kTubeBrickShift = 3;

// A tube's world radius R(t) = max(min_radius, radius + radius_per_t t) and a pixel's world
// width px0 + px_per_t t at ray depth t.
struct TubeScale {
  double radius = 0.0, radius_per_t = 0.0, min_radius = 0.0;
  double px0 = 0.0, px_per_t = 0.0;
};

// The bricks of `block` (kTubeBrickShift cells a side) as a bucket grid in the local world
// frame (world minus `centre`), each bucket every segment that can have an event in the window
// of a sample inside it: within the largest radius at depth `far` + ds / 2 (`far` the block's
// farthest point from the eye; an event lies within half a step of its sample) and half a
// pixel there (the silhouette's fringe), plus half a step `ds` (and a hair for rounding). Segments in the same local frame, with their neighbours.
SegmentBuckets bucket_block_tubes(std::span<const LineSegment> segments, const MetricGeometry& grid,
                                  const CellBox& block, const Vec3& centre, const TubeScale& scale, double far,
                                  double ds);

// Bricks per axis of a block of n cells.
std::array<int, 3> tube_bricks(const CellBox& block);

// The tubes' colour lookup as the marches take it: the line LUT (opaque) and its normalization,
// or, when there are no tubes or they have one colour, a two-entry table the kernels take as
// an argument but do not read.
struct TubeColours {
  std::vector<float> lut;
  kernel_abi::Normalization norm{};
};
TubeColours tube_colours(const VolumeTubes* tubes);

}  // namespace helio
