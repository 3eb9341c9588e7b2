#include "tests/reference/volume_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace helio::reference {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Line = RefRay;

Vec3 at(const Line& r, double t) { return r.o + t * r.d; }

// Distance from the half-line to the point q, with the ray parameter of the nearest point.
double point_distance(const Line& r, const Vec3& q, double& t) {
  t = std::max(0.0, dot(q - r.o, r.d));
  return norm(at(r, t) - q);
}

// Nearest approach between the half-line and the segment a + s e, s in [0, len] (e unit).
// The distance is convex in s, so its minimum over [0, len] is at an end or at a stationary
// point: the line-line solution (where t > 0) or the foot of the eye on the edge line (t = 0).
double segment_distance(const Line& r, const Vec3& a, const Vec3& e, double len, double& t_out) {
  std::array<double, 4> cand{0.0, len, 0.0, 0.0};
  int n = 2;
  const double b = dot(r.d, e);
  const Vec3 w = r.o - a;
  const double denom = 1.0 - b * b;
  if (denom > 1e-12) cand[n++] = std::clamp((dot(w, e) - b * dot(w, r.d)) / denom, 0.0, len);
  cand[n++] = std::clamp(dot(w, e), 0.0, len);
  double best = kInf;
  t_out = kInf;
  for (int i = 0; i < n; ++i) {
    double t;
    const double dist = point_distance(r, a + cand[static_cast<std::size_t>(i)] * e, t);
    // Equal distances (an edge seen end-on) resolve to the nearer depth.
    if (dist < best - 1e-15 * (1.0 + dist) || (std::abs(dist - best) <= 1e-15 * (1.0 + dist) && t < t_out)) {
      best = dist;
      t_out = t;
    }
  }
  return best;
}

struct Renderer {
  const VolumeRefCamera& cam;
  const VolumeRefScene& sc;
  ValueNormalization norm;
  double ds = 0, r_step = 0, tan_half = 0, spine_k = 0, tol = 0;
  Vec3 spine_rgb{1, 1, 1};

  // Trilinear at world point p; false when a corner is not finite.
  bool sample(const Vec3& p, double& v) const {
    return trilinear(sc.values, sc.cells, code_point(sc.domain, sc.cells, p), v);
  }

  // Nearest spine hit along the ray: depth, or +inf; sets kSpineEdge on near-misses.
  double spine_hit(const Line& r, std::uint8_t& flags) const {
    double best = kInf;
    const Box& b = sc.region;
    for (int a = 0; a < 3; ++a) {
      const int p = (a + 1) % 3, q = (a + 2) % 3;
      Vec3 e{0, 0, 0};
      e[static_cast<std::size_t>(a)] = 1.0;
      for (int m = 0; m < 4; ++m) {
        Vec3 start = b.lo;
        start[static_cast<std::size_t>(p)] = (m & 1) ? b.hi[p] : b.lo[p];
        start[static_cast<std::size_t>(q)] = (m & 2) ? b.hi[q] : b.lo[q];
        double t;
        const double dist = segment_distance(r, start, e, b.hi[a] - b.lo[a], t);
        const double radius = cam.perspective ? spine_k * t : spine_k;
        if (std::abs(dist - radius) <= 1e-3 * radius) flags |= kSpineEdge;
        if (dist <= radius) best = std::min(best, t);
      }
    }
    return best;
  }

  bool near(double a, double b) const { return std::abs(a - b) <= tol; }

  // How squarely the field's gradient at p faces the ray (|G . d| / |G|, the gradient from
  // central differences half a cell either side in code units, in world units): shade.cl's
  // rule in double. 1 where the gradient is zero or not finite.
  double facing(const Vec3& p, const Vec3& d) const {
    const Vec3 x = code_point(sc.domain, sc.cells, p);
    double dot_gd = 0.0, g2 = 0.0;
    for (std::size_t a = 0; a < 3; ++a) {
      Vec3 hi = x, lo = x;
      hi[a] += 0.5;
      lo[a] -= 0.5;
      double vh, vl;
      if (!trilinear(sc.values, sc.cells, hi, vh) || !trilinear(sc.values, sc.cells, lo, vl)) return 1.0;
      const double inv_h = static_cast<double>(sc.cells[a]) / (sc.domain.hi[a] - sc.domain.lo[a]);
      const double g = (vh - vl) * inv_h;
      dot_gd += g * d[a];
      g2 += g * g;
    }
    if (!(g2 > 0.0) || !std::isfinite(g2)) return 1.0;
    return std::min(1.0, std::abs(dot_gd) / std::sqrt(g2));
  }

  // Normalized value at ray parameter t, or -1 where a corner is not finite.
  double position(const Line& r, double t) const {
    double v;
    return sample(at(r, t), v) ? normalize(norm, v) : -1.0;
  }

