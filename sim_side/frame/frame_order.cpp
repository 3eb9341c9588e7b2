#include "sim_side/frame/frame_order.hpp"

#include "sim_side/geometry/region.hpp"
#include "sim_side/geometry/visibility_order.hpp"

namespace helio {

FrameOrder frame_order(const FrameSetup& frame, std::span<const CellBox> boxes) {
  FrameOrder out;
  if (!frame.volume) {
    out.position.resize(boxes.size());
    for (std::uint32_t i = 0; i < out.position.size(); ++i) out.position[i] = i;
    return out;
  }
  std::vector<Box> world;
  for (const CellBox& c : boxes) world.push_back(world_box(frame.geometry, c, frame.geometry.dim));
  const Camera& cam = frame.volume->camera;
  const Eye eye = cam.mode == CameraMode::perspective ? Eye::perspective(cam.eye) : Eye::orthographic(cam.forward);
  VisibilityOrder vo = visibility_order(world, eye);
  out.error = std::move(vo.error);
  out.position = std::move(vo.position);
  return out;
}

}  // namespace helio
