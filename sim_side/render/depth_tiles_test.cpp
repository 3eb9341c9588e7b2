// Depth tiles must hold, for every ray of a tile, every stretch of it inside a visible brick,
// in one of the tile's stretches and inside the visible bricks' box: checked ray by ray
// against each visible brick's box for random bricks, orthographic and perspective cameras,
// eyes far, near and inside the block, and cut footprints. And they must leave out what they
// can: the gap between two bricks one behind the other, and, for orthographic views, most of
// what lies around the rays' own stretches.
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

// fwd made a unit vector, and right and up completing the camera's frame.
void camera_frame(float fwd[3], float right[3], float up[3]) {
  normalize3(fwd);
  float helper[3] = {0.0f, 1.0f, 0.0f};
  if (std::fabs(fwd[1]) > 0.9f) helper[1] = 0.0f, helper[2] = 1.0f;
  cross(fwd, helper, right);
  normalize3(right);
  cross(right, fwd, up);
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
    float right[3], up[3];
    camera_frame(fwd, right, up);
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
    ASSERT_EQ(dt.bounds.size(), 2u * HELIO_DEPTH_SPANS * dt.nx * dt.ny);
    for (int ty = 0; ty < dt.ny; ++ty)
      for (int tx = 0; tx < dt.nx; ++tx) {
        ++tiles;
        const float* sp = &dt.bounds[2 * HELIO_DEPTH_SPANS * (tx + dt.nx * ty)];
        empty_tiles += sp[0] > sp[1];
        // In increasing order, the unused ones last.
        for (int k = 1; k < HELIO_DEPTH_SPANS; ++k) {
          if (sp[2 * k] > sp[2 * k + 1]) {
            EXPECT_TRUE(sp[2 * k] == INFINITY && sp[2 * k + 1] == -INFINITY);
            continue;
          }
          EXPECT_LE(sp[2 * k - 2], sp[2 * k - 1]) << "a used stretch after an unused one";
          EXPECT_LE(sp[2 * k - 1], sp[2 * k]) << "stretches out of order or overlapping";
        }
      }
    for (int gy = 0; gy < p.fh; ++gy)
      for (int gx = 0; gx < p.fw; ++gx) {
        const Ray r = camera_ray(p, p.fx0 + gx + 0.5, p.fy0 + gy + 0.5);
        const std::size_t t = static_cast<std::size_t>(gx / HELIO_DEPTH_TILE + dt.nx * (gy / HELIO_DEPTH_TILE));
        const float* sp = &dt.bounds[2 * HELIO_DEPTH_SPANS * t];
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
              bool held = false;
              for (int k = 0; k < HELIO_DEPTH_SPANS; ++k) held = held || (sp[2 * k] <= t0 && sp[2 * k + 1] >= t1);
              ASSERT_TRUE(held) << "trial " << trial << " pixel " << gx << "," << gy << " brick " << bx << "," << by
                                << "," << bz << ": its stretch " << t0 << ".." << t1 << " in no stretch of the tile";
              // The brick, grown by a cell, lies in the box.
              for (int a = 0; a < 3; ++a) {
                ASSERT_LE(dt.box_lo[a], p.block_lo[a] + 8.0 * b[a] - 1.0) << "trial " << trial << " axis " << a;
                ASSERT_GE(dt.box_hi[a], p.block_lo[a] + std::min(8 * (b[a] + 1), n[a]) + 1.0) << "trial " << trial << " axis " << a;
              }
            }
      }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(empty_tiles, tiles / 20) << "the tiles should leave out much of the sparse views";
}

