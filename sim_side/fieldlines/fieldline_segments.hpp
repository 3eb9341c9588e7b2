#pragma once
// Field-line polylines cut into segments and bucketed into a uniform grid (CSR), so that a
// pixel or a ray sample tests only the few segments of its own bucket, never all of them.
//
// A segment goes into every bucket whose box, grown by `margin` on each axis, meets the
// segment's bounding box: a point of a bucket then finds every segment within `margin` of it
// in that bucket alone (the test is conservative: a bucket may list a few more). Buckets are
// numbered x fastest; bucket b holds items[offsets[b] .. offsets[b + 1]), indices into the
// bucketed segments, which keep only segments that landed in some bucket.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio {

struct LineSegment {
  Vec3 a, b;
};

struct BucketGrid {
  Vec3 origin{0.0, 0.0, 0.0};
  Vec3 cell{1.0, 1.0, 1.0};       // bucket size per axis
  std::array<int, 3> n{1, 1, 1};  // buckets per axis
  std::int64_t buckets() const { return static_cast<std::int64_t>(n[0]) * n[1] * n[2]; }
};

struct SegmentBuckets {
  BucketGrid grid;
  std::vector<float> segments;        // 8 floats per segment: a.xyz, 0, b.xyz, 0
  std::vector<std::uint32_t> offsets; // buckets() + 1
  std::vector<std::uint32_t> items;
  std::size_t segment_count() const { return segments.size() / 8; }
  bool empty() const { return items.empty(); }
};

// Every consecutive pair of points of every line, each point mapped by `to_frame` first.
template <class Map>
std::vector<LineSegment> line_segments(std::span<const FieldLine> lines, Map to_frame) {
  std::vector<LineSegment> out;
  for (const FieldLine& l : lines)
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) out.push_back({to_frame(l.points[i]), to_frame(l.points[i + 1])});
  return out;
}

// Buckets `segments` into `grid` with `margin` per axis. Segments with non-finite ends are
// left out. At most 2^32 - 1 entries (items beyond are dropped and `truncated` set).
SegmentBuckets bucket_segments(std::span<const LineSegment> segments, const BucketGrid& grid, const Vec3& margin,
                               bool* truncated = nullptr);

}  // namespace helio
