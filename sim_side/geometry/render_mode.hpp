#pragma once
// Which renderer a run gets, decided by the grid's dimension and metric alone:
//   3D minkowski                    -> volume (ray-march)
//   2D minkowski                    -> flat slice (the x-y plane)
//   2D spherical-type (spherical, qspherical, kerr_schild, qkerr_schild, kerr_schild_0)
//                                   -> meridional slice (the r-theta half-plane as X-Z)
//   1D, or 3D non-Cartesian         -> none
#include <string>

#include "sim_side/config/config.hpp"

namespace helio {

enum class RenderMode { none, volume, flat_slice, meridional_slice };

struct ModeChoice {
  RenderMode mode = RenderMode::none;
  std::string reason;  // one line for the info log, e.g. "2D qspherical: meridional slice"
};

ModeChoice choose_render_mode(int dim, Metric metric);
inline ModeChoice choose_render_mode(const GridConfig& grid) { return choose_render_mode(grid.dim(), grid.metric); }

const char* render_mode_name(RenderMode mode);  // "none", "volume", "flat slice", "meridional slice"

}  // namespace helio
