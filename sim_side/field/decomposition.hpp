#pragma once
// Splitting a global grid into blocks: what a simulation (or the demo, or a test) does
// before handing heliograph its local boxes.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"

namespace helio {

// Cuts each axis at the given global cell indices (strictly inside the grid, increasing);
// blocks come x1 fastest. Uneven sizes are fine.
std::vector<CellBox> split_at(const CellBox& global, const std::array<std::vector<std::int64_t>, 3>& cuts);

// parts[a] nearly equal pieces per axis (sizes differ by at most one cell).
std::vector<CellBox> split_even(const CellBox& global, const std::array<int, 3>& parts);

// Why `boxes` cannot be a decomposition of `global`: an empty box, one reaching outside it,
// or cells that do not add up to the grid's (a gap or an overlap); "" when they can. Linear
// in the number of boxes (an overlap that exactly fills a gap of the same size goes unseen).
std::string decomposition_error(const std::vector<CellBox>& boxes, const CellBox& global);

}  // namespace helio
