// kernels/quasi_theta.cl (float) must invert the quasi-spherical theta map as quasi_eta()
// in sim_side/geometry/metric.hpp (double) does, over the whole range of theta and h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "kernels/kernel_sources.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"

namespace helio {
namespace {


std::vector<float> probe_thetas() {
  std::vector<float> t;
  const int n = 40000;
  for (int i = 0; i <= n; ++i) t.push_back(static_cast<float>(std::numbers::pi * i / n));
  // The poles and the equator, where Theta is flat for h = -1/2 and h = 1.
  for (float base : {0.0f, static_cast<float>(std::numbers::pi / 2), static_cast<float>(std::numbers::pi)}) {
    float up = base, down = base;
    for (int k = 0; k < 64; ++k) {
      up = std::nextafter(up, 4.0f);
      down = std::nextafter(down, -1.0f);
      t.push_back(up);
      t.push_back(down);
    }
    for (double e = 1e-7; e < 0.1; e *= 1.7) {
      t.push_back(static_cast<float>(base + e));
      t.push_back(static_cast<float>(base - e));
    }
  }
  for (float tiny : {1e-38f, 1e-30f, 1e-20f, 1e-10f}) t.push_back(tiny);
  return t;
}

TEST(QuasiThetaKernel, InvertsLikeTheDoubleDefinition) {
  auto rt = open_opencl("auto");
  const std::string src = kernel_program_source("quasi_theta") + R"CL(
    __kernel void probe(__global const float* theta, float h, __global float* eta) {
      size_t i = get_global_id(0);
      eta[i] = helio_quasi_eta(theta[i], h);
    })CL";
  cl::Program prog = rt->build_source("quasi_theta_probe", src);
  const std::vector<float> theta = probe_thetas();
  cl::Buffer bt(rt->context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, theta.size() * 4, const_cast<float*>(theta.data()));
  cl::Buffer be(rt->context, CL_MEM_WRITE_ONLY, theta.size() * 4);
  for (double h : {-0.5, -0.49, -0.3, -0.1, 0.0, 0.05, 0.3, 0.5, 0.8, 0.99, 1.0}) {
    cl::Kernel k(prog, "probe");
    k.setArg(0, bt);
    k.setArg(1, static_cast<float>(h));
    k.setArg(2, be);
    rt->queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(theta.size()));
    std::vector<float> eta(theta.size());
    rt->queue.enqueueReadBuffer(be, CL_TRUE, 0, eta.size() * 4, eta.data());
    double worst_eta = 0, worst_res = 0, worst_at = 0;
    for (std::size_t i = 0; i < theta.size(); ++i) {
      const double hf = static_cast<float>(h);  // the kernel sees h in float
      const double t = theta[i];
      const double want = quasi_eta(t, hf);
      ASSERT_TRUE(std::isfinite(eta[i])) << "theta=" << t << " h=" << h;
      ASSERT_GE(eta[i], 0.0f);
      ASSERT_LE(eta[i], static_cast<float>(std::numbers::pi));
      const double err = std::abs(eta[i] - want);
      // Residual in theta: how far Theta of the float answer lands from the asked theta.
      const double res = std::abs(quasi_theta(eta[i], hf) - std::min(std::max(t, 0.0), std::numbers::pi));
      if (err > worst_eta) {
        worst_eta = err;
        worst_at = t;
      }
      worst_res = std::max(worst_res, res);
    }
    std::printf("[quasi theta] h=%5.2f: max |eta_f - eta_d| = %.3g (at theta %.9g), max |Theta(eta_f) - theta| = %.3g\n",
                h, worst_eta, worst_at, worst_res);
    // Two float ulps of pi (2^-22 each): the float answer is as good as float can hold, the
    // flat points (h = -1/2 at the poles, h = 1 at the equator) included. On a 4096-cell
    // theta axis that is 6e-4 of a cell.
    EXPECT_LE(worst_eta, 2.0 * std::ldexp(1.0, -22)) << "h=" << h;
    EXPECT_LE(worst_res, 4.0 * std::ldexp(1.0, -22)) << "h=" << h;
  }
}

}  // namespace
}  // namespace helio
