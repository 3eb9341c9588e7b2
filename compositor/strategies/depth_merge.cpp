// A-buffer (dome) sessions: each rank holds every simulation rank's fragments for its own
// image strip and merges them per pixel by depth (abuffer_merge). The strips are disjoint, so
// the same tree (tree_reduce) only joins them: its "over" never meets two covered pixels.
#include "compositor/abuffer_merge.hpp"
#include "compositor/strategies/strategy.hpp"

namespace helio {
namespace {

TreeResult composite(AssembledFrame& frame, const StrategyContext& context) {
  const proto::RowRange strip = proto::rank_share(context.routing, context.rank).rows;
  TreePart part;
  part.tile = merge_abuffer_rows(frame.fragments, strip.y0, strip.y1);
  part.sim_ranks = std::move(frame.sim_ranks);
  part.bytes = frame.bytes;
  if (context.comm == MPI_COMM_NULL) return {std::move(part), {}, {}};
  return tree_reduce(std::move(part), context.comm, context.tag, context.encoding);
}

}  // namespace

Strategy depth_merge() { return {"depth-merge", composite}; }

}  // namespace helio
