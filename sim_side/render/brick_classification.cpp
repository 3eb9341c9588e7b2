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

std::vector<std::uint8_t> brick_octant_reach(std::span<const std::uint8_t> flags, std::array<int, 3> nb) {
  constexpr int kCap = HELIO_BRICK_RADIUS + 1;  // cube sizes are capped here
  const int nx = nb[0], ny = nb[1], nz = nb[2];
  const std::size_t n = flags.size();
  const auto at = [&](int x, int y, int z) { return static_cast<std::size_t>(x) + nx * (y + static_cast<std::size_t>(ny) * z); };
  std::vector<std::uint8_t> out(n * HELIO_BRICK_OCTANTS);
  for (int o = 0; o < HELIO_BRICK_OCTANTS; ++o) {
    const int sx = (o & 1) ? -1 : 1, sy = (o & 2) ? -1 : 1, sz = (o & 4) ? -1 : 1;
    std::uint8_t* plane = out.data() + static_cast<std::size_t>(o) * n;
    // The seven neighbours ahead (b + s e, e in {0,1}^3 \ {0}) come before b in this order.
    for (int zi = 0; zi < nz; ++zi)
      for (int yi = 0; yi < ny; ++yi)
        for (int xi = 0; xi < nx; ++xi) {
          const int x = sx > 0 ? nx - 1 - xi : xi, y = sy > 0 ? ny - 1 - yi : yi, z = sz > 0 ? nz - 1 - zi : zi;
          const std::uint8_t kind = flags[at(x, y, z)] & HELIO_BRICK_TRANSPARENT;
          int size = kCap;
          for (int e = 1; e < 8; ++e) {
            const int qx = x + ((e & 1) ? sx : 0), qy = y + ((e & 2) ? sy : 0), qz = z + ((e & 4) ? sz : 0);
            if (qx < 0 || qx >= nx || qy < 0 || qy >= ny || qz < 0 || qz >= nz) continue;  // past the edge: no limit
            const std::uint8_t f = plane[at(qx, qy, qz)];
            const int ahead = (f & HELIO_BRICK_TRANSPARENT) == kind ? (f & HELIO_BRICK_RADIUS) + 1 : 0;
            size = std::min(size, ahead + 1);
          }
          plane[at(x, y, z)] = static_cast<std::uint8_t>(kind | (size - 1));
        }
  }
  return out;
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
