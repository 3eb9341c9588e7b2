#pragma once
// Splitting a global grid into blocks: what a simulation (or the demo, or a test) does
// before handing heliograph its local boxes.
#include <array>
#include <cstdint>
#include <vector>

#include "sim_side/field/block.hpp"

namespace helio {

// Cuts each axis at the given global cell indices (strictly inside the grid, increasing);
// blocks come x1 fastest. Uneven sizes are fine.
std::vector<CellBox> split_at(const CellBox& global, const std::array<std::vector<std::int64_t>, 3>& cuts);

// parts[a] nearly equal pieces per axis (sizes differ by at most one cell).
std::vector<CellBox> split_even(const CellBox& global, const std::array<int, 3>& parts);

}  // namespace helio
