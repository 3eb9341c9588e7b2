#include "sim_side/geometry/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace helio {
namespace {

// Up within this angle of the view direction leaves `right` undefined to working precision.
constexpr double kMinUpAngle = 1e-6;

CameraBuild fail(std::string key, std::string message) {
  CameraBuild b;
  b.error = error_at(std::move(key), std::move(message));
  return b;
}

}  // namespace

CameraBuild make_camera(const CameraConfig& config, const Box& region, int width, int height, const Vec3& pan) {
  if (config.mode == CameraMode::dome)
    return fail("render.camera.mode", "\"dome\" is not an orthographic or perspective camera");
  if (width <= 0) return fail("render.width", "must be > 0, got " + std::to_string(width));
  if (height <= 0) return fail("render.height", "must be > 0, got " + std::to_string(height));

  const Vec3 center = box_center(region);
  const double diag = box_diagonal(region);
  const double push = 1.7 * diag / std::sqrt(3.0);
  Vec3 eye = config.position ? *config.position : center + Vec3{push, push, push};
  Vec3 look_at = config.look_at ? *config.look_at : center;
  const Vec3 up_hint = config.up ? *config.up : Vec3{0.0, 0.0, 1.0};
  if (!finite3(eye)) return fail("render.camera.position", "must be finite");
  if (!finite3(look_at)) return fail("render.camera.look_at", "must be finite");
  if (!finite3(up_hint)) return fail("render.camera.up", "must be finite");

  const Vec3 view = look_at - eye;
  const double scale = std::max({diag, norm(eye), norm(look_at), 1e-300});
  if (!(norm(view) > 1e-12 * scale))
    return fail("render.camera.position", "coincides with render.camera.look_at: no view direction");
  if (!(norm(up_hint) > 0.0)) return fail("render.camera.up", "has zero length");
  const Vec3 forward = normalized(view);
  const Vec3 side = cross(forward, normalized(up_hint));
  // |forward x up| = sin(angle between them).
  if (!(norm(side) > std::sin(kMinUpAngle)))
    return fail("render.camera.up", "is parallel to the view direction (render.camera.look_at - position)");

  CameraBuild b;
  Camera& c = b.camera;
  c.mode = config.mode;
  c.forward = forward;
  c.right = normalized(side);
  c.up = cross(c.right, forward);
  c.width = width;
  c.height = height;
  c.fov_deg = config.fov;
  if (config.mode == CameraMode::perspective) {
    if (!(config.fov > 0.0 && config.fov < 180.0))
      return fail("render.camera.fov", "= " + std::to_string(config.fov) + " must lie in (0, 180) degrees");
    c.tan_half_fov = std::tan(0.5 * config.fov * std::numbers::pi / 180.0);
  }
  c.ortho_height = config.ortho_height ? *config.ortho_height : diag;
  if (config.mode == CameraMode::orthographic && !(c.ortho_height > 0.0 && std::isfinite(c.ortho_height)))
    return fail("render.camera.ortho_height", "must be finite and > 0");
  c.eye = eye + pan;
  c.look_at = look_at + pan;
  return b;
}

Ray camera_ray(const Camera& cam, double px, double py) {
  const double aspect = static_cast<double>(cam.width) / static_cast<double>(cam.height);
  if (cam.mode == CameraMode::perspective) {
    const double x = (2.0 * px / cam.width - 1.0) * cam.tan_half_fov * aspect;
    const double y = (1.0 - 2.0 * py / cam.height) * cam.tan_half_fov;
    return Ray{cam.eye, normalized(cam.forward + x * cam.right + y * cam.up)};
  }
  const double u = (px / cam.width - 0.5) * cam.ortho_height * aspect;
  const double v = (0.5 - py / cam.height) * cam.ortho_height;
  return Ray{cam.eye + u * cam.right + v * cam.up, cam.forward};
}

Projection project(const Camera& cam, const Vec3& world) {
  const double aspect = static_cast<double>(cam.width) / static_cast<double>(cam.height);
  const Vec3 d = world - cam.eye;
  const double a = dot(d, cam.right), b = dot(d, cam.up), f = dot(d, cam.forward);
  Projection p;
  if (cam.mode == CameraMode::perspective) {
    p.in_front = f > 0.0;
    if (!p.in_front) return p;
    p.px = 0.5 * cam.width * (a / (f * cam.tan_half_fov * aspect) + 1.0);
    p.py = 0.5 * cam.height * (1.0 - b / (f * cam.tan_half_fov));
    p.t = norm(d);
    return p;
  }
  p.px = cam.width * (a / (cam.ortho_height * aspect) + 0.5);
  p.py = cam.height * (0.5 - b / cam.ortho_height);
  p.t = f;
  p.in_front = f >= 0.0;
  return p;
}

}  // namespace helio
