#pragma once
// Field-line tubes in the volume ray-march (kernels/tubes.cl, kernels/raymarch.cl; the host
// side is volume_renderer.cpp). The definition both follow:
//  - a tube is the set of points within R(t) of a segment of a traced polyline, R(t) =
//    max(ds / 2, radius_px world-pixels at the depth t): never thinner than half a lattice
//    step, so the samples cannot step over it;
//  - a ray hits it where its closest approach to the segment is within R; the hit belongs to
//    the lattice sample k = round(t / ds) and so to the block that owns that sample;
//  - the march composites its samples front to back and at the first hit sample draws the
//    tube, opaque, and stops: a tube hides what lies behind it and is hidden (partly) by the
//    volume in front of it, and the usual ordered composite joins the blocks without seams;
//  - colour: the line colormap at the fine |field| at that sample, or one colour; shaded by
//    0.45 + 0.55 sqrt(1 - (d / R)^2), d the ray's distance from the axis (a rounded look);
//  - the march tests a sample only against the segments bucketed in its brick (8^3 cells),
//    with a margin of R_max + ds / 2, so a bucket holds every segment that can be hit there;
//  - only samples inside the render region exist, so tubes clip to the region.
#include <span>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/fieldlines/line_style.hpp"

namespace helio {

struct VolumeTubes {
  std::span<const FieldLine> lines;  // world coordinates
  LineStyle style;                   // colormap (lut, norm) or mono
  double radius_px = 2.0;            // tube_px
  // Fine |field| per block, in the order of the blocks rendered; needed unless style.mono.
  std::vector<const ScalarBlock*> strength;
  bool volume = true;  // false: no scalar volume, the tubes alone (the blocks' data is not read)
};

}  // namespace helio
