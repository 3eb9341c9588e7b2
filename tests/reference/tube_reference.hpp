#pragma once
// CPU reference for field-line tubes drawn alone (no volume; sim_side/render/volume_tubes.hpp is the
// definition), in double precision, over every segment (no buckets) and the GLOBAL strength
// field: own camera rays, own slab test on the region, the closest approach of each ray to
// each segment, the local minima along each line within the fringe, each event at its closest
// approach and owned by the lattice sample round(t / ds) when that sample lies in the region's
// [t_enter, t_exit), its coverage, its colour from the exact colormap at the trilinear strength
// of that sample (or the mono colour), its shading where the ray enters the cylinder about the
// line's local tangent, composited front to back in (t, segment) order over the background.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sim_side/geometry/box.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/fieldlines/fieldline_tracer.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "tests/reference/dome_reference.hpp"
#include "tests/reference/volume_reference.hpp"

namespace helio::reference {

struct TubeRefScene {
  std::span<const FieldLine> lines;        // world coordinates
  std::span<const float> strength;         // global |field|, cell-centred, x1 fastest
  std::array<std::int64_t, 3> cells{1, 1, 1};
  Box domain, region;
  double ds = 0.0;                         // the lattice step
  double radius_px = 2.0;
  const Colormap* colormap = nullptr;      // null: mono
  ValueNormalization norm;
  std::array<double, 3> mono{1, 1, 1};
  std::array<double, 3> background{0, 0, 0};
};

struct TubeRefImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb8;       // 3 per pixel
  std::vector<std::uint8_t> hit;        // 1 where a tube is drawn (any coverage)
  std::vector<std::uint8_t> ambiguous;  // 1 where a float renderer may decide otherwise
  std::vector<double> depth;            // the first event's t (infinity where none)
};

TubeRefImage render_tube_reference(const VolumeRefCamera& camera, const TubeRefScene& scene);

// The same under the dome's fisheye (dome_reference.hpp's rays and clip index; a pixel spans
// fov / size radians, so its world width at depth t is t fov / size).
TubeRefImage render_tube_reference(const DomeRefCamera& camera, const TubeRefScene& scene, std::int64_t k_clip);

}  // namespace helio::reference
