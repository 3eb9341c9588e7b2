#include "tests/reference/dome_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "sim_side/render/transfer_function.hpp"

namespace helio::reference {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Tracer {
  const DomeRefCamera& cam;
  const DomeRefScene& sc;
  ValueNormalization norm;
  double ds = 0, r_step = 0, tol = 0;
  std::int64_t k_clip = std::numeric_limits<std::int64_t>::max();

  double cell(std::int64_t i, std::int64_t j, std::int64_t k) const {
    const auto& n = sc.cells;
    i = std::clamp<std::int64_t>(i, 0, n[0] - 1);
    j = std::clamp<std::int64_t>(j, 0, n[1] - 1);
    k = std::clamp<std::int64_t>(k, 0, n[2] - 1);
    return sc.values[static_cast<std::size_t>(i + n[0] * (j + n[1] * k))];
  }

  bool sample(const Vec3& p, double& v) const {
    if (sc.analytic) {
      v = sc.analytic(p);
      return std::isfinite(v);
    }
    std::array<std::int64_t, 3> i0{};
    std::array<double, 3> f{};
    for (int a = 0; a < 3; ++a) {
      const double x = (p[a] - sc.domain.lo[a]) / (sc.domain.hi[a] - sc.domain.lo[a]) * sc.cells[a] - 0.5;
      const double fl = std::floor(x);
      i0[a] = static_cast<std::int64_t>(fl);
      f[a] = x - fl;
    }
    double acc = 0.0;
    for (int c = 0; c < 8; ++c) {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
      const double val = cell(i0[0] + dx, i0[1] + dy, i0[2] + dz);
      if (!std::isfinite(val)) return false;
      acc += (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]) * val;
    }
    v = acc;
    return true;
  }

  // Entry and exit of the ray from the eye along unit d in the region, t >= 0.
  bool clip(const Vec3& d, double& t0, double& t1) const {
    t0 = 0.0;
    t1 = kInf;
    for (int a = 0; a < 3; ++a) {
      if (d[a] == 0.0) {
        if (cam.eye[a] < sc.region.lo[a] || cam.eye[a] >= sc.region.hi[a]) return false;
        continue;
      }
      const double u = (sc.region.lo[a] - cam.eye[a]) / d[a], w = (sc.region.hi[a] - cam.eye[a]) / d[a];
      t0 = std::max(t0, std::min(u, w));
      t1 = std::min(t1, std::max(u, w));
    }
    return t1 > t0;
  }

  bool near(double a, double b) const { return std::abs(a - b) <= tol; }

  void pixel(int i, int j, DomeRefImage& img) const {
    const std::size_t p = static_cast<std::size_t>(j) * cam.size + i;
    const double x = 2.0 * (i + 0.5) / cam.size - 1.0, y = 1.0 - 2.0 * (j + 0.5) / cam.size;
    const double radius = std::hypot(x, y);
    std::uint8_t flags = 0;
    if (std::abs(radius - 1.0) < 1e-6) flags |= kDomeRim;
    double C[3] = {0, 0, 0}, A = 0;
    if (radius <= 1.0) {
      img.in_disk[p] = 1;
      const double zen = radius * cam.fov_deg * std::numbers::pi / 360.0;  // zenith angle
      const double az = std::atan2(y, x);
      const Vec3 d = std::cos(zen) * cam.zenith +
                     std::sin(zen) * (std::cos(az) * cam.right + std::sin(az) * cam.up);
      double t0, t1;
      if (clip(d, t0, t1)) {
        auto k = static_cast<std::int64_t>(std::ceil(t0 / ds));
        while (k > 0 && static_cast<double>(k - 1) * ds >= t0) --k;
        while (static_cast<double>(k) * ds < t0) ++k;
        if (t0 > 0.0 && (near(static_cast<double>(k) * ds, t0) || near(static_cast<double>(k - 1) * ds, t0)))
          flags |= kDomeBoundary;
        bool terminated = false;
        for (; k < k_clip && static_cast<double>(k) * ds < t1; ++k) {
          double v;
          if (!sample(cam.eye + (static_cast<double>(k) * ds) * d, v)) continue;
          const double tn = normalize(norm, v);
          const Rgb c = evaluate(*sc.colormap, tn);
          const double a = corrected_alpha(ramp_alpha(sc.ramp, tn), r_step);
          const double w = (1.0 - A) * a;
          C[0] += w * c.r;
          C[1] += w * c.g;
          C[2] += w * c.b;
          A += w;
          if (A >= sc.early_term_alpha) {
            terminated = true;
            if (A - sc.early_term_alpha < 1e-5) flags |= kDomeEarlyTerm;
            break;
          }
        }
        if (!terminated && k < k_clip) {  // stopped by the region's exit, not by the clip index
          const double last = static_cast<double>(k) * ds;
          if (near(last, t1) || near(static_cast<double>(k - 1) * ds, t1)) flags |= kDomeBoundary;
          if (sc.early_term_alpha - A < 1e-5) flags |= kDomeEarlyTerm;
        }
      }
    }
    for (int c = 0; c < 3; ++c) {
      img.rgba[4 * p + c] = C[c];
      const double v = std::clamp(C[c] + (1.0 - A) * sc.background[static_cast<std::size_t>(c)], 0.0, 1.0);
      img.rgb8[3 * p + c] = static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
    }
    img.rgba[4 * p + 3] = A;
    img.ambiguous[p] = flags;
  }
};

}  // namespace

DomeRefImage render_dome_reference(const DomeRefCamera& camera, const DomeRefScene& scene) {
  Tracer T{camera, scene, make_normalization(scene.min, scene.max, scene.log)};
  const double across = camera.clip_radius > 0.0 ? camera.clip_radius : norm(scene.region.hi - scene.region.lo);
  T.ds = scene.step_size > 0 ? scene.step_size : across / scene.samples;
  if (camera.clip_radius > 0.0) {
    if (!(scene.step_size > 0)) {
      T.k_clip = scene.samples;  // samples steps across the clip radius
    } else {
      T.k_clip = static_cast<std::int64_t>(std::ceil(camera.clip_radius / T.ds));
      while (T.k_clip > 0 && static_cast<double>(T.k_clip - 1) * T.ds >= camera.clip_radius) --T.k_clip;
      while (static_cast<double>(T.k_clip) * T.ds < camera.clip_radius) ++T.k_clip;
    }
  }
  T.r_step = T.ds / (norm(scene.domain.hi - scene.domain.lo) / 400.0);
  // Float rounding of ray parameters scales with the scene's size.
  T.tol = 2e-6 * (norm(scene.domain.hi - scene.domain.lo) + norm(camera.eye));

  DomeRefImage img;
  img.size = camera.size;
  const auto n = static_cast<std::size_t>(camera.size) * camera.size;
  img.rgba.assign(4 * n, 0.0);
  img.rgb8.assign(3 * n, 0);
  img.ambiguous.assign(n, 0);
  img.in_disk.assign(n, 0);
  const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 2u));
  std::vector<std::thread> pool;
  for (int w = 0; w < threads; ++w)
    pool.emplace_back([&, w] {
      for (int j = w; j < camera.size; j += threads)
        for (int i = 0; i < camera.size; ++i) T.pixel(i, j, img);
    });
  for (auto& th : pool) th.join();
  return img;
}

}  // namespace helio::reference
