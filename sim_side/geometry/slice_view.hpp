#pragma once
// What a 2D frame shows: the resolved pixel -> world map of a slice, shared by the slice
// kernel (kernels/slice2d.cl) and the CPU reference (tests/reference/slice_reference.*), so
// this comment is the definition both follow.
//
// Pixel (i, j) of a width x height frame (row 0 at the top) is sampled at its centre
// (i + 1/2, j + 1/2).
// Both maps are written about the frame centre, with the pixel offsets
// a = i + 1/2 - width / 2 and b = j + 1/2 - height / 2 (exact in float and antisymmetric, so
// a mirrored frame samples X and -X alike and an odd frame's middle column lies on X = 0):
//   flat, meridional: the window [lo, hi] fills the frame, x right and y up:
//       x = (lo0 + hi0) / 2 + a (hi0 - lo0) / width,   y = (lo1 + hi1) / 2 - b (hi1 - lo1) / height.
//   domes: disk coordinates u = 2 a / width, v = -2 b / height, q = sqrt(u^2 + v^2)
//       (1 on the inscribed circle); pixels with q > 1 are outside.
//     flat dome (a fisheye of the plane): the zenith angle is psi = q fov / 2, and the point
//       lies at world distance rho = radius P(psi) / P(fov / 2) from `center`, along (u, v):
//       world = center + rho (u, v) / q (center itself at q = 0), with the projection
//         equidistant P = psi, gnomonic P = tan psi, stereographic P = tan(psi / 2),
//         orthographic P = sin psi.
//       So the rim (q = 1) always lands on the cutout circle of `radius`, and the projection
//       only decides how the radius is spread between centre and rim.
//     meridional dome: (X, Z) = rim_radius (u, v), mirrored (the full disk).
// Flat world points go to code coordinates through the grid's axis maps (metric.hpp).
// Meridional world points (X, Z) take r = sqrt(X^2 + Z^2), theta = atan2(|X|, Z), then the
// axis maps (log radius and quasi theta for the q-metrics); without mirror X < 0 is outside.
// A point is inside the grid when 0 <= c_a <= N_a on both axes (a theta grid that spans
// [0, pi] therefore holds every theta, the axis included). Its value is the bilinear
// interpolation of the cell-centred values (cell i at c = i + 1/2) with indices clamped at
// the global boundary, mapped through the scene's transfer function at alpha 1. Points
// outside the grid, outside the disk, or with a non-finite sample are transparent.
#include <array>
#include <optional>
#include <vector>

#include "sim_side/config/config.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/region.hpp"

namespace helio {

enum class SliceKind { flat, meridional, flat_dome, meridional_dome };

struct SliceView {
  SliceKind kind = SliceKind::flat;
  int width = 0, height = 0;
  Window window;        // flat, meridional: the world rectangle the frame shows
  bool mirror = true;   // meridional: draw X < 0 as the theta-reflected copy
  // flat dome
  double dome_fov = 180.0;  // degrees, in (0, 180]
  double dome_radius = 1.0;
  std::array<double, 2> dome_center{0.0, 0.0};
  DomeProjection projection = DomeProjection::equidistant;
  // meridional dome
  double rim_radius = 1.0;  // r drawn at the rim
};

struct SliceViewResult {
  SliceView view;
  std::optional<Diagnostic> error;  // names the offending key
  std::vector<Diagnostic> warnings;
};

// The view of a 2D frame at sim time `time`: the region ([render.extent], clamped) moved by
// [render.moving_view] and widened to the frame's aspect, or the dome ([render.dome]).
// Flat dome: radius defaults to half the shorter domain side, center to the domain centre
// (moved by the moving view). Meridional dome: the rim is the region's outer radius (the
// grid's r_max unless render.extent.x1 crops it); fov, radius, center and projection do not
// apply. Errors: a non-2D or unrenderable grid, a region of no width, a dome on a frame that
// is not square, fov outside (0, 180] (gnomonic: below 180), radius <= 0.
SliceViewResult resolve_slice_view(const RenderConfig& render, const MetricGeometry& grid, double time);

// The same from a region already resolved ([render.extent], clamped) and the moving view's
// offset at the frame's time: what frame_setup.hpp calls, having resolved both once.
SliceViewResult make_slice_view(const RenderConfig& render, const MetricGeometry& grid, const Box& region,
                                const Vec3& pan);

// P(psi) of the flat dome's projection (see above).
double dome_profile(DomeProjection projection, double psi);

}  // namespace helio
