// Which strategy composites which composite mode: one line per strategy.
#include "compositor/strategies/strategy.hpp"

namespace helio {

Strategy strategy_for(proto::CompositeMode mode) {
  switch (mode) {
    case proto::CompositeMode::ordered: return ordered_tree();
    case proto::CompositeMode::abuffer: return depth_merge();
  }
  return ordered_tree();  // not reached: the decoder refuses other modes
}

}  // namespace helio
