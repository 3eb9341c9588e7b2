#include "sim_side/render/device/device_buffer.hpp"

#include <algorithm>

namespace helio {

cl::Buffer& grow(OpenClRuntime& rt, DeviceBuffer& b, std::size_t bytes, cl_mem_flags flags) {
  bytes = std::max<std::size_t>(bytes, 16);
  if (b.bytes < bytes) {
    b.buffer = cl::Buffer(rt.context, flags, bytes);
    b.bytes = bytes;
  }
  return b.buffer;
}

const cl::Buffer& block_input(OpenClRuntime& rt, DeviceBuffer& kept, const std::vector<float>& data,
                              cl::Buffer& in_place) {
  const std::size_t bytes = data.size() * sizeof(float);
  if (rt.host_memory && bytes > 0) {
    in_place = cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_USE_HOST_PTR, bytes, const_cast<float*>(data.data()));
    return in_place;
  }
  return upload(rt, kept, data);
}

}  // namespace helio
