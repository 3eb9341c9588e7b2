// Depth tiles must hold, for every ray of a tile, every stretch of it inside a visible brick:
// checked ray by ray against each visible brick's box for random bricks, orthographic and
// perspective cameras, eyes far, near and inside the block, and cut footprints.
#include "sim_side/render/depth_tiles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace helio {
namespace {

struct Ray {
  double o[3], d[3];
};

// The kernel's ray for pixel (px, py) of the image (raymarch.cl), in the local world frame.
Ray camera_ray(const kernel_abi::MarchParams& p, double px, double py) {
  Ray r;
  if (p.perspective) {
    const double x = (2.0 * px / p.width - 1.0) * p.tan_half_fov * p.aspect;
    const double y = (1.0 - 2.0 * py / p.height) * p.tan_half_fov;
    double l2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      r.d[a] = p.fwd[a] + x * p.right[a] + y * p.up[a];
      l2 += r.d[a] * r.d[a];
    }
    for (int a = 0; a < 3; ++a) {
      r.d[a] /= std::sqrt(l2);
      r.o[a] = p.eye[a];
    }
  } else {
    const double u = (px / p.width - 0.5) * p.ortho_height * p.aspect;
    const double v = (0.5 - py / p.height) * p.ortho_height;
    for (int a = 0; a < 3; ++a) {
      r.o[a] = p.eye[a] + u * p.right[a] + v * p.up[a];
      r.d[a] = p.fwd[a];
    }
  }
  return r;
}

void cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

void normalize3(float v[3]) {
  const float l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int a = 0; a < 3; ++a) v[a] /= l;
}

TEST(DepthTiles, HoldEveryVisibleStretchOfEveryRay) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int empty_tiles = 0, tiles = 0, checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    kernel_abi::MarchParams p{};
    const int n[3] = {40, 24, 33};
    const double h = 0.05;
    for (int a = 0; a < 3; ++a) {
      p.block_lo[a] = 8 * a;
      p.block_n[a] = n[a];
      p.brick_n[a] = (n[a] + 7) / 8;
      p.inv_h[a] = static_cast<float>(1.0 / h);
      p.centre_code[a] = static_cast<float>(p.block_lo[a] + 0.5 * n[a] + 3.0 * a);  // the block off the origin
    }
    p.brick_shift = 3;
    std::vector<std::uint8_t> flags(static_cast<std::size_t>(p.brick_n[0]) * p.brick_n[1] * p.brick_n[2]);
    std::bernoulli_distribution visible(trial % 3 == 0 ? 0.05 : 0.25);
    for (auto& f : flags) f = visible(rng) ? 0 : HELIO_BRICK_TRANSPARENT;
    // The block's centre in the local world frame, and an eye around (or inside) it.
    double centre[3];
    for (int a = 0; a < 3; ++a) centre[a] = (p.block_lo[a] + 0.5 * n[a] - p.centre_code[a]) * h;
    const double dist = trial % 5 == 0 ? 0.3 : (trial % 5 == 1 ? 1.5 : 4.0);  // inside, near, far
    float eye[3], fwd[3];
    for (int a = 0; a < 3; ++a) eye[a] = static_cast<float>(centre[a] + dist * u(rng));
    for (int a = 0; a < 3; ++a) fwd[a] = static_cast<float>(centre[a] - eye[a] + 0.2 * u(rng));
    if (trial % 7 == 3) fwd[0] = fwd[1] = 0.0f, fwd[2] = -1.0f;  // straight down an axis
    normalize3(fwd);
    float helper[3] = {0.0f, 1.0f, 0.0f}, right[3], up[3];
    if (std::fabs(fwd[1]) > 0.9f) helper[1] = 0.0f, helper[2] = 1.0f;
    cross(fwd, helper, right);
    normalize3(right);
    cross(right, fwd, up);
    for (int a = 0; a < 3; ++a) p.eye[a] = eye[a], p.fwd[a] = fwd[a], p.right[a] = right[a], p.up[a] = up[a];
    p.perspective = trial % 2;
    p.width = 48 + trial % 17;
    p.height = 40 + trial % 11;
    p.aspect = static_cast<float>(p.width) / static_cast<float>(p.height);
    p.tan_half_fov = 0.6f;
    p.ortho_height = 2.5f;
    p.fx0 = trial % 6;
    p.fy0 = trial % 4;
    p.fw = p.width - p.fx0 - trial % 5;
    p.fh = p.height - p.fy0 - trial % 3;
    const DepthTiles dt = depth_tiles(p, flags);
    ASSERT_EQ(dt.nx, (p.fw + HELIO_DEPTH_TILE - 1) / HELIO_DEPTH_TILE);
    ASSERT_EQ(dt.ny, (p.fh + HELIO_DEPTH_TILE - 1) / HELIO_DEPTH_TILE);
    ASSERT_EQ(dt.bounds.size(), 2u * dt.nx * dt.ny);
    for (int ty = 0; ty < dt.ny; ++ty)
      for (int tx = 0; tx < dt.nx; ++tx) {
        ++tiles;
        empty_tiles += dt.bounds[2 * (tx + dt.nx * ty)] > dt.bounds[2 * (tx + dt.nx * ty) + 1];
      }
    for (int gy = 0; gy < p.fh; ++gy)
      for (int gx = 0; gx < p.fw; ++gx) {
        const Ray r = camera_ray(p, p.fx0 + gx + 0.5, p.fy0 + gy + 0.5);
        const std::size_t t = static_cast<std::size_t>(gx / HELIO_DEPTH_TILE + dt.nx * (gy / HELIO_DEPTH_TILE));
        const double lo = dt.bounds[2 * t], hi = dt.bounds[2 * t + 1];
        for (int bz = 0; bz < p.brick_n[2]; ++bz)
          for (int by = 0; by < p.brick_n[1]; ++by)
            for (int bx = 0; bx < p.brick_n[0]; ++bx) {
              if (flags[bx + p.brick_n[0] * (by + static_cast<std::size_t>(p.brick_n[1]) * bz)]) continue;
              // The ray's stretch in the brick's box (code cells), by slabs.
              const int b[3] = {bx, by, bz};
              double t0 = 0.0, t1 = 1e300;
              for (int a = 0; a < 3 && t0 <= t1; ++a) {
                const double c0 = p.block_lo[a] + 8.0 * b[a], c1 = p.block_lo[a] + std::min(8 * (b[a] + 1), n[a]);
                const double oc = r.o[a] * p.inv_h[a] + p.centre_code[a], dc = r.d[a] * p.inv_h[a];
                if (dc == 0.0) {
                  if (oc < c0 || oc > c1) t0 = 1, t1 = 0;
                  continue;
                }
                double ta = (c0 - oc) / dc, tb = (c1 - oc) / dc;
                if (ta > tb) std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
              }
              if (!(t0 < t1)) continue;
              ++checked;
              ASSERT_LE(lo, t0) << "trial " << trial << " pixel " << gx << "," << gy << " brick " << bx << "," << by
                                << "," << bz;
              ASSERT_GE(hi, t1) << "trial " << trial << " pixel " << gx << "," << gy << " brick " << bx << "," << by
                                << "," << bz;
            }
      }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(empty_tiles, tiles / 20) << "the tiles should leave out much of the sparse views";
}

}  // namespace
}  // namespace helio
