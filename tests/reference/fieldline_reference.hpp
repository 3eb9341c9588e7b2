#pragma once
// CPU reference for the field lines drawn over a 2D frame (sim_side/fieldlines/slice_lines.hpp is the
// definition), in double precision over the GLOBAL strength field: the pixel's sample point
// from reference::slice_point, psi between nodes (FluxFunction::sample, the definition of the
// contoured function), the screen gradient and nearest level, or the nearest pixel-space
// segment by brute force over all of them (no buckets), the coverage ramp, the exact
// colormap, then "over" the background and 8 bits like the compositor.
#include <array>
#include <span>

#include "sim_side/color/colormap.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/fieldlines/slice_lines.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "tests/reference/slice_reference.hpp"

namespace helio::reference {

struct LineImage {
  SliceImage image;              // background where no line is
  std::vector<float> coverage;   // per pixel, in [0, 1]
};

// Lines alone (no heatmap). `map` null: the overlay's monochrome colour.
LineImage render_slice_lines(const SliceView& view, const MetricGeometry& grid, std::span<const float> strength,
                             const SliceLineOverlay& lines, const Colormap* map, const ValueNormalization& norm,
                             const std::array<double, 3>& background);

}  // namespace helio::reference
