#pragma once
// Ordered binary-tree reduction with "over": tiles sorted by visibility position (front
// first) are combined pairwise, (0,1), (2,3), ... in each round, an odd one out carrying over
// to the next round, so N tiles take ceil(log2 N) rounds. Because "over" is associative, the
// result equals the front-to-back sequential fold up to float rounding, while each value
// passes through only log2 N operations rather than N.
#include <span>
#include <vector>

#include "compositor/float_tile.hpp"

namespace helio {

// Reduces a contiguous run of the visibility order, front first: the whole order, or the
// run one compositor rank owns. Runs reduced this way and then reduced again in order (as
// the daemon does across ranks) give the same image as reducing everything at once. The
// span's tiles are consumed (left moved-from). No tiles, or only empty ones: empty result.
FloatTile ordered_reduce(std::span<FloatTile> run);
FloatTile ordered_reduce(std::vector<FloatTile> tiles);

}  // namespace helio
