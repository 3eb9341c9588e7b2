#pragma once
// A caller's array as the C API receives it (helio_array): element type, memory order, its
// allocated extent and ghost width per grid axis, and strides. Resolved once when the array
// is handed over, so that each render's copy is a plain strided loop.
#include <array>
#include <cstdint>
#include <string>

#include "heliograph.h"
#include "sim_side/field/block.hpp"

namespace helio::api {

struct ArrayLayout {
  const void* data = nullptr;
  bool f64 = false;
  std::array<std::int64_t, 3> ghost{0, 0, 0};
  std::array<std::int64_t, 3> stride{1, 0, 0};  // in elements, per grid axis
};

// Checks `a` against the block it is for (`box`, on a grid of `dim` axes) and fills *out.
// Returns why it cannot be used (naming the member at fault), or "" when it can.
std::string resolve_layout(const helio_array& a, const CellBox& box, int dim, ArrayLayout* out);

// Writes (or, with `add`, adds) the array's values on `view.box` into `view`, converted to
// float. `box` is the block the array covers, view.box a part of it.
void copy_block(const ArrayLayout& a, const CellBox& box, const BlockView& view, bool add);

}  // namespace helio::api
