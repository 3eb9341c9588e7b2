#pragma once
// A rank's local block of the global grid and the staging buffer heliograph samples from:
// the block's active cells plus one ghost layer on every side, x1 fastest. Boxes are in
// global cell indices, so neighbouring blocks share faces exactly.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace helio {

struct CellBox {
  std::array<std::int64_t, 3> lo{0, 0, 0};  // first cell per axis
  std::array<std::int64_t, 3> n{1, 1, 1};   // cells per axis (1 on unused axes)
  std::int64_t cells() const { return n[0] * n[1] * n[2]; }
  bool contains(const std::array<std::int64_t, 3>& c) const {
    for (int a = 0; a < 3; ++a)
      if (c[a] < lo[a] || c[a] >= lo[a] + n[a]) return false;
    return true;
  }
  bool operator==(const CellBox&) const = default;
};

// Intersection of two boxes; n is 0 on some axis when they do not overlap.
CellBox intersect(const CellBox& a, const CellBox& b);

// Where a FieldSource writes one scalar: the active cells of `box`, element (i, j, k) of the
// box (0-based, local) at data[i * stride[0] + j * stride[1] + k * stride[2]].
struct BlockView {
  float* data = nullptr;
  CellBox box;
  std::array<std::ptrdiff_t, 3> stride{1, 0, 0};
  float& at(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return data[i * stride[0] + j * stride[1] + k * stride[2]];
  }
};

// One scalar on a block with its ghost layer. `dim` axes carry ghosts; the others have n = 1
// and no ghost, so a 2D block is a plane, not a slab of three.
struct ScalarBlock {
  CellBox box;
  int dim = 3;
  std::vector<float> data;  // (n0 + 2g0) * (n1 + 2g1) * (n2 + 2g2), x1 fastest

  ScalarBlock() = default;
  ScalarBlock(const CellBox& b, int dimension);  // zero-filled
  // On `storage` (a spare buffer, resized): its values are left as they were (the caller
  // zeroes or writes them).
  ScalarBlock(const CellBox& b, int dimension, std::vector<float>&& storage);
  // Stored size per axis, ghosts included. Inline with index(): the halo fill and the tests
  // call them per cell.
  std::array<std::int64_t, 3> extent() const {
    return {box.n[0] + 2 * ghost(0), box.n[1] + 2 * ghost(1), box.n[2] + 2 * ghost(2)};
  }
  int ghost(int axis) const { return axis < dim ? 1 : 0; }
  // Storage index of global cell c (ghost cells allowed: one outside the box).
  std::size_t index(const std::array<std::int64_t, 3>& c) const {
    const auto e = extent();
    const std::int64_t i = c[0] - box.lo[0] + ghost(0), j = c[1] - box.lo[1] + ghost(1), k = c[2] - box.lo[2] + ghost(2);
    return static_cast<std::size_t>(i + e[0] * (j + e[1] * k));
  }
  float& at(const std::array<std::int64_t, 3>& c) { return data[index(c)]; }
  float at(const std::array<std::int64_t, 3>& c) const { return data[index(c)]; }
  BlockView active();  // the view a FieldSource fills
};

// row(first, n) for every row of the block's active cells, x1 fastest: `first` points at
// the row's first active value, n = box.n[0] values follow.
template <class Row>
void for_each_active_row(const ScalarBlock& b, Row&& row) {
  const auto e = b.extent();
  const std::int64_t g[3] = {b.ghost(0), b.ghost(1), b.ghost(2)};
  for (std::int64_t k = g[2]; k < e[2] - g[2]; ++k)
    for (std::int64_t j = g[1]; j < e[1] - g[1]; ++j)
      row(b.data.data() + static_cast<std::size_t>(e[0] * (j + e[1] * k) + g[0]), b.box.n[0]);
}

// One pass over a block: the NaN / Inf values among its active cells (drawn transparent and
// counted), and the range of the finite values of all its cells, ghosts included (what a
// sample can interpolate from); lo > hi when no cell is finite. `threads` > 1 splits the
// planes among as many threads (the pass is bound by its selects, not by memory).
struct BlockScan {
  std::int64_t non_finite = 0;
  float lo = std::numeric_limits<float>::infinity(), hi = -std::numeric_limits<float>::infinity();
};
BlockScan scan_block(const ScalarBlock& block, int threads = 1);
// Runs part(0) .. part(parts - 1) on as many threads (the caller's among them) and merges the
// scans they return: the counts added, the ranges joined.
BlockScan scan_in_parts(int parts, const std::function<BlockScan(int)>& part);
// The same over the active cells alone (what the simulation holds, not its neighbours'
// copies): the range a scene's automatic colour range is reduced from. `positive_only`: the
// range of the finite values > 0 (a log scene's); the non-finite count is the same either way.
BlockScan scan_active(const ScalarBlock& block, bool positive_only);

}  // namespace helio
