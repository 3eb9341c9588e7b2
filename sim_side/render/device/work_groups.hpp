#pragma once
// Work-group shape of the image kernels (one work-item per footprint pixel), chosen from the
// device and kernel rather than fixed for one implementation: rows as wide as the kernel's
// preferred work-group multiple (a warp or wavefront on a GPU, the vector width on PoCL, so
// neighbouring rays read neighbouring cells together), enough rows for 64 work-items, and
// never more than the kernel allows. PoCL's CPU device (multiple 8) gets 8 x 8.
#include <cstddef>

#include "sim_side/render/device/opencl.hpp"

namespace helio {

struct WorkGroup2D {
  std::size_t width = 8, height = 8;
  // The global range covering w x h pixels, rounded up to whole groups (kernels skip the rest).
  cl::NDRange global(std::size_t w, std::size_t h) const {
    return cl::NDRange((w + width - 1) / width * width, (h + height - 1) / height * height);
  }
  cl::NDRange local() const { return cl::NDRange(width, height); }
};

WorkGroup2D image_work_group(const cl::Kernel& kernel, const cl::Device& device);

}  // namespace helio
