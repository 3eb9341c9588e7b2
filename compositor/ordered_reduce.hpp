#pragma once
// Ordered reduction with "over": tiles sorted by visibility position (front first) are folded
// front to back into one buffer covering the union of their boxes. Every tile pixel is read
// once and nothing is allocated but the result, so the cost follows the tiles' pixels, not
// their number. (A pairwise tree of "over"s allocates a union box per pair, and with the
// visibility order scattering neighbours over the image those boxes are most of the region at
// each of its log2 N levels.) In float the fold's rounding stays far below one 8-bit step for
// any depth a frame has.
#include <span>
#include <vector>

#include "compositor/float_tile.hpp"

namespace helio {

// Reduces a contiguous run of the visibility order, front first: the whole order, or the
// run one compositor rank owns. Runs reduced this way and then reduced again in order (as
// the daemon does across ranks) give the same image as reducing everything at once. The
// span's tiles are consumed (left empty). No tiles, or only empty ones: empty
// result.
FloatTile ordered_reduce(std::span<FloatTile> run);
FloatTile ordered_reduce(std::vector<FloatTile> tiles);

}  // namespace helio
