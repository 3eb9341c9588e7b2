#pragma once
// The render region: the part of the domain an image shows, from [render.extent], moved over
// time by [render.moving_view], and, for 2D, the world window the image frames.
//
// The region lives in the grid's physical coordinates: (x, y, z) for Cartesian grids,
// (r, theta) for spherical-type 2D grids (x1 crops r, x2 crops theta). A meridional slice is
// drawn in the world plane X = r sin theta, Z = r cos theta; its window is the bounding box
// of the cropped wedge (see wedge_bounding_box).
//
// The moving view shifts by velocity * max(0, t - start_time) in world units: the 3D region
// (and the camera, see camera.hpp), or the 2D window, i.e. (x, y) for a flat slice and (X, Z)
// for a meridional one. It is not clamped: the window keeps its size and slides.
#include <array>
#include <optional>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/render_mode.hpp"

namespace helio {

// The grid's physical extent as a box (axes beyond dim are [0, 0]).
Box domain_box(const MetricGeometry& g);

// The physical box of a block of cells (axes beyond dim are [0, 0]).
Box world_box(const MetricGeometry& g, const CellBox& c, int dim);

struct RegionResult {
  Box box;                            // the clamped region, or the domain when unset
  std::optional<Diagnostic> error;    // zero or negative width after clamping, non-finite bounds
  std::vector<Diagnostic> warnings;   // axes set beyond the grid's dimension (ignored)
};

// Applies [render.extent] (unset axes span the domain; set ones are clamped to it). The error
// names the offending `render.extent.x<i>` key.
RegionResult resolve_region(const ExtentConfig& extent, const Box& domain, int dim);

struct PanResult {
  Vec3 offset{0.0, 0.0, 0.0};
  std::optional<Diagnostic> error;  // velocity size differs from the dimension
};

// velocity * max(0, t - start_time). An empty velocity is a static view; otherwise its size
// must equal the dimension (2 or 3), else the error names render.moving_view.velocity.
PanResult moving_view_offset(const MovingViewConfig& view, int dim, double t);

// An axis-aligned 2D window in world coordinates: (x, y) or (X, Z).
struct Window {
  std::array<double, 2> lo{0.0, 0.0};
  std::array<double, 2> hi{0.0, 0.0};
  bool operator==(const Window&) const = default;
};

// Exact bounding box in (X, Z) of the wedge r in [r_lo, r_hi], theta in [th_lo, th_hi] within
// [0, pi] (0 <= r_lo <= r_hi). X = r sin theta is largest at r_hi and the theta closest to
// pi/2 (pi/2 itself when inside), smallest at r_lo and an end angle (sin has no interior
// minimum on [0, pi]); Z = r cos theta is monotone in theta, so its extremes sit at the end
// angles, at r_hi when the end cosine points away from the centre and r_lo otherwise. With
// mirror the X < 0 reflection is added: X spans [-max X, max X].
Window wedge_bounding_box(double r_lo, double r_hi, double th_lo, double th_hi, bool mirror);

// The window widened about its centre along one axis so that width x height pixels are
// square (the other axis is kept): the region always stays fully inside.
Window widen_to_aspect(const Window& w, int width, int height);

// What a slice mode draws (axes 0 and 1 used): the flat region or the wedge's bounding box.
Window data_window(RenderMode mode, const Box& region, bool mirror);

// The 2D image window of a slice mode at pan offset `pan`: data_window shifted, then widened
// to the image aspect.
Window slice_window(RenderMode mode, const Box& region, bool mirror, const Vec3& pan, int width, int height);

// The largest frame within width x height (at least 1 x 1) with the window's aspect: the
// long side keeps its pixels, the other shrinks to the nearest whole pixel.
std::array<int, 2> fit_frame_to(const Window& w, int width, int height);

}  // namespace helio
