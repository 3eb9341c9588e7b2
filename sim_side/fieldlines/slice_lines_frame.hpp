#pragma once
// Everything a 2D frame needs to draw its field lines, built from the coarse field: the flux
// function and its contours (flat frames) or the traced meridional streamlines as pixel
// segments (meridional frames), and the line style from [render.fieldlines].
// Colour range when min >= max: the |field| range along the traced lines (meridional), or
// over the coarse nodes of the grid (contours: every node lies on some contour).
#include <memory>
#include <string>

#include "sim_side/geometry/box.hpp"
#include "sim_side/fieldlines/coarse_field.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/fieldlines/fieldline_geometry.hpp"
#include "sim_side/fieldlines/flux_function.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/fieldlines/line_style.hpp"
#include "sim_side/fieldlines/slice_lines.hpp"
#include "sim_side/geometry/slice_view.hpp"

namespace helio {

struct SliceLinesFrame {
  std::shared_ptr<const FluxFunction> flux;  // contours
  FrameLines lines;                          // meridional
  SliceLineOverlay overlay;                  // style, flux / segments; strength left to the caller
  double color_min = 0.0, color_max = 1.0;
  double data_min = 1.0, data_max = 0.0;  // the strengths' own span (FieldLineFrame's)
  std::string error;                         // e.g. an unknown colormap; nothing to draw then
};

// `region`: the resolved render region (physical coordinates of the grid).
SliceLinesFrame build_slice_lines(const CoarseField& field, const MetricGeometry& grid, const SliceView& view,
                                  const Box& region, const FieldLinesConfig& config, int n_lut);

}  // namespace helio
