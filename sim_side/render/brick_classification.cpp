#include "sim_side/render/brick_classification.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace helio {

BrickClassifier make_brick_classifier(const cl::Program& program) {
  BrickClassifier c;
  c.range_yz = cl::Kernel(program, "brick_range_yz");
  c.classify = cl::Kernel(program, "classify_bricks");
  return c;
}

void enqueue_brick_classification(OpenClRuntime& rt, BrickClassifier& c, const cl::Buffer& field,
                                  std::array<int, 3> n, int brick, const kernel_abi::Normalization& norm,
                                  const cl::Buffer& lut, const cl::Buffer& transparent) {
  std::array<std::size_t, 3> nb{};
  for (int a = 0; a < 3; ++a) nb[a] = static_cast<std::size_t>((n[a] + brick - 1) / brick);
  const std::size_t sx = static_cast<std::size_t>(n[0]) + 2;
  constexpr std::size_t kRange = 2 * sizeof(float);  // a minimum and a maximum
  cl::Buffer& byz = grow(rt, c.range_yz_buf, sx * nb[1] * nb[2] * kRange, CL_MEM_READ_WRITE);
  c.range_yz.setArg(0, field);
  for (int a = 0; a < 3; ++a) c.range_yz.setArg(1 + a, static_cast<cl_int>(n[a]));
  c.range_yz.setArg(4, static_cast<cl_int>(brick));
  c.range_yz.setArg(5, byz);
  constexpr std::size_t kVec = HELIO_RANGE_VEC;
  const std::size_t gx = (sx + kVec - 1) / kVec;  // work-items per row, kVec cells each
  rt.queue.enqueueNDRangeKernel(c.range_yz, cl::NullRange, cl::NDRange(gx, nb[1], nb[2]));
  c.classify.setArg(0, byz);
  for (int a = 0; a < 3; ++a) c.classify.setArg(1 + a, static_cast<cl_int>(n[a]));
  c.classify.setArg(4, static_cast<cl_int>(brick));
  c.classify.setArg(5, sizeof(norm), &norm);
  c.classify.setArg(6, lut);
  c.classify.setArg(7, transparent);
  rt.queue.enqueueNDRangeKernel(c.classify, cl::NullRange, cl::NDRange(nb[0], nb[1], nb[2]));
}

void brick_jump_radii(std::span<std::uint8_t> flags, std::array<int, 3> nb) {
  // d: chessboard distance to the nearest brick of the other kind (of `kind`, 0 on one), capped;
  // the block's edges are no obstacle (the march ends there).
  constexpr int kCap = HELIO_BRICK_RADIUS + 1;
  const int nx = nb[0], ny = nb[1], nz = nb[2];
  const auto at = [&](int x, int y, int z) { return static_cast<std::size_t>(x) + nx * (y + static_cast<std::size_t>(ny) * z); };
  std::vector<std::uint8_t> d(flags.size());
  const auto distance_to = [&](bool transparent) {
    for (std::size_t i = 0; i < flags.size(); ++i) d[i] = ((flags[i] & HELIO_BRICK_TRANSPARENT) != 0) == transparent ? kCap : 0;
    for (const int sign : {1, -1}) {
      const int x0 = sign > 0 ? 0 : nx - 1, y0 = sign > 0 ? 0 : ny - 1, z0 = sign > 0 ? 0 : nz - 1;
      for (int z = z0; z >= 0 && z < nz; z += sign)
        for (int y = y0; y >= 0 && y < ny; y += sign)
          for (int x = x0; x >= 0 && x < nx; x += sign) {
            std::uint8_t& v = d[at(x, y, z)];
            if (v == 0) continue;
            // The neighbours already visited in this pass: the previous layer, the previous
            // row of this layer, the previous brick of this row.
            int best = v;
            for (int dz = -1; dz <= 0; ++dz)
              for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                  if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0))) continue;
                  const int qx = x + sign * dx, qy = y + sign * dy, qz = z + sign * dz;
                  if (qx < 0 || qx >= nx || qy < 0 || qy >= ny || qz < 0 || qz >= nz) continue;
                  best = std::min(best, d[at(qx, qy, qz)] + 1);
                }
            v = static_cast<std::uint8_t>(std::min(best, kCap));
          }
    }
  };
  // Distance D >= 1 to the other kind: every brick within D - 1 is of this one.
  for (const bool transparent : {true, false}) {
    distance_to(transparent);
    for (std::size_t i = 0; i < flags.size(); ++i)
      if (((flags[i] & HELIO_BRICK_TRANSPARENT) != 0) == transparent)
        flags[i] = static_cast<std::uint8_t>((flags[i] & HELIO_BRICK_TRANSPARENT) | (d[i] - 1));
  }
}

bool may_hold_transparent_bricks(const BlockScan& scan, std::span<const Rgba> lut, const ValueNormalization& norm) {
  if (scan.non_finite > 0 || !(scan.lo <= scan.hi) || lut.size() < 2) return true;
  double t0 = normalize(norm, scan.lo), t1 = normalize(norm, scan.hi);
  if (t0 > t1) std::swap(t0, t1);
  const int last = static_cast<int>(lut.size()) - 1;
  const auto entry = [&](double t) { return std::clamp(static_cast<int>(std::floor(t * last)), 0, last - 1); };
  const int i0 = std::max(entry(t0) - 2, 0), i1 = std::min(entry(t1) + 3, last);
  for (int i = i0; i <= i1; ++i)
    if (!(lut[static_cast<std::size_t>(i)].a > 0.0f)) return true;
  return false;
}

}  // namespace helio
