#include "tests/reference/tube_reference.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <limits>
#include <numbers>

namespace helio::reference {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Closest approach of the half-line o + t d to the segment [a, b]: squared distance is convex
// in the segment parameter; solve the 2x2 system, clamp, and fall back to the ends. s_out is
// the segment parameter there.
double approach(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, double& t_out, double& s_out) {
  const Vec3 u = b - a, w = o - a;
  const double uu = dot(u, u), du = dot(d, u), dw = dot(d, w), uw = dot(u, w);
  double best = kInf;
  auto consider = [&](double s) {
    s = std::clamp(s, 0.0, 1.0);
    const Vec3 q = a + s * u;
    const double t = std::max(0.0, dot(q - o, d));
    const double dist = norm(o + t * d - q);
    if (dist < best) best = dist, t_out = t, s_out = s;
  };
  const double denom = uu - du * du;
  if (denom > 1e-14 * uu) consider((uw - du * dw) / denom);
  if (uu > 0.0) consider(uw / uu);
  consider(0.0);
  consider(1.0);
  return best;
}

Vec3 unit(const Vec3& v) {
  const double l = norm(v);
  return l > 0.0 ? (1.0 / l) * v : v;
}

// The normal's cosine with -d where o + t d enters the tube of radius r about segment i of the
// polyline p, the ray's closest approach (within r) at t_c and segment parameter s: the
// cylinder through that point along the tangent blended from the joints' (the mean of the two
// segments' directions) by s, at a line's rounded ends too.
double tube_facing(const Vec3& o, const Vec3& d, const std::vector<Vec3>& p, std::size_t i, double r, double t_c,
                   double s) {
  const Vec3 &a = p[i], &b = p[i + 1];
  const Vec3 u = unit(b - a);
  const Vec3 w = o + t_c * d - (a + s * (b - a));
  const bool has_prev = i > 0, has_next = i + 2 < p.size();
  const Vec3 ta = has_prev ? unit(unit(a - p[i - 1]) + u) : u;
  const Vec3 tb = has_next ? unit(u + unit(p[i + 2] - b)) : u;
  const Vec3 ax = unit(ta + s * (tb - ta));
  const Vec3 n = w - dot(w, ax) * ax, dp = d - dot(d, ax) * ax;
  const double qa = dot(dp, dp), qb = dot(n, dp), qc = dot(n, n) - r * r, h = qb * qb - qa * qc;
  const double t = qa > 0.0 && h >= 0.0 ? (-qb - std::sqrt(h)) / qa : 0.0;  // h < 0: unreachable
  const Vec3 ne = n + t * dp;
  const double nn = norm(ne);
  return nn > 0.0 ? std::clamp(-dot(ne, d) / nn, 0.0, 1.0) : 1.0;
}

struct Event {
  double t, k, alpha, shade;
  std::size_t id;
};


// Every pixel's ray (none outside a dome's disk), a pixel's world width at depth t
// (px0 + px_per_t t) and the clip index, whichever camera gives them.
struct TubeRays {
  int width = 0, height = 0;
  std::function<std::optional<RefRay>(int, int)> ray;
  double px0 = 0.0, px_per_t = 0.0;
  std::int64_t k_clip = std::numeric_limits<std::int64_t>::max();
};

TubeRefImage render_tubes(const TubeRays& rays, const TubeRefScene& sc) {
  TubeRefImage im;
  im.width = rays.width;
  im.height = rays.height;
  const std::size_t n = static_cast<std::size_t>(rays.width) * rays.height;
  im.rgb8.resize(3 * n);
  im.hit.assign(n, 0);
  im.ambiguous.assign(n, 0);
  im.depth.assign(n, kInf);
  std::vector<Event> events;
  std::vector<double> dist, tc, seg_s;
  for (int j = 0; j < rays.height; ++j)
    for (int i = 0; i < rays.width; ++i) {
      const std::optional<RefRay> ray = rays.ray(i, j);
      const std::size_t at = static_cast<std::size_t>(j) * rays.width + i;
      double rgb[3] = {sc.background[0], sc.background[1], sc.background[2]};
      // Samples exist for t in [t0, t1) of the region (t >= 0) and below the clip index.
      double t0 = 0.0, t1 = 0.0;
      if (ray && clip(*ray, sc.region, t0, t1)) {
        const Vec3 &o = ray->o, &d = ray->d;
        const double k_lo = std::ceil(t0 / sc.ds);
        const double k_hi = std::min(std::ceil(t1 / sc.ds), static_cast<double>(rays.k_clip));  // k_lo .. k_hi - 1
        events.clear();
        bool tie = false;
        std::size_t id = 0;  // the segment's place in one global order (the kernel's ties)
        for (const FieldLine& l : sc.lines) {
          const std::size_t ns = l.points.size() < 2 ? 0 : l.points.size() - 1;
          dist.assign(ns, 0.0);
          tc.assign(ns, 0.0);
          seg_s.assign(ns, 0.0);
          for (std::size_t s = 0; s < ns; ++s) dist[s] = approach(o, d, l.points[s], l.points[s + 1], tc[s], seg_s[s]);
          for (std::size_t s = 0; s < ns; ++s, ++id) {
            const double t = tc[s];
            const double pw = rays.px0 + rays.px_per_t * t;
            const double r = std::max(0.5 * sc.ds, sc.radius_px * pw);
            if (dist[s] > r + 0.5 * pw) continue;
            // A local minimum along the line (the earlier segment keeps a tie); within rounding
            // of a neighbour's distance a float renderer may pick the other one, which matters
            // unless both are nearest at their shared joint (the same point, depth and tangent).
            const bool joint_prev = s > 0 && seg_s[s - 1] >= 1.0 && seg_s[s] <= 0.0;
            const bool joint_next = s + 1 < ns && seg_s[s] >= 1.0 && seg_s[s + 1] <= 0.0;
            tie = tie || (s > 0 && !joint_prev && std::abs(dist[s - 1] - dist[s]) < 1e-4 * r) ||
                  (s + 1 < ns && !joint_next && std::abs(dist[s + 1] - dist[s]) < 1e-4 * r);
            if ((s > 0 && dist[s - 1] <= dist[s]) || (s + 1 < ns && dist[s + 1] < dist[s])) continue;
            // Within rounding of a window edge or of the region's ends, either sample may own it.
            tie = tie || std::abs(t / sc.ds - std::floor(t / sc.ds) - 0.5) < 1e-4 || std::abs(t - t0) < 1e-4 * sc.ds ||
                  std::abs(t - t1) < 1e-4 * sc.ds;
            const double k = std::floor(t / sc.ds + 0.5);
            if (k < k_lo || k >= k_hi) continue;
            double facing = 0.0;  // in the fringe: the silhouette's
            if (dist[s] < r) facing = tube_facing(o, d, l.points, s, r, t, seg_s[s]);
            const double alpha = std::clamp(0.5 + (r - dist[s]) / pw, 0.0, 1.0);
            events.push_back({t, k, alpha, 0.45 + 0.55 * facing, id});
          }
        }
        std::sort(events.begin(), events.end(),
                  [](const Event& x, const Event& y) { return x.t < y.t || (x.t == y.t && x.id < y.id); });
        for (std::size_t e = 1; e < events.size(); ++e) tie = tie || events[e].t - events[e - 1].t < 1e-4 * sc.ds;
        // Front to back, premultiplied; an opaque event ends the ray.
        double C[3] = {0.0, 0.0, 0.0}, A = 0.0;
        for (const Event& e : events) {
          double col[3] = {sc.mono[0], sc.mono[1], sc.mono[2]};
          if (sc.colormap) {
            double v;  // |B| is finite: the sum is used as it is
            trilinear(sc.strength, sc.cells, code_point(sc.domain, sc.cells, o + (e.k * sc.ds) * d), v);
            const Rgb c = evaluate(*sc.colormap, normalize(sc.norm, v));
            col[0] = c.r, col[1] = c.g, col[2] = c.b;
          }
          const double w = (1.0 - A) * e.alpha;
          for (int c = 0; c < 3; ++c) C[c] += w * e.shade * col[c];
          A += w;
          if (e.alpha >= 1.0) break;
        }
        if (!events.empty()) {
          for (int c = 0; c < 3; ++c) rgb[c] = C[c] + (1.0 - A) * rgb[c];
          im.hit[at] = 1;
          im.depth[at] = events.front().t;
        }
        im.ambiguous[at] = tie;
      }
      for (int c = 0; c < 3; ++c) im.rgb8[3 * at + c] = to8(rgb[c]);
    }
  return im;
}


}  // namespace

TubeRefImage render_tube_reference(const VolumeRefCamera& cam, const TubeRefScene& sc) {
  const double tan_half = std::tan(cam.fov_deg * std::numbers::pi / 360.0);
  TubeRays rays;
  rays.width = cam.width;
  rays.height = cam.height;
  rays.ray = [&](int i, int j) { return std::optional<RefRay>(camera_ray(cam, tan_half, i, j)); };
  if (cam.perspective) rays.px_per_t = 2.0 * tan_half / cam.height;
  else rays.px0 = cam.ortho_height / cam.height;
  return render_tubes(rays, sc);
}

TubeRefImage render_tube_reference(const DomeRefCamera& cam, const TubeRefScene& sc, std::int64_t k_clip) {
  TubeRays rays;
  rays.width = rays.height = cam.size;
  rays.ray = [&](int i, int j) -> std::optional<RefRay> {
    const std::optional<Vec3> d = dome_ref_direction(cam, i, j);
    if (!d) return std::nullopt;
    return RefRay{cam.eye, *d};
  };
  rays.px_per_t = cam.fov_deg * std::numbers::pi / 180.0 / cam.size;
  rays.k_clip = k_clip;
  return render_tubes(rays, sc);
}

}  // namespace helio::reference
