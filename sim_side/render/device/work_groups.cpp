#include "sim_side/render/device/work_groups.hpp"

#include <algorithm>

namespace helio {

WorkGroup2D image_work_group(const cl::Kernel& kernel, const cl::Device& device) {
  constexpr std::size_t kTarget = 64;  // work-items per group
  const std::size_t max_items = std::max<std::size_t>(1, kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device));
  const std::size_t multiple =
      std::max<std::size_t>(1, kernel.getWorkGroupInfo<CL_KERNEL_PREFERRED_WORK_GROUP_SIZE_MULTIPLE>(device));
  WorkGroup2D g;
  g.width = std::min({multiple, kTarget, max_items});
  g.height = std::max<std::size_t>(1, std::min(kTarget, max_items) / g.width);
  return g;
}

}  // namespace helio
