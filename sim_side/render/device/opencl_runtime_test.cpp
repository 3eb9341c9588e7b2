#include "sim_side/render/device/opencl_runtime.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

namespace helio {
namespace {

TEST(DeviceRequest, ParsesEveryForm) {
  DeviceRequest r;
  std::string err;
  ASSERT_TRUE(parse_device_request("auto", &r, &err));
  EXPECT_EQ(r.kind, DeviceRequest::Kind::automatic);
  ASSERT_TRUE(parse_device_request("", &r, &err));
  EXPECT_EQ(r.kind, DeviceRequest::Kind::automatic);
  ASSERT_TRUE(parse_device_request("cpu", &r, &err));
  EXPECT_EQ(r.kind, DeviceRequest::Kind::cpu);
  ASSERT_TRUE(parse_device_request("gpu", &r, &err));
  EXPECT_EQ(r.kind, DeviceRequest::Kind::gpu);
  ASSERT_TRUE(parse_device_request("1:3", &r, &err));
  EXPECT_EQ(r.kind, DeviceRequest::Kind::indexed);
  EXPECT_EQ(r.platform, 1);
  EXPECT_EQ(r.device, 3);
}

TEST(DeviceRequest, RejectsMalformedWithMessage) {
  for (const char* bad : {"GPU0", "1:", ":2", "a:b", "1:2:3", "-1:0", "fpga"}) {
    DeviceRequest r;
    std::string err;
    EXPECT_FALSE(parse_device_request(bad, &r, &err)) << bad;
    EXPECT_NE(err.find(bad), std::string::npos) << err;
  }
}

TEST(OpenClRuntime, OpensCpuDeviceAndRunsAKernel) {
  auto rt = open_opencl("cpu");
  ASSERT_TRUE(rt);
  EXPECT_NE(rt->description.find("CPU"), std::string::npos) << rt->description;
  EXPECT_TRUE(rt->host_memory) << "a CPU device works in host memory";
  cl::Program p = rt->build_source("add", "__kernel void add(__global const float* a, __global float* b) {"
                                          " size_t i = get_global_id(0); b[i] += a[i]; }");
  std::vector<float> a{1, 2, 3, 4}, b{10, 20, 30, 40};
  cl::Buffer ba(rt->context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, a.size() * sizeof(float), a.data());
  cl::Buffer bb(rt->context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, b.size() * sizeof(float), b.data());
  cl::Kernel k(p, "add");
  k.setArg(0, ba);
  k.setArg(1, bb);
  rt->queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(a.size()));
  rt->queue.enqueueReadBuffer(bb, CL_TRUE, 0, b.size() * sizeof(float), b.data());
  EXPECT_EQ(b, (std::vector<float>{11, 22, 33, 44}));
}

// render.device_threads: a sub-device of that many compute units, which still runs kernels; a
// limit at or above the device's size leaves it whole.
TEST(OpenClRuntime, ComputeUnitLimitGivesASubDevice) {
  auto whole = open_opencl("cpu");
  const cl_uint units = whole->device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
  auto all = open_opencl("cpu", 0, static_cast<int>(units) + 4);
  EXPECT_EQ(all->device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>(), units);
  EXPECT_TRUE(all->note.empty()) << all->note;
  auto one = open_opencl("cpu", 0, 1);
  EXPECT_EQ(one->device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>(), 1u) << one->note;
  if (units > 1) {
    EXPECT_TRUE(one->note.empty()) << one->note;  // PoCL's CPU device partitions by counts
  }
  cl::Program p = one->build_source("twice", "__kernel void twice(__global float* a) { a[get_global_id(0)] *= 2.0f; }");
  std::vector<float> a{1, 2, 3};
  cl::Buffer b(one->context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, a.size() * sizeof(float), a.data());
  cl::Kernel k(p, "twice");
  k.setArg(0, b);
  one->queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(a.size()));
  one->queue.enqueueReadBuffer(b, CL_TRUE, 0, a.size() * sizeof(float), a.data());
  EXPECT_EQ(a, (std::vector<float>{2, 4, 6}));
}

TEST(OpenClRuntime, BuildFailureCarriesTheCompilerLog) {
  auto rt = open_opencl("auto");
  try {
    rt->build_source("broken", "__kernel void f(__global float* x) { x[0] = undefined_name; }");
    FAIL() << "a broken kernel built";
  } catch (const OpenClError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("kernels/broken.cl"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undefined_name"), std::string::npos) << msg;
  }
}

TEST(OpenClRuntime, UnknownEmbeddedProgramIsAnError) {
  auto rt = open_opencl("auto");
  EXPECT_THROW(rt->program("no_such_kernel_file"), OpenClError);
}

TEST(OpenClRuntime, NoMatchingDeviceListsWhatExists) {
  try {
    open_opencl("7:7");
    FAIL() << "device 7:7 opened";
  } catch (const OpenClError& e) {
    EXPECT_NE(std::string(e.what()).find("available"), std::string::npos) << e.what();
  }
}

TEST(OpenClRuntime, EnvironmentOverridesTheSetting) {
  ::setenv("HELIO_OPENCL_DEVICE", "bogus", 1);
  EXPECT_THROW(open_opencl("cpu"), OpenClError);
  ::unsetenv("HELIO_OPENCL_DEVICE");
  EXPECT_NO_THROW(open_opencl("cpu"));
}

}  // namespace
}  // namespace helio
