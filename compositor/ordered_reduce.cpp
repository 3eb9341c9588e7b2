#include "compositor/ordered_reduce.hpp"

#include <utility>

#include "compositor/over.hpp"

namespace helio {

FloatTile ordered_reduce(std::span<FloatTile> run) {
  const std::size_t n = run.size();
  if (n == 0) return {};
  // In round k, slot i (a multiple of 2^(k+1)) absorbs slot i + 2^k: the partial result of
  // the next 2^k tiles, which lies behind it. Slots stay in visibility order throughout.
  for (std::size_t stride = 1; stride < n; stride *= 2)
    for (std::size_t i = 0; i + stride < n; i += 2 * stride)
      run[i] = over(std::move(run[i]), std::move(run[i + stride]));
  return std::move(run[0]);
}

FloatTile ordered_reduce(std::vector<FloatTile> tiles) {
  return ordered_reduce(std::span<FloatTile>(tiles));
}

}  // namespace helio
