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

// A tile's stretches while they are gathered: disjoint, in increasing order. A new stretch
// joins every one it overlaps; when it overlaps none and all are taken, the two neighbours
// with the smallest gap between them become one (the gap's samples are then marched, and
// they are transparent).
struct Spans {
  static constexpr int kMax = HELIO_DEPTH_SPANS;
  double lo[kMax + 1], hi[kMax + 1];
  int n = 0;

  void add(double t0, double t1) {
    int i = 0;
    while (i < n && hi[i] < t0) ++i;  // the first that ends at or after t0
    int j = i;
    for (; j < n && lo[j] <= t1; ++j) t0 = std::min(t0, lo[j]), t1 = std::max(t1, hi[j]);
    if (j > i) {  // joins i .. j - 1
      lo[i] = t0, hi[i] = t1;
      std::copy(lo + j, lo + n, lo + i + 1);
      std::copy(hi + j, hi + n, hi + i + 1);
      n -= j - i - 1;
      return;
    }
    std::copy_backward(lo + i, lo + n, lo + n + 1);
    std::copy_backward(hi + i, hi + n, hi + n + 1);
    lo[i] = t0, hi[i] = t1;
    if (++n <= kMax) return;
    int g = 0;
    for (int k = 1; k + 1 < n; ++k)
      if (lo[k + 1] - hi[k] < lo[g + 1] - hi[g]) g = k;
    hi[g] = hi[g + 1];
    std::copy(lo + g + 2, lo + n, lo + g + 1);
    std::copy(hi + g + 2, hi + n, hi + g + 1);
    --n;
  }
};

}  // namespace

DepthTiles depth_tiles(const kernel_abi::MarchParams& p, std::span<const std::uint8_t> flags) {
  constexpr int kTile = HELIO_DEPTH_TILE;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  DepthTiles d;
  d.nx = (p.fw + kTile - 1) / kTile;
  d.ny = (p.fh + kTile - 1) / kTile;
  std::vector<Spans> spans(static_cast<std::size_t>(d.nx) * d.ny);
  const auto mark = [&](int tx0, int tx1, int ty0, int ty1, double t0, double t1) {
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) spans[static_cast<std::size_t>(tx) + static_cast<std::size_t>(d.nx) * ty].add(t0, t1);
  };
  const int nb[3] = {p.brick_n[0], p.brick_n[1], p.brick_n[2]};
  const V3 eye{p.eye[0], p.eye[1], p.eye[2]};
  int first[3] = {nb[0], nb[1], nb[2]}, last[3] = {-1, -1, -1};  // the visible bricks' box
  // Orthographic: a ray of a tile is eye + u right + v up + t fwd, with (u, v) over its
  // pixels' centres. On each axis the times the ray enters and leaves a brick's slab are
  // e0 + eu u + ev v and x0 + eu u + ev v (e0, x0 the brick's), linear in (u, v), so over the
  // tile the least entry and the greatest exit lie at its corners. The camera's share, eu u
  // and ev v at the tiles' extreme centres, is the same for every brick: worked out once.
  bool bound[3] = {false, false, false};  // the axes the rays cross (fwd's component not 0)
  std::vector<double> du_lo[3], du_hi[3], dv_lo[3], dv_hi[3];  // per tile column / row
  if (!p.perspective) {
    const double su = p.ortho_height * static_cast<double>(p.aspect) / p.width, sv = p.ortho_height / p.height;
    for (int a = 0; a < 3; ++a) {
      const double f = p.fwd[a];
      bound[a] = std::fabs(f) > 1e-12;
      if (!bound[a]) continue;
      const double eu = -p.right[a] / f, ev = -p.up[a] / f;
      for (int tx = 0; tx < d.nx; ++tx) {
        const double ua = (p.fx0 + tx * kTile + 0.5 - 0.5 * p.width) * su;
        const double ub = (p.fx0 + std::min(tx * kTile + kTile, p.fw) - 0.5 - 0.5 * p.width) * su;
        du_lo[a].push_back(std::min(eu * ua, eu * ub));
        du_hi[a].push_back(std::max(eu * ua, eu * ub));
      }
      for (int ty = 0; ty < d.ny; ++ty) {  // v falls as py grows: a tile's first row has the greatest
        const double va = (0.5 * p.height - (p.fy0 + ty * kTile + 0.5)) * sv;
        const double vb = (0.5 * p.height - (p.fy0 + std::min(ty * kTile + kTile, p.fh) - 0.5)) * sv;
        dv_lo[a].push_back(std::min(ev * va, ev * vb));
        dv_hi[a].push_back(std::max(ev * va, ev * vb));
      }
    }
  }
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
          first[a] = std::min(first[a], b[a]);
          last[a] = std::max(last[a], b[a]);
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
        const int tx0 = tile(gx0, p.fw), tx1 = tile(gx1, p.fw), ty0 = tile(gy0, p.fh), ty1 = tile(gy1, p.fh);
        if (p.perspective) {
          mark(tx0, tx1, ty0, ty1, t0, t1);
          continue;
        }
        // Orthographic: every ray of the tile meets the brick within [the greatest of the least
        // entries, the least of the greatest exits] (above), and none does when that is empty.
        double e0[3], x0[3];
        for (int a = 0; a < 3; ++a) {
          if (!bound[a]) continue;
          const double f = p.fwd[a];
          e0[a] = ((f > 0 ? box_lo[a] : box_hi[a]) - eye[a]) / f;
          x0[a] = ((f > 0 ? box_hi[a] : box_lo[a]) - eye[a]) / f;
        }
        for (int ty = ty0; ty <= ty1; ++ty)
          for (int tx = tx0; tx <= tx1; ++tx) {
            double lo = t0, hi = t1;  // the corners' depths already bound it
            for (int a = 0; a < 3; ++a) {
              if (!bound[a]) continue;
              lo = std::max(lo, e0[a] + du_lo[a][tx] + dv_lo[a][ty]);
              hi = std::min(hi, x0[a] + du_hi[a][tx] + dv_hi[a][ty]);
            }
            if (lo <= hi) spans[static_cast<std::size_t>(tx) + static_cast<std::size_t>(d.nx) * ty].add(lo, hi);
          }
      }
  // Rounded outwards to floats, a stretch may touch the next one: that keeps both.
  constexpr float kFloatInf = std::numeric_limits<float>::infinity();
  d.bounds.assign(2 * HELIO_DEPTH_SPANS * spans.size(), kFloatInf);
  for (std::size_t i = 0; i < spans.size(); ++i)
    for (int s = 0; s < HELIO_DEPTH_SPANS; ++s) {
      const bool used = s < spans[i].n;
      float* out = d.bounds.data() + 2 * (HELIO_DEPTH_SPANS * i + s);
      out[0] = used ? float_below(spans[i].lo[s]) : kFloatInf;
      out[1] = used ? float_above(spans[i].hi[s]) : -kFloatInf;
    }
  // The box in code coordinates, the bricks grown by a cell as above (whole cells: exact).
  for (int a = 0; a < 3 && last[0] >= 0; ++a) {
    d.box_lo[a] = static_cast<float>(p.block_lo[a] + (first[a] << p.brick_shift) - 1);
    d.box_hi[a] = static_cast<float>(p.block_lo[a] + std::min((last[a] + 1) << p.brick_shift, p.block_n[a]) + 1);
  }
  return d;
}

}  // namespace helio