// An orthographic view along `dir` at the centre of a block of n cells (cell size 1, the
// local world origin at the block's centre), the whole image its footprint.
kernel_abi::MarchParams ortho_view(const int n[3], const float dir[3], int image) {
  kernel_abi::MarchParams p{};
  float fwd[3] = {dir[0], dir[1], dir[2]};
  float right[3], up[3];
  camera_frame(fwd, right, up);
  const float back = static_cast<float>(n[0] + n[1] + n[2]);  // outside the block
  for (int a = 0; a < 3; ++a) {
    p.block_n[a] = n[a];
    p.brick_n[a] = (n[a] + 7) / 8;
    p.inv_h[a] = 1.0f;
    p.centre_code[a] = 0.5f * static_cast<float>(n[a]);
    p.eye[a] = -back * fwd[a], p.fwd[a] = fwd[a], p.right[a] = right[a], p.up[a] = up[a];
  }
  p.brick_shift = 3;
  p.width = p.height = p.fw = p.fh = image;
  p.aspect = 1.0f;
  p.ortho_height = 1.8f * static_cast<float>(std::max({n[0], n[1], n[2]}));
  return p;
}

TEST(DepthTiles, LeaveOutTheGapsBetweenBricksOneBehindAnother) {
  // One column of 11 bricks seen straight down it, every other one visible: six stretches
  // along each ray, five gaps of a brick less the grown cells. A tile keeps
  // HELIO_DEPTH_SPANS of them, joining the closest, and leaves the other gaps out.
  const int n[3] = {8, 8, 88};
  const float down[3] = {0.0f, 0.0f, -1.0f};
  const kernel_abi::MarchParams p = ortho_view(n, down, 16);
  std::vector<std::uint8_t> flags(11, HELIO_BRICK_TRANSPARENT);
  for (int bz = 0; bz < 11; bz += 2) flags[static_cast<std::size_t>(bz)] = 0;
  const DepthTiles dt = depth_tiles(p, flags);
  int seen = 0;
  for (int t = 0; t < dt.nx * dt.ny; ++t) {
    const float* sp = &dt.bounds[2 * HELIO_DEPTH_SPANS * t];
    if (!(sp[0] <= sp[1])) continue;  // beside the column
    ++seen;
    double length = 0.0;
    int used = 0;
    for (int k = 0; k < HELIO_DEPTH_SPANS; ++k)
      if (sp[2 * k] <= sp[2 * k + 1]) length += sp[2 * k + 1] - sp[2 * k], ++used;
    EXPECT_EQ(used, std::min(6, HELIO_DEPTH_SPANS)) << "tile " << t;
    // Each gap is 8 - 2 cells; those not joined are left out.
    const int left_out = std::min(6, HELIO_DEPTH_SPANS) - 1;
    EXPECT_LE(length, 90.0 - 6.0 * left_out + 0.01) << "tile " << t;
  }
  EXPECT_GT(seen, 0);
}

TEST(DepthTiles, OrthographicStretchesFollowEachTilesRays) {
  // One visible brick seen along a diagonal: a tile's stretch is where its own rays cross the
  // brick, not the brick's whole depth (its 8 + 2 cells a side span 10 sqrt(3) along the
  // diagonal, which only the rays through its middle come near).
  const int n[3] = {24, 24, 24};
  const float diagonal[3] = {-1.0f, -0.8f, -0.6f};
  const kernel_abi::MarchParams p = ortho_view(n, diagonal, 64);
  std::vector<std::uint8_t> flags(27, HELIO_BRICK_TRANSPARENT);
  flags[13] = 0;  // the middle brick
  const DepthTiles dt = depth_tiles(p, flags);
  double full = 0.0;  // the grown brick's depth along fwd
  for (int a = 0; a < 3; ++a) full += 10.0 * std::fabs(p.fwd[a]);
  double sum = 0.0;
  int seen = 0;
  for (int t = 0; t < dt.nx * dt.ny; ++t) {
    const float* sp = &dt.bounds[2 * HELIO_DEPTH_SPANS * t];
    if (!(sp[0] <= sp[1])) continue;
    ++seen;
    sum += (sp[1] - sp[0]) / full;
  }
  ASSERT_GT(seen, 0);
  std::printf("[depth tiles] one brick along a diagonal: %d tiles, mean stretch %.2f of the brick's depth\n", seen,
              sum / seen);
  EXPECT_LT(sum / seen, 0.7);
}

}  // namespace
}  // namespace helio
