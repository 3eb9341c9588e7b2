#include "sim_side/geometry/dome_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace helio {
namespace {

// Angular slack (radians) for the host's double against the kernel's float directions; the
// one-pixel margin covers the rest.
constexpr double kAngleSlack = 1e-6;

proto::PixelBox whole(const DomeCamera& cam) {
  return {0, 0, static_cast<std::uint32_t>(cam.width), static_cast<std::uint32_t>(cam.height)};
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

// Pixel rectangle of the disk-coordinate rectangle [u0, u1] x [v0, v1], one pixel wider on
// every side, clipped to the image.
proto::PixelBox to_pixels(const DomeCamera& cam, double u0, double u1, double v0, double v1) {
  const double x0 = 0.5 * cam.width * (u0 + 1.0), x1 = 0.5 * cam.width * (u1 + 1.0);
  const double y0 = 0.5 * cam.height * (1.0 - v1), y1 = 0.5 * cam.height * (1.0 - v0);
  auto clip = [](double v, int hi) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi))); };
  const int ix0 = clip(std::floor(x0) - 1, cam.width), ix1 = clip(std::ceil(x1) + 1, cam.width);
  const int iy0 = clip(std::floor(y0) - 1, cam.height), iy1 = clip(std::ceil(y1) + 1, cam.height);
  if (ix1 <= ix0 || iy1 <= iy0) return {};
  return {static_cast<std::uint32_t>(ix0), static_cast<std::uint32_t>(iy0), static_cast<std::uint32_t>(ix1 - ix0),
          static_cast<std::uint32_t>(iy1 - iy0)};
}

}  // namespace

proto::PixelBox dome_footprint(const DomeCamera& cam, const Box& box) {
  // The nearest point of the box: beyond the clip radius nothing of it is sampled.
  Vec3 nearest;
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    nearest[a] = std::clamp(cam.eye[a], box.lo[a], box.hi[a]);
    inside = inside && cam.eye[a] >= box.lo[a] && cam.eye[a] <= box.hi[a];
  }
  if (cam.clip_radius > 0.0 && norm(nearest - cam.eye) >= cam.clip_radius) return {};
  if (inside) return whole(cam);

  const Vec3 axis = normalized(box_center(box) - cam.eye);
  double alpha = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{(c & 1) ? box.hi[0] : box.lo[0], (c & 2) ? box.hi[1] : box.lo[1], (c & 4) ? box.hi[2] : box.lo[2]};
    const Vec3 d = p - cam.eye;
    if (!(norm(d) > 0.0)) return whole(cam);  // the eye on a corner
    alpha = std::max(alpha, angle_between(axis, d));
  }
  alpha += kAngleSlack;
  if (!(alpha < 0.5 * std::numbers::pi)) return whole(cam);

  const double theta_c = angle_between(cam.zenith, axis);
  const double theta0 = std::max(0.0, theta_c - alpha), theta1 = std::min(std::numbers::pi, theta_c + alpha);
  const double q0 = theta0 / cam.half_fov, q1 = std::min(1.0, theta1 / cam.half_fov);
  if (q0 > 1.0) return {};  // beyond the rim
  if (theta_c - alpha <= 0.0 || theta_c + alpha >= std::numbers::pi) return to_pixels(cam, -q1, q1, -q1, q1);

  const double phi_c = std::atan2(dot(axis, cam.up), dot(axis, cam.right));
  const double dphi = std::asin(std::min(1.0, std::sin(alpha) / std::sin(theta_c)));
  const double phi0 = phi_c - dphi, phi1 = phi_c + dphi;
  // u = q cos(phi), v = q sin(phi) are linear in q and reach their extremes over phi at the
  // sector's ends or where the sector crosses an axis direction (a multiple of pi / 2).
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
  auto take = [&](double phi) {
    for (double q : {q0, q1}) {
      u0 = std::min(u0, q * std::cos(phi));
      u1 = std::max(u1, q * std::cos(phi));
      v0 = std::min(v0, q * std::sin(phi));
      v1 = std::max(v1, q * std::sin(phi));
    }
  };
  take(phi0);
  take(phi1);
  for (int k = static_cast<int>(std::ceil(phi0 / (0.5 * std::numbers::pi))); k * 0.5 * std::numbers::pi <= phi1; ++k) take(k * 0.5 * std::numbers::pi);
  return to_pixels(cam, u0, u1, v0, v1);
}

}  // namespace helio
