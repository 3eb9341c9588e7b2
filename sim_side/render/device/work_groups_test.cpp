#include "sim_side/render/device/work_groups.hpp"

#include <gtest/gtest.h>

#include "sim_side/render/device/opencl_runtime.hpp"

namespace helio {
namespace {

TEST(WorkGroups, FollowTheKernelsPreferredMultipleWithinItsLimit) {
  auto rt = open_opencl("auto");
  const cl::Kernel k(rt->program("raymarch", exact_division_options(rt->device)), "raymarch");
  const WorkGroup2D g = image_work_group(k, rt->device);
  const std::size_t multiple = k.getWorkGroupInfo<CL_KERNEL_PREFERRED_WORK_GROUP_SIZE_MULTIPLE>(rt->device);
  const std::size_t max_items = k.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(rt->device);
  EXPECT_EQ(g.width, std::min<std::size_t>({multiple, 64, max_items}));
  EXPECT_GE(g.height, 1u);
  EXPECT_LE(g.width * g.height, max_items);
  EXPECT_LE(g.width * g.height, 64u);
  // The global range covers the footprint in whole groups.
  const cl::NDRange global = g.global(101, 37);
  EXPECT_GE(global[0], 101u);
  EXPECT_GE(global[1], 37u);
  EXPECT_EQ(global[0] % g.width, 0u);
  EXPECT_EQ(global[1] % g.height, 0u);
  EXPECT_LT(global[0] - 101, g.width);
  EXPECT_LT(global[1] - 37, g.height);
}

}  // namespace
}  // namespace helio
