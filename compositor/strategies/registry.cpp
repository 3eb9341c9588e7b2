// Which strategy composites which composite mode: one line per strategy.
#include "compositor/strategies/strategy.hpp"

namespace helio {

// The strategies, one file each.
Strategy ordered_tree();  // ordered_tree.cpp
Strategy depth_merge();   // depth_merge.cpp

Strategy strategy_for(proto::CompositeMode mode) {
  switch (mode) {
    case proto::CompositeMode::ordered: return ordered_tree();
    case proto::CompositeMode::abuffer: return depth_merge();
  }
  return ordered_tree();  // not reached: the decoder refuses other modes
}

}  // namespace helio
