#include "sim_side/render/depth_tiles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace helio {
namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const float b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The float at or below / above a double, so the float bounds hold the double ones.
float float_below(double v) {
  float f = static_cast<float>(v);
  return static_cast<double>(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float float_above(double v) {
  float f = static_cast<float>(v);
  return static_cast<double>(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

DepthTiles depth_tiles(const kernel_abi::MarchParams& p, std::span<const std::uint8_t> flags) {
  constexpr int kTile = HELIO_DEPTH_TILE;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  DepthTiles d;
  d.nx = (p.fw + kTile - 1) / kTile;
  d.ny = (p.fh + kTile - 1) / kTile;
  std::vector<double> lo(static_cast<std::size_t>(d.nx) * d.ny, kInf), hi(lo.size(), -kInf);
  const auto mark = [&](int tx0, int tx1, int ty0, int ty1, double t0, double t1) {
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) {
        const std::size_t i = static_cast<std::size_t>(tx) + static_cast<std::size_t>(d.nx) * ty;
        lo[i] = std::min(lo[i], t0);
        hi[i] = std::max(hi[i], t1);
      }
  };
  const int nb[3] = {p.brick_n[0], p.brick_n[1], p.brick_n[2]};
  const V3 eye{p.eye[0], p.eye[1], p.eye[2]};
  for (int bz = 0; bz < nb[2]; ++bz)
    for (int by = 0; by < nb[1]; ++by)
      for (int bx = 0; bx < nb[0]; ++bx) {
        if (flags[bx + static_cast<std::size_t>(nb[0]) * (by + static_cast<std::size_t>(nb[1]) * bz)] &
            HELIO_BRICK_TRANSPARENT)
          continue;
        // The brick grown by a cell on every side (more than any float rounding of a sample's
        // position), in the local world frame.
        const int b[3] = {bx, by, bz};
        V3 box_lo, box_hi;
        for (int a = 0; a < 3; ++a) {
          const double c0 = p.block_lo[a] + (b[a] << p.brick_shift) - 1.0;
          const double c1 = p.block_lo[a] + std::min((b[a] + 1) << p.brick_shift, p.block_n[a]) + 1.0;
          box_lo[a] = (c0 - p.centre_code[a]) / p.inv_h[a];
          box_hi[a] = (c1 - p.centre_code[a]) / p.inv_h[a];
        }
        double px0 = kInf, px1 = -kInf, py0 = kInf, py1 = -kInf, t0 = kInf, t1 = -kInf;
        bool whole = false;  // a corner at or behind a perspective eye: every tile
        for (int c = 0; c < 8; ++c) {
          const V3 rel{((c & 1) ? box_hi[0] : box_lo[0]) - eye[0], ((c & 2) ? box_hi[1] : box_lo[1]) - eye[1],
                       ((c & 4) ? box_hi[2] : box_lo[2]) - eye[2]};
          const double z = dot(rel, p.fwd), u = dot(rel, p.right), v = dot(rel, p.up);
          double px, py;
          if (p.perspective) {
            // Along a ray from the eye, t is the distance: at most the farthest corner's.
            const double r = std::sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]);
            t1 = std::max(t1, r);
            if (!(z > 1e-6 * r)) whole = true;
            if (whole) continue;  // the other corners still count towards t1
            px = (u / (z * p.tan_half_fov * p.aspect) + 1.0) * 0.5 * p.width;
            py = (1.0 - v / (z * p.tan_half_fov)) * 0.5 * p.height;
          } else {
            px = (u / (p.ortho_height * p.aspect) + 0.5) * p.width;
            py = (0.5 - v / p.ortho_height) * p.height;
            t0 = std::min(t0, z);
            t1 = std::max(t1, z);
          }
          px0 = std::min(px0, px), px1 = std::max(px1, px);
          py0 = std::min(py0, py), py1 = std::max(py1, py);
        }
        if (p.perspective) {
          // And at least the eye's distance to the box.
          double dist2 = 0.0;
          for (int a = 0; a < 3; ++a) {
            const double q = std::clamp(eye[a], box_lo[a], box_hi[a]) - eye[a];
            dist2 += q * q;
          }
          t0 = std::sqrt(dist2);
        }
        if (whole) {
          mark(0, d.nx - 1, 0, d.ny - 1, t0, t1);
          continue;
        }
        // The pixels whose centres (i + 0.5) can fall in the projected box, a pixel more on
        // each side; then the tiles of the footprint holding them.
        const double gx0 = std::floor(px0 - 0.5) - 1.0 - p.fx0, gx1 = std::ceil(px1 - 0.5) + 1.0 - p.fx0;
        const double gy0 = std::floor(py0 - 0.5) - 1.0 - p.fy0, gy1 = std::ceil(py1 - 0.5) + 1.0 - p.fy0;
        if (gx1 < 0 || gy1 < 0 || gx0 >= p.fw || gy0 >= p.fh) continue;
        const auto tile = [](double g, int n) { return static_cast<int>(std::clamp(g, 0.0, n - 1.0)) / kTile; };
        mark(tile(gx0, p.fw), tile(gx1, p.fw), tile(gy0, p.fh), tile(gy1, p.fh), t0, t1);
      }
  d.bounds.resize(2 * lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) {
    const bool seen = lo[i] <= hi[i];
    d.bounds[2 * i] = seen ? float_below(lo[i]) : std::numeric_limits<float>::infinity();
    d.bounds[2 * i + 1] = seen ? float_above(hi[i]) : -std::numeric_limits<float>::infinity();
  }
  return d;
}

}  // namespace helio
