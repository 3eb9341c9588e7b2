#pragma once
// Copying a block's values (x1 fastest, box.cells() of them) into heliograph's staging view.
#include <cstddef>
#include <vector>

#include "sim_side/field/block.hpp"

namespace helio::demo {

template <class T>
void store(const std::vector<T>& values, const BlockView& out) {
  std::size_t n = 0;
  for (std::int64_t k = 0; k < out.box.n[2]; ++k)
    for (std::int64_t j = 0; j < out.box.n[1]; ++j)
      for (std::int64_t i = 0; i < out.box.n[0]; ++i) out.at(i, j, k) = static_cast<float>(values[n++]);
}

}  // namespace helio::demo
