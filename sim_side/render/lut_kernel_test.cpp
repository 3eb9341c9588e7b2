// kernels/lut.cl must compute what sim_side/render/transfer_function.hpp defines.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "kernels/kernel_sources.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {
namespace {

TEST(LutKernel, MatchesTheHostTransferFunction) {
  auto rt = open_opencl("auto");
  const std::string src = kernel_program_source("lut") + R"CL(
    __kernel void probe(__global const float* v, __global const float4* lut, Normalization n,
                        __global float4* out) {
      size_t i = get_global_id(0);
      out[i] = helio_lookup(lut, n.n_lut, helio_normalize(n, v[i]));
    })CL";
  cl::Program prog = rt->build_source("lut_probe", src);
  const Colormap* map = find_colormap("cmr.fusion");
  ASSERT_NE(map, nullptr);
  const AlphaPoint ramp[] = {{0.0, 0.0}, {0.3, 0.1}, {1.0, 0.7}};
  const float inf = std::numeric_limits<float>::infinity();
  for (bool log : {false, true}) {
    const auto lut = build_volume_lut(*map, ramp, 37, 0.7);
    const auto norm = make_normalization(log ? 0.01 : -2.0, 5.0, log);
    std::vector<float> values{-3.f, -0.f, 0.f, 1e-30f, 0.01f, 0.5f, 1.f, 2.2f, 4.99f, 5.f, 7.f, inf, -inf, std::nanf("")};
    for (int i = 0; i < 200; ++i) values.push_back(-2.5f + 0.04f * static_cast<float>(i));
    struct {
      cl_float offset, scale;
      cl_int log_scale, n_lut;
    } cn{static_cast<float>(norm.offset), static_cast<float>(norm.scale), log ? 1 : 0, static_cast<cl_int>(lut.size())};
    cl::Buffer bv(rt->context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, values.size() * 4, values.data());
    cl::Buffer bl(rt->context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, lut.size() * 16, const_cast<Rgba*>(lut.data()));
    cl::Buffer bo(rt->context, CL_MEM_WRITE_ONLY, values.size() * 16);
    cl::Kernel k(prog, "probe");
    k.setArg(0, bv);
    k.setArg(1, bl);
    k.setArg(2, sizeof(cn), &cn);
    k.setArg(3, bo);
    rt->queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(values.size()));
    std::vector<Rgba> out(values.size());
    rt->queue.enqueueReadBuffer(bo, CL_TRUE, 0, out.size() * 16, out.data());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Rgba want = lookup_value(lut, norm, values[i]);
      EXPECT_NEAR(out[i].r, want.r, 2e-6) << "v=" << values[i] << " log=" << log;
      EXPECT_NEAR(out[i].g, want.g, 2e-6) << "v=" << values[i];
      EXPECT_NEAR(out[i].b, want.b, 2e-6) << "v=" << values[i];
      EXPECT_NEAR(out[i].a, want.a, 2e-6) << "v=" << values[i];
    }
  }
}

}  // namespace
}  // namespace helio
