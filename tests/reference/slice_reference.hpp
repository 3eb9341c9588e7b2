#pragma once
// CPU reference for the 2D slice modes, in double precision, over the GLOBAL field (no
// blocks): the single-domain truth the slice kernel is measured against. It follows the map
// defined in sim_side/geometry/slice_view.hpp with its own code (pixel -> world, dome projections,
// r/theta, bilinear sampling); from sim_side it uses only the metric's double-precision axis
// maps (code_from_physical, the definition of the grid) and the exact transfer function
// (colormap evaluate, normalize), never the LUT, the kernel or the host renderer.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sim_side/color/colormap.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio::reference {

struct SlicePoint {
  bool inside = false;  // in the frame's disk (domes), in the drawn half (no mirror) and the grid
  double c0 = 0.0, c1 = 0.0;  // code coordinates (meaningful when inside)
  double x = 0.0, y = 0.0;    // the world point: (x, y), or (X, Z) of a meridional frame
};

// Where continuous pixel position (px, py) samples (pixel (i, j) has its centre at
// (i + 0.5, j + 0.5)); usable off-centre to find how far a pixel is from an edge.
SlicePoint slice_point(const SliceView& view, const MetricGeometry& grid, double px, double py);

// Bilinear value at code point (c0, c1) of cell-centred values (N0 x N1, x1 fastest) with
// indices clamped at the grid's boundary.
double bilinear(const MetricGeometry& grid, std::span<const float> values, double c0, double c1);

struct SliceImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;   // 3 bytes per pixel, top row first, background applied
  std::vector<std::uint8_t> drawn; // 1 where the pixel shows the field
  std::uint64_t non_finite = 0;    // inside pixels whose sample was NaN or infinite
};

// The frame: inside pixels show the colormap at normalize(norm, sample), others the background;
// 8 bits by rounding to nearest (halves up), like the compositor's finalize.
SliceImage render_slice(const SliceView& view, const MetricGeometry& grid, std::span<const float> values,
                        const Colormap& map, const ValueNormalization& norm, const std::array<double, 3>& background);

}  // namespace helio::reference
