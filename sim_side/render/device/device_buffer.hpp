#pragma once
// Device memory the renderers keep between frames, and the uploads into it. One set of rules
// for every renderer: a kept buffer only grows (a frame never reallocates what an earlier,
// larger frame already holds), is never smaller than 16 bytes (so an empty array still binds),
// and a block-sized input is used in place on a device that shares host memory.
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "sim_side/render/device/opencl.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"

namespace helio {

struct DeviceBuffer {
  cl::Buffer buffer;
  std::size_t bytes = 0;  // allocated size (0: none yet)
};

// `b` grown to at least `bytes` (its contents are lost when it grows).
cl::Buffer& grow(OpenClRuntime& rt, DeviceBuffer& b, std::size_t bytes, cl_mem_flags flags);

// `values` copied into `b` (grown as needed, read-only for the kernels); blocking.
template <class T>
cl::Buffer& upload(OpenClRuntime& rt, DeviceBuffer& b, std::span<const T> values) {
  const std::size_t bytes = values.size() * sizeof(T);
  cl::Buffer& buf = grow(rt, b, bytes, CL_MEM_READ_ONLY);
  if (bytes) rt.queue.enqueueWriteBuffer(buf, CL_TRUE, 0, bytes, values.data());
  return buf;
}
template <class T>
cl::Buffer& upload(OpenClRuntime& rt, DeviceBuffer& b, const std::vector<T>& values) {
  return upload(rt, b, std::span<const T>(values));
}

// A new read-only buffer holding `values` (at least 16 bytes), for inputs that live one frame.
template <class T>
cl::Buffer upload_once(OpenClRuntime& rt, const std::vector<T>& values) {
  const std::size_t bytes = values.size() * sizeof(T);
  cl::Buffer b(rt.context, CL_MEM_READ_ONLY, std::max<std::size_t>(16, bytes));
  if (bytes) rt.queue.enqueueWriteBuffer(b, CL_TRUE, 0, bytes, values.data());
  return b;
}

// A block-sized input (a field, a line strength) for one block's kernels: on a host-memory
// device `in_place` wraps `data` itself (the kernels only read it); elsewhere it is copied
// into `kept`.
const cl::Buffer& block_input(OpenClRuntime& rt, DeviceBuffer& kept, const std::vector<float>& data,
                              cl::Buffer& in_place);

// `count` values of a buffer mapped for reading while this lives (blocking map, unmapped on
// every exit path): on a host-memory device the kernel's own output, read without a copy.
template <class T>
class Mapped {
 public:
  Mapped(cl::CommandQueue& q, const cl::Buffer& b, std::size_t count)
      : q_(q), b_(b), count_(count),
        data_(static_cast<const T*>(q.enqueueMapBuffer(b, CL_TRUE, CL_MAP_READ, 0, count * sizeof(T)))) {}
  ~Mapped() { q_.enqueueUnmapMemObject(b_, const_cast<T*>(data_)); }
  Mapped(const Mapped&) = delete;
  Mapped& operator=(const Mapped&) = delete;
  std::span<const T> values() const { return {data_, count_}; }

 private:
  cl::CommandQueue& q_;
  const cl::Buffer& b_;
  std::size_t count_;
  const T* data_;
};
using MappedFloats = Mapped<float>;

}  // namespace helio
