#pragma once
// The field-line geometry of one frame, from the coarse replicated field and the frame's view:
// what every rank builds alike (no communication) before drawing its own part.
//
// Seeds: a lattice seed_px screen pixels apart, measured at the region centre (3D: the
// camera's world size of a pixel there; 2D: the frame's), over the render region (3D) or
// over the frame window's X >= 0 half inside the grid and the region crop (meridional),
// widened to at most seed_max seeds (SeedLattice::capped, logged by the caller).
// Limits: step = step_frac coarse cells, max_steps per direction, max_length box diagonals
// per direction (3D: the global box; meridional: the bounding box of the grid's wedge), a
// null below 1e-7 of the largest coarse |field| (float noise of an average), and at most
// kMaxLinePoints points in all.
// Lines are traced through the whole grid, not just the region: the drawing clips them.
#include <cstdint>
#include <utility>

#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/geometry/dome_camera.hpp"
#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/slice_view.hpp"

namespace helio {

constexpr std::int64_t kMaxLinePoints = std::int64_t{1} << 21;
constexpr double kNullFraction = 1e-7;

struct FrameLines {
  LineSet set;
  SeedLattice lattice;
};

// 3D minkowski: lines in world coordinates; `pixel_world` is the world size of a pixel the
// seed spacing is measured in (camera_pixel_world, dome_pixel_world).
FrameLines trace_volume_lines(const CoarseField& field, const MetricGeometry& grid, const Box& region,
                              double pixel_world, const FieldLinesConfig& config);

// 2D spherical-type: lines in the meridional plane (X, Z, 0), X >= 0. `region` is the
// resolved render region in (r, theta) (seeds outside it are not used).
FrameLines trace_meridional_lines(const CoarseField& field, const MetricGeometry& grid, const SliceView& view,
                                  const Box& region, const FieldLinesConfig& config);

// World size of one pixel at the region centre.
double camera_pixel_world(const Camera& camera, const Box& region);
// The same for the dome's fisheye (a pixel spans 2 half_fov / width radians): at the region
// centre, or half-way out along the rays (half the clip radius, else a quarter of the region's
// diagonal) when the eye sits nearer the centre than that.
double dome_pixel_world(const DomeCamera& camera, const Box& region);

// The seed lattices the two trace from (helio-preview draws them without a field): over the
// 3D region, and over the meridional frame's X >= 0 half, where a point seeds only inside the
// region crop (in_meridional_region; the tracer also needs it inside the grid's wedge).
SeedLattice volume_seed_lattice(const Box& region, double pixel_world, const FieldLinesConfig& config);
SeedLattice meridional_seed_lattice(const SliceView& view, const FieldLinesConfig& config);
bool in_meridional_region(const Vec3& p, const Box& region);

// The colour range of the lines: [min, max] from the config, or when min >= max the range of
// |field| along the lines (log: its lower end kept above zero). Never empty.
std::pair<double, double> line_color_range(const FieldLinesConfig& config, const LineSet& set);

}  // namespace helio
