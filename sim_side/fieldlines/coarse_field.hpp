#pragma once
// The coarse, replicated copy of a vector field that field lines are traced through: the
// field's physical-basis components volume-averaged over blocks of `bin` cells per axis,
// summed over all ranks with one MPI_Allreduce, so every rank holds the same numbers and
// traces the same global lines without talking to its neighbours again.
//
// Layout: coarse cell C on an axis covers the code range [C bin, min((C + 1) bin, N)) (the
// last one is short when bin does not divide N) and its value sits at the code centre of
// that range, its node. Coarse cells follow the code coordinates, so on a log-radius or
// quasi-theta grid they are not uniform in r or theta; the average weights each fine cell by
// its physical volume (sqrt(det h) times the code-cell widths in physical units), which is
// what makes it a volume average on such grids. Cartesian cells all weigh the same.
//
// A fine cell with any component NaN or infinite is left out of its coarse cell (and
// counted); a coarse cell with nothing left holds the zero vector, which tracing treats as a
// null. Sums are kept in double and rounded to float once, after the reduction, so the
// coarse field does not depend on how the grid is decomposed (except at a rounding tie).
#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/field/field_source.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio {

struct CoarseGrid {
  int dim = 3;
  int bin = 1;
  std::array<std::int64_t, 3> fine{1, 1, 1};  // simulation cells per axis (1 beyond dim)
  std::array<std::int64_t, 3> n{1, 1, 1};     // coarse cells per axis
  std::int64_t cells() const { return n[0] * n[1] * n[2]; }
  // Code coordinate of the node of coarse cell c on `axis`.
  double node(int axis, std::int64_t c) const;
  std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>(i + n[0] * (j + n[1] * k));
  }
};

CoarseGrid make_coarse_grid(const MetricGeometry& g, int bin);

// Where a code coordinate falls between nodes on one axis: nodes c0, c0 + 1 (equal when the
// axis has one node) and the weight of c0 + 1, clamped to [0, 1] (constant beyond the outer
// nodes, like the clamped ghost layer of the fine field).
struct NodeWeight {
  std::int64_t c0 = 0, c1 = 0;
  double f = 0.0;
};
NodeWeight node_weight(const CoarseGrid& g, int axis, double code);

struct CoarseField {
  CoarseGrid grid;
  std::vector<float> values;          // 3 components per coarse cell, x1 fastest
  std::int64_t non_finite_cells = 0;  // fine cells left out, over all ranks
  double max_magnitude = 0.0;         // largest |value| over the coarse cells

  Vec3 at(std::int64_t i, std::int64_t j, std::int64_t k) const {
    const float* v = values.data() + 3 * grid.index(i, j, k);
    return {v[0], v[1], v[2]};
  }
  // Trilinear (2D: bilinear) interpolation between nodes at a code point, clamped at the
  // outer nodes. A non-finite coordinate gives the zero vector.
  Vec3 sample(const Vec3& code) const;
};

struct CoarseBuild {
  std::shared_ptr<const CoarseField> field;  // null on failure
  std::string error;                         // why: the source could not provide a component
};

// Builds the coarse field of `which` from this rank's `local` blocks (global cell boxes of
// grid g). Collective over `comm` (MPI_COMM_NULL: the local blocks are the whole grid, no
// MPI): asks the source for components 1..3 one at a time and ends in one MPI_Allreduce.
// Every rank gets the same result, failure included.
// `strength` (optional) receives, from the same fetches, one ScalarBlock per local box with
// |field| over the first g.dim components in its active cells (line_strength.hpp; the ghost
// layer is left for the caller's halo fill).
CoarseBuild build_coarse_field(FieldSource& source, VectorField which, const MetricGeometry& g, int bin,
                               std::span<const CellBox> local, MPI_Comm comm,
                               std::vector<ScalarBlock>* strength = nullptr);

// Memory the coarse field costs every rank: the reduction buffer (4 doubles per coarse cell,
// freed after the reduction) and the field kept for tracing (3 floats per coarse cell).
struct CoarseFieldMemory {
  std::int64_t coarse_cells = 0;
  std::int64_t reduction_bytes = 0;
  std::int64_t field_bytes = 0;
  std::int64_t peak_bytes() const { return reduction_bytes + field_bytes; }
};
CoarseFieldMemory coarse_field_memory(const std::array<std::int64_t, 3>& cells, int dim, int bin);

}  // namespace helio
