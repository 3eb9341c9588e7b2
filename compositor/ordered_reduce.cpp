#include "compositor/ordered_reduce.hpp"

#include <utility>

#include "compositor/over.hpp"

namespace helio {

FloatTile ordered_reduce(std::span<FloatTile> run) {
  proto::PixelBox all;
  std::size_t first = run.size();
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (run[i].empty()) continue;
    all = union_box(all, run[i].box);
    if (first == run.size()) first = i;
  }
  if (first == run.size()) return {};
  // The front tile is the start when it already covers everything; else a transparent one.
  FloatTile acc;
  std::size_t next = first;
  if (run[first].box == all) {
    acc = std::move(run[first]);
    run[first] = {};
    next = first + 1;
  } else {
    acc = transparent_tile(all);
  }
  for (std::size_t i = next; i < run.size(); ++i) {
    if (run[i].empty()) continue;
    over_into(acc, run[i]);
    run[i] = {};  // each tile's memory goes as soon as it is folded in
  }
  return acc;
}

FloatTile ordered_reduce(std::vector<FloatTile> tiles) {
  return ordered_reduce(std::span<FloatTile>(tiles));
}

}  // namespace helio
