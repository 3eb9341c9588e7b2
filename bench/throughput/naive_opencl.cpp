#include "bench/throughput/naive_opencl.hpp"

#include <algorithm>

namespace helio::bench {
namespace {

// Written as anyone would write it first; deliberately nothing more.
constexpr const char* kSource = R"CL(
typedef struct { float o[3], d[3]; int k0, k1; } Ray;  // PlainRay

__kernel void naive_march(__global const Ray* rays, int n_rays, __global const float* f, int nx, int ny,
                          int nz, float ds, __global const float4* lut, int n_lut, float offset, float scale,
                          __global float4* out) {
  int r = get_global_id(0);
  if (r >= n_rays) return;
  Ray ray = rays[r];
  int sy = nx + 2, sz = sy * (ny + 2);
  float3 C = (float3)(0.0f);
  float A = 0.0f;
  for (int k = ray.k0; k < ray.k1; ++k) {
    float t = (float)k * ds;
    float x = ray.o[0] + t * ray.d[0] - 0.5f, y = ray.o[1] + t * ray.d[1] - 0.5f, z = ray.o[2] + t * ray.d[2] - 0.5f;
    float fx = floor(x), fy = floor(y), fz = floor(z);
    int ix = clamp((int)fx, -1, nx - 1), iy = clamp((int)fy, -1, ny - 1), iz = clamp((int)fz, -1, nz - 1);
    float wx = x - fx, wy = y - fy, wz = z - fz;
    __global const float* p = f + (ix + 1) + sy * (iy + 1) + sz * (iz + 1);
    float c00 = mix(p[0], p[1], wx), c10 = mix(p[sy], p[sy + 1], wx);
    float c01 = mix(p[sz], p[sz + 1], wx), c11 = mix(p[sz + sy], p[sz + sy + 1], wx);
    float v = mix(mix(c00, c10, wy), mix(c01, c11, wy), wz);
    float u = clamp((v - offset) * scale, 0.0f, 1.0f) * (float)(n_lut - 1);
    int i = min((int)u, n_lut - 2);
    float4 s = mix(lut[i], lut[i + 1], u - (float)i);
    float w = (1.0f - A) * s.w;
    C += w * s.xyz;
    A += w;
  }
  out[r] = (float4)(C, A);
}
)CL";

}  // namespace

NaiveOpenClMarch::NaiveOpenClMarch(OpenClRuntime& rt, const PlainField& f, const std::vector<PlainRay>& rays,
                                   const PlainLut& lut)
    : rt_(&rt), f_(f), lut_info_(lut), n_rays_(static_cast<int>(rays.size())) {
  static_assert(sizeof(PlainRay) == 32, "the kernel's Ray mirrors PlainRay");
  const cl::Program prog = rt.build_source("naive_march (bench probe)", kSource);
  kernel_ = cl::Kernel(prog, "naive_march");
  const std::size_t cells = static_cast<std::size_t>(f.n[0] + 2) * (f.n[1] + 2) * (f.n[2] + 2);
  field_ = cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_USE_HOST_PTR, cells * sizeof(float),
                      const_cast<float*>(f.data));
  rays_ = cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, std::max<std::size_t>(16, rays.size() * 32),
                     const_cast<PlainRay*>(rays.data()));
  lut_ = cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, static_cast<std::size_t>(lut.n) * 16,
                    const_cast<float*>(lut.rgba));
  out_ = cl::Buffer(rt.context, CL_MEM_WRITE_ONLY, std::max<std::size_t>(16, rays.size() * 16));
}

void NaiveOpenClMarch::run(float ds, std::vector<float>& out) {
  int a = 0;
  kernel_.setArg(a++, rays_);
  kernel_.setArg(a++, n_rays_);
  kernel_.setArg(a++, field_);
  for (int i = 0; i < 3; ++i) kernel_.setArg(a++, f_.n[i]);
  kernel_.setArg(a++, ds);
  kernel_.setArg(a++, lut_);
  kernel_.setArg(a++, lut_info_.n);
  kernel_.setArg(a++, lut_info_.offset);
  kernel_.setArg(a++, lut_info_.scale);
  kernel_.setArg(a++, out_);
  const std::size_t global = (static_cast<std::size_t>(n_rays_) + 63) / 64 * 64;
  rt_->queue.enqueueNDRangeKernel(kernel_, cl::NullRange, cl::NDRange(global), cl::NDRange(64));
  out.resize(4 * static_cast<std::size_t>(n_rays_));
  rt_->queue.enqueueReadBuffer(out_, CL_TRUE, 0, out.size() * sizeof(float), out.data());
}

}  // namespace helio::bench
