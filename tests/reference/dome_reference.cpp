#include "tests/reference/dome_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace helio::reference {
namespace {

struct Tracer {
  const DomeRefCamera& cam;
  const DomeRefScene& sc;
  ValueNormalization norm;
  double ds = 0, r_step = 0, tol = 0;
  std::int64_t k_clip = std::numeric_limits<std::int64_t>::max();

  bool sample(const Vec3& p, double& v) const {
    if (sc.analytic) {
      v = sc.analytic(p);
      return std::isfinite(v);
    }
    return trilinear(sc.values, sc.cells, code_point(sc.domain, sc.cells, p), v);
  }

  bool near(double a, double b) const { return std::abs(a - b) <= tol; }

  void pixel(int i, int j, DomeRefImage& img) const {
    const std::size_t p = static_cast<std::size_t>(j) * cam.size + i;
    std::uint8_t flags = 0;
    bool rim = false;
    const std::optional<Vec3> dir = dome_ref_direction(cam, i, j, &rim);
    if (rim) flags |= kDomeRim;
    double C[3] = {0, 0, 0}, A = 0;
    if (dir) {
      img.in_disk[p] = 1;
      const Vec3 d = *dir;
      double t0, t1;
      if (clip(RefRay{cam.eye, d}, sc.region, t0, t1)) {
        std::int64_t k = first_lattice_index(t0, ds);
        if (t0 > 0.0 && (near(static_cast<double>(k) * ds, t0) || near(static_cast<double>(k - 1) * ds, t0)))
          flags |= kDomeBoundary;
        bool terminated = false;
        if (sc.preintegrate) {  // segments over [t0, min(t1, clip radius))
          const double stop = cam.clip_radius > 0.0 ? std::min(t1, cam.clip_radius) : t1;
          std::int64_t taken = 0;
          if (stop > t0)
            terminated = march_segments(
                sc, ds, t0, stop,
                [&](double t) {
                  double v;
                  return sample(cam.eye + t * d, v) ? normalize(norm, v) : -1.0;
                },
                C, A, taken, flags, kDomeEarlyTerm);
          k = k_clip;  // the point loop below does not run, nor its boundary checks
        }
        for (; k < k_clip && static_cast<double>(k) * ds < t1; ++k) {
          double v;
          if (!sample(cam.eye + (static_cast<double>(k) * ds) * d, v)) continue;
          add_sample(sc, norm, r_step, v, C, A);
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
    store_pixel(img, p, C, A, sc.background, flags);
  }
};

}  // namespace

std::optional<Vec3> dome_ref_direction(const DomeRefCamera& cam, int i, int j, bool* rim) {
  const double x = 2.0 * (i + 0.5) / cam.size - 1.0, y = 1.0 - 2.0 * (j + 0.5) / cam.size;
  const double radius = std::hypot(x, y);
  if (rim) *rim = std::abs(radius - 1.0) < 1e-6;
  if (radius > 1.0) return std::nullopt;
  const double zen = radius * cam.fov_deg * std::numbers::pi / 360.0;  // zenith angle
  const double az = std::atan2(y, x);
  return std::cos(zen) * cam.zenith + std::sin(zen) * (std::cos(az) * cam.right + std::sin(az) * cam.up);
}

DomeRefLattice dome_ref_lattice(const DomeRefCamera& camera, const MarchRefScene& scene) {
  DomeRefLattice l;
  const double across = camera.clip_radius > 0.0 ? camera.clip_radius : norm(scene.region.hi - scene.region.lo);
  l.ds = scene.step_size > 0 ? scene.step_size : across / scene.samples;
  l.k_clip = std::numeric_limits<std::int64_t>::max();
  if (camera.clip_radius > 0.0)  // samples steps across the clip radius, or the step's count up to it
    l.k_clip = scene.step_size > 0 ? first_lattice_index(camera.clip_radius, l.ds) : scene.samples;
  return l;
}

DomeRefImage render_dome_reference(const DomeRefCamera& camera, const DomeRefScene& scene) {
  Tracer T{camera, scene, make_normalization(scene.min, scene.max, scene.log)};
  const DomeRefLattice lattice = dome_ref_lattice(camera, scene);
  T.ds = lattice.ds;
  T.k_clip = lattice.k_clip;
  T.r_step = opacity_exponent(scene, T.ds);
  // Float rounding of ray parameters scales with the scene's size.
  T.tol = 2e-6 * (norm(scene.domain.hi - scene.domain.lo) + norm(camera.eye));

  DomeRefImage img;
  img.size = camera.size;
  const auto n = static_cast<std::size_t>(camera.size) * camera.size;
  img.assign(n);
  img.in_disk.assign(n, 0);
  for_each_row(camera.size, row_workers(), [&](int, int j) {
    for (int i = 0; i < camera.size; ++i) T.pixel(i, j, img);
  });
  return img;
}

}  // namespace helio::reference
