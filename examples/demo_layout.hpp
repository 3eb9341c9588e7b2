#pragma once
// How the demo spreads the global grid over its ranks: [demo] decomposition (ranks per axis,
// their product = the number of ranks), or MPI_Dims_create's balanced choice. Blocks are as
// even as the cell counts allow (sizes differ by at most one cell); rank r owns block r, x1
// fastest.
#include <array>
#include <optional>
#include <vector>

#include "examples/demo_options.hpp"
#include "sim_side/field/block.hpp"

namespace helio::demo {

struct Layout {
  std::array<int, 3> parts{1, 1, 1};
  std::vector<CellBox> boxes;       // one per rank
  std::optional<Diagnostic> error;  // names demo.decomposition (with its line when given)
};

// Calls MPI_Dims_create (MPI must be initialized) only when no decomposition is given.
Layout choose_layout(const GridConfig& grid, const DemoOptions& options, int ranks);

}  // namespace helio::demo
