#pragma once
// Where the tiles of a frame go, per composite mode, defined once for both sides: the
// simulation side asks where to send a tile (tile_destinations), a compositor rank asks what
// it receives (rank_share), and the two agree because they read the same rule.
//   ordered: the tile at order position p goes whole to rank compositor_rank_for(p, N, K);
//            rank c receives the run run_of(c, N, K), whole tiles.
//   abuffer: every tile goes to every rank, cut to that rank's image strip
//            strip_rows(H, K, c); rank c receives every position, only its strip's rows.
// A new routing (e.g. for binary-swap) is a new case here, used unchanged by both sides.
#include <cstdint>
#include <vector>

#include "proto/messages.hpp"
#include "proto/routing.hpp"

namespace helio::proto {

// What routing needs of a session (its SessionBegin) and of the compositor group.
struct RoutingShape {
  CompositeMode mode = CompositeMode::ordered;
  std::uint32_t sim_ranks = 1;      // N, the order positions
  std::uint32_t compositors = 1;    // K
  std::uint32_t region_height = 0;  // H, rows of the tile canvas
};

// One compositor rank a tile goes to and what of the tile it gets.
struct TileDestination {
  std::uint32_t rank = 0;
  // true: the tile as it is (then it is the tile's only destination, so the sender may give
  // its pixels away); false: the tile cut to `rows` (proto::crop_rows), header-only where it
  // misses them, so every destination gets one tile from every simulation rank.
  bool whole_tile = true;
  RowRange rows;  // with whole_tile, the whole region
};

// The destinations of the tile at `order_position`, in rank order. Ordered: one, even for
// K = 0 (rank 0, as compositor_rank_for says); abuffer: K.
std::vector<TileDestination> tile_destinations(const RoutingShape& shape, std::uint32_t order_position);

// What compositor rank `rank` receives of every frame.
struct RankShare {
  PositionRun positions;    // the order positions whose tiles come to it, one tile each
  bool whole_tiles = true;  // they come whole; false: cut to `rows`, and a tile reaching
                            // outside them is not this rank's
  RowRange rows;            // with whole_tiles, the whole region
};
RankShare rank_share(const RoutingShape& shape, std::uint32_t rank);

}  // namespace helio::proto
