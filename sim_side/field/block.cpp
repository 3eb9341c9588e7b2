#include "sim_side/field/block.hpp"

#include <algorithm>
#include <cmath>

namespace helio {

CellBox intersect(const CellBox& a, const CellBox& b) {
  CellBox r;
  for (int ax = 0; ax < 3; ++ax) {
    const std::int64_t lo = std::max(a.lo[ax], b.lo[ax]);
    const std::int64_t hi = std::min(a.lo[ax] + a.n[ax], b.lo[ax] + b.n[ax]);
    r.lo[ax] = lo;
    r.n[ax] = std::max<std::int64_t>(0, hi - lo);
  }
  return r;
}

ScalarBlock::ScalarBlock(const CellBox& b, int dimension) : box(b), dim(dimension) {
  const auto e = extent();
  data.assign(static_cast<std::size_t>(e[0] * e[1] * e[2]), 0.0f);
}

std::array<std::int64_t, 3> ScalarBlock::extent() const {
  return {box.n[0] + 2 * ghost(0), box.n[1] + 2 * ghost(1), box.n[2] + 2 * ghost(2)};
}

std::size_t ScalarBlock::index(const std::array<std::int64_t, 3>& c) const {
  const auto e = extent();
  const std::int64_t i = c[0] - box.lo[0] + ghost(0);
  const std::int64_t j = c[1] - box.lo[1] + ghost(1);
  const std::int64_t k = c[2] - box.lo[2] + ghost(2);
  return static_cast<std::size_t>(i + e[0] * (j + e[1] * k));
}

BlockView ScalarBlock::active() {
  const auto e = extent();
  BlockView v;
  v.box = box;
  v.stride = {1, e[0], e[0] * e[1]};
  v.data = data.data() + index(box.lo);
  return v;
}

std::int64_t count_non_finite(const ScalarBlock& b) {
  std::int64_t n = 0;
  for (std::int64_t k = b.box.lo[2]; k < b.box.lo[2] + b.box.n[2]; ++k)
    for (std::int64_t j = b.box.lo[1]; j < b.box.lo[1] + b.box.n[1]; ++j) {
      const float* row = b.data.data() + b.index({b.box.lo[0], j, k});
      for (std::int64_t i = 0; i < b.box.n[0]; ++i) n += std::isfinite(row[i]) ? 0 : 1;
    }
  return n;
}

}  // namespace helio
