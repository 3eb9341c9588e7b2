#pragma once
// Each block's place in a frame's visibility order (0 = front). Ordered 3D frames sort the
// run's blocks by the k-d split planes as the camera sees them; 2D tiles are disjoint and dome
// fragments merge by depth, so there every block keeps its index.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim_side/field/block.hpp"
#include "sim_side/frame/frame_setup.hpp"

namespace helio {

struct FrameOrder {
  std::vector<std::uint32_t> position;  // per block of `boxes`
  std::string error;                    // the boxes do not form a k-d decomposition
};

// `boxes`: every block of the run (all ranks), in their global order.
FrameOrder frame_order(const FrameSetup& frame, std::span<const CellBox> boxes);

}  // namespace helio
