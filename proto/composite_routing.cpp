#include "proto/composite_routing.hpp"

namespace helio::proto {

std::vector<TileDestination> tile_destinations(const RoutingShape& shape, std::uint32_t order_position) {
  std::vector<TileDestination> out;
  if (shape.mode == CompositeMode::abuffer) {
    // Image strips: the dome's fragments merge per pixel, so a rank needs every rank's
    // fragments for its rows and nothing else.
    out.reserve(shape.compositors);
    for (std::uint32_t c = 0; c < shape.compositors; ++c)
      out.push_back({c, false, strip_rows(shape.region_height, shape.compositors, c)});
    return out;
  }
  out.push_back({compositor_rank_for(order_position, shape.sim_ranks, shape.compositors), true,
                 RowRange{0, shape.region_height}});
  return out;
}

RankShare rank_share(const RoutingShape& shape, std::uint32_t rank) {
  if (shape.mode == CompositeMode::abuffer)
    return {PositionRun{0, shape.sim_ranks}, false, strip_rows(shape.region_height, shape.compositors, rank)};
  return {run_of(rank, shape.sim_ranks, shape.compositors), true, RowRange{0, shape.region_height}};
}

}  // namespace helio::proto
