#include "sim_side/geometry/render_mode.hpp"

#include "sim_side/geometry/metric.hpp"

namespace helio {

ModeChoice choose_render_mode(int dim, Metric metric) {
  const std::string run = std::to_string(dim) + "D " + metric_name(metric);
  const bool cartesian = metric == Metric::minkowski;
  if (dim == 3 && cartesian) return {RenderMode::volume, run + ": volume ray-march"};
  if (dim == 2 && cartesian) return {RenderMode::flat_slice, run + ": flat x-y slice"};
  if (dim == 2) return {RenderMode::meridional_slice, run + ": meridional r-theta slice"};
  if (dim == 1) return {RenderMode::none, run + ": rendering is off (a 1D run has no image to draw)"};
  if (dim == 3)
    return {RenderMode::none, run + ": rendering is off (only Cartesian 3D grids are ray-marched)"};
  return {RenderMode::none, run + ": rendering is off (unsupported dimension)"};
}

const char* render_mode_name(RenderMode mode) {
  switch (mode) {
    case RenderMode::none: return "none";
    case RenderMode::volume: return "volume";
    case RenderMode::flat_slice: return "flat slice";
    case RenderMode::meridional_slice: return "meridional slice";
  }
  return "none";
}

}  // namespace helio
