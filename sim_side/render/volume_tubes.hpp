#pragma once
// Field-line tubes in the volume ray-march (kernels/tubes.cl, kernels/raymarch.cl; the host
// side is volume_renderer.cpp). The definition both follow:
//  - a tube is the union of capsules of radius R(t) around the segments of a traced polyline,
//    R(t) = max(ds / 2, radius_px world-pixels at the depth t of the ray's closest approach to
//    the segment): never thinner than half a lattice step, so the samples cannot step over it;
//  - a line gives a ray one event per segment whose distance d to the ray is a local minimum
//    along the line (neither neighbour nearer; the earlier one keeps a tie) and at most
//    R + half a pixel: consecutive capsules neither double the fringe nor bead the joints;
//  - the event covers alpha = clamp(1/2 + (R - d) / pixel, 0, 1) of the pixel (an analytic
//    anti-aliased silhouette), lies at the ray's closest approach t and belongs to the lattice
//    sample k = round(t / ds), so to the block that owns that sample;
//  - the march composites its samples and events front to back in (t, segment) order; an event
//    with alpha = 1 is opaque and ends the ray: a tube hides what lies behind it and is hidden
//    (partly) by the volume in front of it, and the usual ordered composite joins the blocks;
//  - colour: the line colormap at the fine |field| at the event's sample, or one colour;
//    shaded by 0.45 + 0.55 n . (-d), n the normal where the ray enters the cylinder of radius
//    R about the line's local tangent (blended between the joints' tangents, so continuous
//    along the line and at its ends); 0.45 in the fringe;
//  - the march tests a sample only against the segments bucketed in its brick (8^3 cells),
//    with a margin of R_max + pixel / 2 + ds / 2, so a bucket holds every segment with an event
//    there;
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
