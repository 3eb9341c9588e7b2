#include "bench/throughput/plain_loops.hpp"

#include <algorithm>
#include <cmath>

namespace helio::bench {
namespace {

inline float trilinear(const PlainField& f, float x, float y, float z) {
  const float gx = x - 0.5f, gy = y - 0.5f, gz = z - 0.5f;
  const float fx = std::floor(gx), fy = std::floor(gy), fz = std::floor(gz);
  const int ix = std::clamp(static_cast<int>(fx), -1, f.n[0] - 1);
  const int iy = std::clamp(static_cast<int>(fy), -1, f.n[1] - 1);
  const int iz = std::clamp(static_cast<int>(fz), -1, f.n[2] - 1);
  const float wx = gx - fx, wy = gy - fy, wz = gz - fz;
  const int sy = f.n[0] + 2, sz = sy * (f.n[1] + 2);
  const float* p = f.data + (ix + 1) + sy * (iy + 1) + sz * (iz + 1);
  const float c00 = p[0] + wx * (p[1] - p[0]), c10 = p[sy] + wx * (p[sy + 1] - p[sy]);
  const float c01 = p[sz] + wx * (p[sz + 1] - p[sz]), c11 = p[sz + sy] + wx * (p[sz + sy + 1] - p[sz + sy]);
  const float c0 = c00 + wy * (c10 - c00), c1 = c01 + wy * (c11 - c01);
  return c0 + wz * (c1 - c0);
}

inline void lookup(const PlainLut& lut, float v, float rgba[4]) {
  const float t = std::clamp((v - lut.offset) * lut.scale, 0.0f, 1.0f);
  const float x = t * static_cast<float>(lut.n - 1);
  const int i = std::min(static_cast<int>(x), lut.n - 2);
  const float w = x - static_cast<float>(i);
  const float* a = lut.rgba + 4 * i;
  for (int c = 0; c < 4; ++c) rgba[c] = a[c] + w * (a[c + 4] - a[c]);
}

}  // namespace

double plain_trilinear(const PlainField& f, const std::vector<PlainRay>& rays, float ds, std::vector<float>& out) {
  out.assign(rays.size(), 0.0f);
  double samples = 0.0;
  const long n = static_cast<long>(rays.size());
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : samples)
  for (long r = 0; r < n; ++r) {
    const PlainRay& ray = rays[static_cast<std::size_t>(r)];
    float acc = 0.0f;
    for (int k = ray.k0; k < ray.k1; ++k) {
      const float t = static_cast<float>(k) * ds;
      acc += trilinear(f, ray.o[0] + t * ray.d[0], ray.o[1] + t * ray.d[1], ray.o[2] + t * ray.d[2]);
    }
    out[static_cast<std::size_t>(r)] = acc;
    samples += ray.k1 > ray.k0 ? ray.k1 - ray.k0 : 0;
  }
  return samples;
}

double plain_march(const PlainField& f, const std::vector<PlainRay>& rays, float ds, const PlainLut& lut,
                   float early_term, std::vector<float>& out) {
  out.assign(4 * rays.size(), 0.0f);
  double samples = 0.0;
  const long n = static_cast<long>(rays.size());
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : samples)
  for (long r = 0; r < n; ++r) {
    const PlainRay& ray = rays[static_cast<std::size_t>(r)];
    float C[3] = {0.0f, 0.0f, 0.0f}, A = 0.0f;
    int k = ray.k0;
    for (; k < ray.k1; ++k) {
      const float t = static_cast<float>(k) * ds;
      float s[4];
      lookup(lut, trilinear(f, ray.o[0] + t * ray.d[0], ray.o[1] + t * ray.d[1], ray.o[2] + t * ray.d[2]), s);
      const float w = (1.0f - A) * s[3];
      for (int c = 0; c < 3; ++c) C[c] += w * s[c];
      A += w;
      if (A >= early_term) {
        ++k;
        break;
      }
    }
    float* o = &out[4 * static_cast<std::size_t>(r)];
    o[0] = C[0];
    o[1] = C[1];
    o[2] = C[2];
    o[3] = A;
    samples += k > ray.k0 ? k - ray.k0 : 0;
  }
  return samples;
}

void plain_slice(const PlainField& f, int w, int h, const float c[2], const float s[2], const PlainLut& lut,
                 std::vector<float>& out) {
  out.assign(4 * static_cast<std::size_t>(w) * h, 0.0f);
  const int sy = f.n[0] + 2;
  const float* base = f.data;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < h; ++j) {
    const float y = c[1] - (static_cast<float>(j) + 0.5f - 0.5f * static_cast<float>(h)) * s[1] - 0.5f;
    const float fy = std::floor(y);
    const int iy = std::clamp(static_cast<int>(fy), -1, f.n[1] - 1);
    const float wy = std::clamp(y - fy, 0.0f, 1.0f);
    for (int i = 0; i < w; ++i) {
      const float x = c[0] + (static_cast<float>(i) + 0.5f - 0.5f * static_cast<float>(w)) * s[0] - 0.5f;
      const float fx = std::floor(x);
      const int ix = std::clamp(static_cast<int>(fx), -1, f.n[0] - 1);
      const float wx = std::clamp(x - fx, 0.0f, 1.0f);
      const float* p = base + (ix + 1) + sy * (iy + 1);
      const float a = p[0] + wx * (p[1] - p[0]), b = p[sy] + wx * (p[sy + 1] - p[sy]);
      float rgba[4];
      lookup(lut, a + wy * (b - a), rgba);
      float* o = &out[4 * (static_cast<std::size_t>(j) * w + i)];
      o[0] = rgba[0] * rgba[3];
      o[1] = rgba[1] * rgba[3];
      o[2] = rgba[2] * rgba[3];
      o[3] = rgba[3];
    }
  }
}

}  // namespace helio::bench
