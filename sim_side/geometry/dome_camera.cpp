#include "sim_side/geometry/dome_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace helio {
namespace {

// An up hint within this angle of the zenith leaves `right` undefined to working precision.
constexpr double kMinUpAngle = 1e-6;

DomeCameraBuild fail(std::string key, std::string message) {
  DomeCameraBuild b;
  b.error = error_at(std::move(key), std::move(message));
  return b;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// The up hint without its zenith component, or empty when it is (nearly) parallel.
std::optional<Vec3> screen_up(const Vec3& zenith, const Vec3& hint) {
  if (!(norm(hint) > 0.0)) return std::nullopt;
  const Vec3 h = normalized(hint);
  const Vec3 side = cross(zenith, h);
  if (!(norm(side) > std::sin(kMinUpAngle))) return std::nullopt;
  return normalized(h - dot(h, zenith) * zenith);
}

}  // namespace

DomeCameraBuild make_dome_camera(const CameraConfig& config, const Box& domain, int width, int height,
                                 const Vec3& pan) {
  if (config.mode != CameraMode::dome)
    return fail("render.camera.mode", "the dome camera needs mode = \"dome\"");
  if (width <= 0 || height <= 0 || width != height)
    return fail("render.camera.mode", "\"dome\" needs a square frame, but render.width = " + std::to_string(width) +
                                          " and render.height = " + std::to_string(height) +
                                          " (set render.resolution, or width equal to height)");
  if (!(config.dome_fov > 0.0 && config.dome_fov <= 360.0))
    return fail("render.camera.dome_fov", "= " + num(config.dome_fov) + " must lie in (0, 360] degrees");
  if (config.dome_radius && !(*config.dome_radius >= 0.0 && std::isfinite(*config.dome_radius)))
    return fail("render.camera.dome_radius", "= " + num(*config.dome_radius) + " must be finite and >= 0");

  const Vec3 eye = config.position ? *config.position : box_center(domain);
  if (!finite3(eye)) return fail("render.camera.position", "must be finite");
  const Vec3 look_at = config.look_at ? *config.look_at : eye + Vec3{0.0, 0.0, 1.0};
  if (!finite3(look_at)) return fail("render.camera.look_at", "must be finite");
  const Vec3 view = look_at - eye;
  const double scale = std::max({box_diagonal(domain), norm(eye), norm(look_at), 1e-300});
  if (!(norm(view) > 1e-12 * scale))
    return fail("render.camera.look_at", "coincides with render.camera.position: the dome has no zenith");
  const Vec3 zenith = normalized(view);

  std::optional<Vec3> up;
  if (config.up) {
    if (!finite3(*config.up)) return fail("render.camera.up", "must be finite");
    up = screen_up(zenith, *config.up);
    if (!up)
      return fail("render.camera.up", "has zero length or is parallel to the dome zenith "
                                      "(render.camera.look_at - position)");
  } else {
    up = screen_up(zenith, {0.0, 1.0, 0.0});
    if (!up) up = screen_up(zenith, {0.0, 0.0, 1.0});  // zenith along y: +z is then perpendicular
  }

  DomeCameraBuild b;
  DomeCamera& c = b.camera;
  c.eye = eye + pan;
  c.zenith = zenith;
  c.up = *up;
  c.right = normalized(cross(zenith, c.up));
  c.fov_deg = config.dome_fov;
  c.half_fov = 0.5 * config.dome_fov * std::numbers::pi / 180.0;
  const Vec3 size = box_size(domain);
  c.clip_radius = config.dome_radius ? *config.dome_radius : 0.5 * std::min({size[0], size[1], size[2]});
  c.width = width;
  c.height = height;
  return b;
}

std::optional<Vec3> dome_direction(const DomeCamera& cam, double px, double py) {
  const double u = 2.0 * px / cam.width - 1.0, v = 1.0 - 2.0 * py / cam.height;
  const double q = std::sqrt(u * u + v * v);
  if (q > 1.0) return std::nullopt;
  const double theta = q * cam.half_fov;
  if (q == 0.0) return cam.zenith;
  const double s = std::sin(theta) / q;
  return std::cos(theta) * cam.zenith + (s * u) * cam.right + (s * v) * cam.up;
}

std::optional<Ray> dome_pixel_ray(const DomeCamera& cam, int i, int j) {
  const auto d = dome_direction(cam, i + 0.5, j + 0.5);
  if (!d) return std::nullopt;
  return Ray{cam.eye, *d};
}

std::optional<DomePoint> dome_project(const DomeCamera& cam, const Vec3& world) {
  const Vec3 d = world - cam.eye;
  const double dist = norm(d);
  if (!(dist > 0.0)) return std::nullopt;
  const double a = dot(d, cam.right), b = dot(d, cam.up), z = dot(d, cam.zenith);
  const double side = std::sqrt(a * a + b * b);
  if (side == 0.0 && z < 0.0) return std::nullopt;  // the nadir
  DomePoint p;
  p.distance = dist;
  p.zenith_angle = std::atan2(side, z);
  const double q = p.zenith_angle / cam.half_fov;
  const double u = side > 0.0 ? q * a / side : 0.0, v = side > 0.0 ? q * b / side : 0.0;
  p.px = 0.5 * cam.width * (u + 1.0);
  p.py = 0.5 * cam.height * (1.0 - v);
  return p;
}

}  // namespace helio
