#pragma once
// The analytic fields the accuracy benchmark renders, and their split into blocks.
//
// A field is a function of the global cell index, sampled at cell centres: the 3D one keeps
// its whole global array (the reference renderer marches over it); blocks are cut from the
// function with their ghost layer, clamped at the global boundary, which is what the halo
// exchange fills for a block of a real decomposition.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/geometry/box.hpp"

namespace helio::bench {

struct AnalyticField {
  std::string name;
  std::array<std::int64_t, 3> cells{1, 1, 1};
  Box world;                  // the grid's physical box
  std::vector<float> values;  // the global array, x fastest (what the reference samples)
  float at(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return values[static_cast<std::size_t>(i + cells[0] * (j + cells[1] * k))];
  }
};

// Three Gaussian blobs, a thin spherical shell and a fine modulation on top, in [0, ~1.2]
// over [-1, 1]^3: about half of the box maps below the ramps' threshold (empty space), and
// the shell (about 5 cells thick at 256^3) needs fine sampling to converge.
AnalyticField structured_field(std::int64_t n);

// Turbulence of sorts: 48 seeded random Fourier modes, |n| <= 8 per axis, amplitudes falling
// as |k|^(-11/6) (a k^(-5/3) spectrum), values about 0.5 +- 0.5: dense, structure at every scale.
AnalyticField turbulent_field(std::int64_t n);

// A pattern in (x, y) repeated along z: every slab of the box along z renders to the same
// tile, which is what lets the wire benchmark stand in for thousands of subdomains with one.
// `cells` is n x n x 1; the renderer's grid may give it any number of cells along z.
AnalyticField extruded_pattern(std::int64_t n);

// The block on `box` (ghost layer included, indices clamped to the field's global cells
// along x and y, and to [0, cells_z) along z), for a grid of `cells_z` cells along z.
// An extruded field (one cell along z) repeats along z at any cells_z.
ScalarBlock block_of(const AnalyticField& field, const CellBox& box, std::int64_t cells_z);

// n_slabs boxes splitting a grid of cells_x x cells_y x cells_z cells along z, low z first.
std::vector<CellBox> z_slabs(std::int64_t cells_x, std::int64_t cells_y, std::int64_t cells_z, int n_slabs);

}  // namespace helio::bench
