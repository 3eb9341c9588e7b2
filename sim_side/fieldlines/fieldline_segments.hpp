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
  // The line's points either side (the previous segment's start, the next one's end), for
  // renderers that draw a line as one surface (kernels/tubes.cl); set by line_segments.
  Vec3 prev{0.0, 0.0, 0.0}, next{0.0, 0.0, 0.0};
  bool has_prev = false, has_next = false;
};

// What bucket_segments stores per segment: the ends (8 floats: a.xyz, 0, b.xyz, 0), or the
// ends and the neighbours (16: a.xyz, has_prev, b.xyz, has_next, prev.xyz, 0, next.xyz, 0).
enum class SegmentLayout { ends, ends_and_neighbours };

struct BucketGrid {
  Vec3 origin{0.0, 0.0, 0.0};
  Vec3 cell{1.0, 1.0, 1.0};       // bucket size per axis
  std::array<int, 3> n{1, 1, 1};  // buckets per axis
  std::int64_t buckets() const { return static_cast<std::int64_t>(n[0]) * n[1] * n[2]; }
};

struct SegmentBuckets {
  BucketGrid grid;
  SegmentLayout layout = SegmentLayout::ends;
  std::vector<float> segments;        // floats_per_segment() per segment, in the layout
  std::vector<std::uint32_t> offsets; // buckets() + 1
  std::vector<std::uint32_t> items;
  std::size_t floats_per_segment() const { return layout == SegmentLayout::ends ? 8 : 16; }
  std::size_t segment_count() const { return segments.size() / floats_per_segment(); }
  bool empty() const { return items.empty(); }
};

// Every consecutive pair of points of every line, each point mapped by `to_frame` first.
template <class Map>
std::vector<LineSegment> line_segments(std::span<const FieldLine> lines, Map to_frame) {
  std::vector<LineSegment> out;
  for (const FieldLine& l : lines) {
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      LineSegment s{to_frame(l.points[i]), to_frame(l.points[i + 1])};
      if (i > 0) s.prev = to_frame(l.points[i - 1]), s.has_prev = true;
      if (i + 2 < n) s.next = to_frame(l.points[i + 2]), s.has_next = true;
      out.push_back(s);
    }
  }
  return out;
}

// Buckets `segments` into `grid` with `margin` per axis. Segments with non-finite ends are
// left out (and a neighbour that is not finite counts as none). At most 2^32 - 1 entries
// (items beyond are dropped and `truncated` set).
SegmentBuckets bucket_segments(std::span<const LineSegment> segments, const BucketGrid& grid, const Vec3& margin,
                               bool* truncated = nullptr, SegmentLayout layout = SegmentLayout::ends);

}  // namespace helio
