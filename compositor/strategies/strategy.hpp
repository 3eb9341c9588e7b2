#pragma once
// Compositing strategies, a named concept as in IceT: how the compositor ranks turn the
// pieces of a frame each one holds (frame_assembler) into the frame at the root. A strategy
// is a name and one function; the session's composite mode picks it (strategy_for).
//
// Adding one (binary-swap, radix-k, ...) is one new file in this folder defining its
// Strategy, plus its line in registry.cpp; the routing of tiles to ranks it expects is a
// case in proto/composite_routing.hpp. The building blocks the strategies put together
// (ordered_reduce, abuffer_merge, tree_reduce) stay in compositor/, beside their tests.
#include <cstdint>
#include <mpi.h>

#include "compositor/frame_assembler.hpp"
#include "compositor/tree_reduce.hpp"
#include "proto/composite_routing.hpp"

namespace helio {

// Where a strategy runs: the group, this rank in it, and the session's routing.
struct StrategyContext {
  MPI_Comm comm = MPI_COMM_NULL;  // MPI_COMM_NULL for a one-rank group: nothing to exchange
  std::uint32_t rank = 0;
  proto::RoutingShape routing;    // what each rank received (proto::rank_share)
  int tag = 0;                    // MPI tag of the strategy's traffic on comm
  TreeEncoding encoding = TreeEncoding::float32;  // pixels between ranks
};

struct Strategy {
  const char* name = "";
  // Reduces this rank's part of `frame` (its tiles or fragments, simulation ranks and bytes
  // are consumed; overlay and times are left for the caller) together with the other ranks'.
  // Every rank calls it for the same frame in the same order; rank 0's result holds the frame,
  // the others' an empty part.
  TreeResult (*composite)(AssembledFrame& frame, const StrategyContext& context) = nullptr;
};

// The strategy of a composite mode (registry.cpp).
Strategy strategy_for(proto::CompositeMode mode);

}  // namespace helio
