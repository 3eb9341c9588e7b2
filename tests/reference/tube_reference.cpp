#include "tests/reference/tube_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace helio::reference {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Closest approach of the half-line o + t d to the segment [a, b]: squared distance is convex
// in the segment parameter; solve the 2x2 system, clamp, and fall back to the ends.
double approach(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, double& t_out) {
  const Vec3 u = b - a, w = o - a;
  const double uu = dot(u, u), du = dot(d, u), dw = dot(d, w), uw = dot(u, w);
  double best = kInf;
  auto consider = [&](double s) {
    s = std::clamp(s, 0.0, 1.0);
    const Vec3 q = a + s * u;
    const double t = std::max(0.0, dot(q - o, d));
    const double dist = norm(o + t * d - q);
    if (dist < best) best = dist, t_out = t;
  };
  const double denom = uu - du * du;
  if (denom > 1e-14 * uu) consider((uw - du * dw) / denom);
  if (uu > 0.0) consider(uw / uu);
  consider(0.0);
  consider(1.0);
  return best;
}

}  // namespace

TubeRefImage render_tube_reference(const VolumeRefCamera& cam, const TubeRefScene& sc) {
  TubeRefImage im;
  im.width = cam.width;
  im.height = cam.height;
  const std::size_t n = static_cast<std::size_t>(cam.width) * cam.height;
  im.rgb8.resize(3 * n);
  im.hit.assign(n, 0);
  im.ambiguous.assign(n, 0);
  im.depth.assign(n, kInf);
  const double tan_half = std::tan(cam.fov_deg * std::numbers::pi / 360.0);
  const double px_world = cam.perspective ? 2.0 * tan_half / cam.height : cam.ortho_height / cam.height;
  for (int j = 0; j < cam.height; ++j)
    for (int i = 0; i < cam.width; ++i) {
      const RefRay ray = camera_ray(cam, tan_half, i, j);
      const Vec3 &o = ray.o, &d = ray.d;
      // Samples exist for t in [t0, t1) of the region (t >= 0).
      double t0, t1;
      const bool in = clip(ray, sc.region, t0, t1);
      const std::size_t at = static_cast<std::size_t>(j) * cam.width + i;
      double rgb[3] = {sc.background[0], sc.background[1], sc.background[2]};
      if (in) {
        const double k_lo = std::ceil(t0 / sc.ds), k_hi = std::ceil(t1 / sc.ds);  // samples k_lo .. k_hi - 1
        double best = kInf, best_q = 0.0, best_k = 0.0;
        bool tie = false;
        for (const FieldLine& l : sc.lines)
          for (std::size_t s = 0; s + 1 < l.points.size(); ++s) {
            double t = 0.0;
            const double dist = approach(o, d, l.points[s], l.points[s + 1], t);
            const double r = std::max(0.5 * sc.ds, sc.radius_px * px_world * (cam.perspective ? t : 1.0));
            const double k = std::floor(t / sc.ds + 0.5);
            // Within rounding of the radius, of a window edge or of the region's ends: a float
            // renderer may decide either way.
            const bool near_edge = std::abs(dist - r) < 1e-4 * r ||
                                   std::abs(t / sc.ds - std::floor(t / sc.ds) - 0.5) < 1e-4 ||
                                   std::abs(t - t0) < 1e-4 * sc.ds || std::abs(t - t1) < 1e-4 * sc.ds;
            if (dist > r || k < k_lo || k >= k_hi) {
              tie = tie || (near_edge && dist < 1.01 * r);
              continue;
            }
            tie = tie || near_edge;
            if (t < best) {
              if (best - t < 1e-4 * sc.ds) tie = true;
              best = t, best_q = dist / r, best_k = k;
            } else if (t - best < 1e-4 * sc.ds) {
              tie = true;
            }
          }
        if (best < kInf) {
          double col[3] = {sc.mono[0], sc.mono[1], sc.mono[2]};
          if (sc.colormap) {
            double s;  // |B| is finite: the sum is used as it is
            trilinear(sc.strength, sc.cells, code_point(sc.domain, sc.cells, o + (best_k * sc.ds) * d), s);
            const Rgb c = evaluate(*sc.colormap, normalize(sc.norm, s));
            col[0] = c.r, col[1] = c.g, col[2] = c.b;
          }
          const double shade = 0.45 + 0.55 * std::sqrt(std::max(0.0, 1.0 - best_q * best_q));
          for (int c = 0; c < 3; ++c) rgb[c] = shade * col[c];
          im.hit[at] = 1;
          im.depth[at] = best;
        }
        im.ambiguous[at] = tie;
      }
      for (int c = 0; c < 3; ++c) im.rgb8[3 * at + c] = to8(rgb[c]);
    }
  return im;
}

}  // namespace helio::reference