  void pixel(int i, int j, VolumeRefImage& img, std::int64_t& taken) const {
    const Line r = camera_ray(cam, tan_half, i, j);
    std::uint8_t flags = 0;
    const double t_spine = sc.spine ? spine_hit(r, flags) : kInf;
    double C[3] = {0, 0, 0}, A = 0;
    double t0, t1;
    if (clip(r, sc.region, t0, t1)) {
      const double stop = std::min(t1, t_spine);
      std::int64_t k = first_lattice_index(t0, ds);
      // A float renderer may put the lattice points next to a boundary on the other side.
      // (t0 = 0 is exact: the ray starts inside and k = 0 sits on its origin.)
      if (t0 > 0.0 && (near(static_cast<double>(k) * ds, t0) || near(static_cast<double>(k - 1) * ds, t0)))
        flags |= kClipBoundary;
      bool terminated = false;
      if (sc.preintegrate) {
        terminated = march_segments(sc, ds, t0, stop, [&](double t) { return position(r, t); }, C, A, taken, flags,
                                    kEarlyTermTie);
        k = first_lattice_index(stop, ds);
      }
      for (; !sc.preintegrate && static_cast<double>(k) * ds < stop; ++k) {
        const double t = static_cast<double>(k) * ds;
        double v;
        ++taken;
        if (!sample(at(r, t), v)) continue;
        const double w = add_sample(sc, norm, r_step, v, C, A, sc.shading ? facing(at(r, t), r.d) : -1.0);
        if (w > 0.0 && A >= sc.early_term_alpha) {
          terminated = true;
          if (A - sc.early_term_alpha < 1e-5) flags |= kEarlyTermTie;
          break;
        }
      }
      if (!terminated) {
        const double last = static_cast<double>(k) * ds;  // first lattice point not taken
        if (near(last, t1) || near(static_cast<double>(k - 1) * ds, t1)) flags |= kClipBoundary;
        if (t_spine < kInf && (near(last, t_spine) || near(static_cast<double>(k - 1) * ds, t_spine)))
          flags |= kSpineDepth;
        if (sc.early_term_alpha - A < 1e-5) flags |= kEarlyTermTie;
      }
    }
    if (t_spine < kInf) {
      const double w = 1.0 - A;
      for (int c = 0; c < 3; ++c) C[c] += w * spine_rgb[static_cast<std::size_t>(c)];
      A += w;
    }
    store_pixel(img, static_cast<std::size_t>(j) * cam.width + i, C, A, sc.background, flags);
  }
};

}  // namespace

RefRay camera_ray(const VolumeRefCamera& cam, double tan_half, int i, int j) {
  const double px = i + 0.5, py = j + 0.5;
  const double aspect = static_cast<double>(cam.width) / cam.height;
  if (cam.perspective) {
    const double x = (2.0 * px / cam.width - 1.0) * tan_half * aspect;
    const double y = (1.0 - 2.0 * py / cam.height) * tan_half;
    return {cam.eye, normalized(cam.forward + x * cam.right + y * cam.up)};
  }
  const double u = (px / cam.width - 0.5) * cam.ortho_height * aspect;
  const double v = (0.5 - py / cam.height) * cam.ortho_height;
  return {cam.eye + u * cam.right + v * cam.up, cam.forward};
}

VolumeRefImage render_volume_reference(const VolumeRefCamera& camera, const VolumeRefScene& scene) {
  Renderer R{camera, scene, make_normalization(scene.min, scene.max, scene.log)};
  R.ds = scene.step_size > 0 ? scene.step_size : norm(scene.region.hi - scene.region.lo) / scene.samples;
  R.r_step = opacity_exponent(scene, R.ds);
  R.tan_half = std::tan(camera.fov_deg * std::numbers::pi / 360.0);
  // Radius: half the spine width in pixels, a pixel being one image row at the hit depth.
  R.spine_k = camera.perspective ? 0.5 * scene.spine_width * 2.0 * R.tan_half / camera.height
                                 : 0.5 * scene.spine_width * camera.ortho_height / camera.height;
  const auto& bg = scene.background;
  const double lum = 0.2126 * bg[0] + 0.7152 * bg[1] + 0.0722 * bg[2];
  R.spine_rgb = lum < 0.5 ? Vec3{1, 1, 1} : Vec3{0, 0, 0};
  // Float rounding of ray parameters grows with the distance scale of the scene.
  R.tol = 1e-6 * (norm(camera.eye - 0.5 * (scene.region.lo + scene.region.hi)) +
                        norm(scene.domain.hi - scene.domain.lo));

  VolumeRefImage img;
  img.width = camera.width;
  img.height = camera.height;
  img.assign(static_cast<std::size_t>(camera.width) * camera.height);
  const int threads = row_workers();
  std::vector<std::int64_t> taken(static_cast<std::size_t>(threads), 0);
  for_each_row(camera.height, threads, [&](int w, int j) {
    for (int i = 0; i < camera.width; ++i) R.pixel(i, j, img, taken[static_cast<std::size_t>(w)]);
  });
  for (auto t : taken) img.samples_taken += t;
  return img;
}

}  // namespace helio::reference
