// Ordered sessions: each rank holds a contiguous run of the visibility order, folds it front
// to back (ordered_reduce), and the ordered binary tree (tree_reduce) puts the runs over
// each other in rank order, which is visibility order.
#include "compositor/ordered_reduce.hpp"
#include "compositor/strategies/strategy.hpp"

namespace helio {
namespace {

TreeResult composite(AssembledFrame& frame, const StrategyContext& context) {
  TreePart part;
  part.tile = ordered_reduce(std::move(frame.tiles));
  part.sim_ranks = std::move(frame.sim_ranks);
  part.bytes = frame.bytes;
  if (context.comm == MPI_COMM_NULL) return {std::move(part), {}, {}};
  return tree_reduce(std::move(part), context.comm, context.tag, context.encoding);
}

}  // namespace

Strategy ordered_tree() { return {"ordered-tree", composite}; }

}  // namespace helio
