#pragma once
// A probe, not library code: the most straightforward OpenCL ray-march of the plain loops'
// rays (plain_loops.hpp), one work-item per ray, on the device heliograph renders on. It
// measures what PoCL makes of a simple kernel, so the march's own cost can be told apart from
// the device's: trilinear sample, LUT lookup, front-to-back over; no skipping, no early
// termination, none of heliograph's exactness rules (no seam rule, no non-finite handling).
#include <vector>

#include "bench/throughput/plain_loops.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"

namespace helio::bench {

class NaiveOpenClMarch {
 public:
  // The field is read in place (CL_MEM_USE_HOST_PTR) and must outlive this object, as the
  // rays and the LUT are copied once: a frame is the kernel and the read-back only.
  NaiveOpenClMarch(OpenClRuntime& rt, const PlainField& f, const std::vector<PlainRay>& rays, const PlainLut& lut);
  // One frame: the march of every ray, waited for, and its premultiplied RGBA read back.
  void run(float ds, std::vector<float>& out);

 private:
  OpenClRuntime* rt_;
  cl::Kernel kernel_;
  cl::Buffer field_, rays_, lut_, out_;
  PlainField f_;
  PlainLut lut_info_;
  int n_rays_;
};

}  // namespace helio::bench
