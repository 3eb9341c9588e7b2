#pragma once
// Field lines drawn over a 2D frame (kernels/fieldlines2d.cl; host side in
// slice_renderer.cpp). Two kinds:
//   contours   (flat frames, 2D Cartesian): iso-lines of the flux function psi
//              (flux_function.hpp). A pixel's distance to its nearest level, in pixels, is
//              d = |psi - level| / |g|, with g the screen gradient of psi by central
//              differences one pixel wide (so it works through the dome's warp too);
//   segments   (meridional frames, spherical / Kerr-Schild): traced streamlines as
//              segments in frame pixel coordinates (pixel (i, j) spans [i, i+1) x [j, j+1),
//              y down); d is the exact distance from the pixel centre to the nearest
//              segment, found through the block's buckets (fieldline_segments.hpp).
// The line has width 2 half_width: coverage = clamp(half_width + 1/2 - d, 0, 1), an
// antialiased edge one pixel wide. Its colour is the line LUT at the fine |field| of the
// pixel's sample point (bilinear, as the slice samples its scalar), or one colour. It is
// composited over the heatmap: out = coverage (colour, 1) + (1 - coverage) out; without a
// heatmap the frame is transparent except for the lines.
// A pixel is drawn only by the block that owns its sample point (slice_renderer.hpp), and
// every input (psi, the segments, the levels) is the same on every rank, so the lines are
// seamless across blocks like the slice itself.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/fieldlines/fieldline_segments.hpp"
#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/fieldlines/flux_function.hpp"
#include "sim_side/fieldlines/line_style.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

enum class SliceLineKind { contours, segments };


struct SliceLineOverlay {
  SliceLineKind kind = SliceLineKind::contours;
  const FluxFunction* flux = nullptr;           // contours
  std::vector<LineSegment> segments;            // segments, frame pixel coordinates
  LineStyle style;
  // Fine |field| per block, in the order of the blocks rendered; needed unless style.mono.
  std::vector<const ScalarBlock*> strength;
  bool heatmap = true;  // false: the lines alone (the blocks' scalar is not drawn)
};

// Continuous frame pixel coordinates of the meridional world point (X, Z) (meridional and
// meridional dome views; the pixel map is affine there).
std::array<double, 2> meridional_pixel(const SliceView& view, double X, double Z);

// The traced (X >= 0) polylines as frame pixel segments; a mirrored view (or the meridional
// dome) adds their reflections X -> -X.
std::vector<LineSegment> meridional_pixel_segments(std::span<const FieldLine> lines, const SliceView& view);

// World size of one pixel of a flat or meridional frame (the larger of its two sides), and
// for the domes the world size of a pixel at the disk centre.
double slice_pixel_world(const SliceView& view);

}  // namespace helio
