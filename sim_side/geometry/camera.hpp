#pragma once
// Orthographic and perspective cameras for the 3D volume mode.
//
// Frame: forward = unit(look_at - eye); right = unit(forward x up_hint); up = right x forward
// (right-handed, so the image shows +up at the top and +right to the right). The image is
// width x height pixels; pixel (i, j) covers [i, i+1) x [j, j+1) with its centre at
// (i + 0.5, j + 0.5); i grows to the right and j grows downwards.
//
// Defaults from the render region R (centre c, diagonal D = |hi - lo|):
//   eye = c + 1.7 D (1, 1, 1) / sqrt(3),  look_at = c,  up = +z,
//   ortho_height = D (world units of the image's vertical extent), fov = 35 degrees vertical.
// A moving view adds the same pan offset to eye and look_at (explicit or default): a pure pan,
// the view direction and the zoom stay fixed.
//
// Orthographic: all rays have direction `forward` and start on the image plane through the
// eye, perpendicular to forward, at eye + u right + v up with
//   u = (px / width - 1/2) * ortho_height * width / height,  v = (1/2 - py / height) * ortho_height.
// Only what lies in front of that plane (ray parameter t >= 0) is drawn. In particular, with
// the eye inside the box the half of the box behind the eye's plane is not drawn: the image is
// a cut through the volume at the eye, looking forward.
// Perspective: rays start at the eye with direction
//   unit(forward + x right + y up),  x = (2 px / width - 1) tan(fov/2) width / height,
//                                     y = (1 - 2 py / height) tan(fov/2).
#include <optional>

#include "sim_side/geometry/box.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/ray_box.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio {

struct Camera {
  CameraMode mode = CameraMode::orthographic;  // orthographic or perspective
  Vec3 eye{0.0, 0.0, 0.0};
  Vec3 look_at{0.0, 0.0, -1.0};
  Vec3 forward{0.0, 0.0, -1.0}, right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};
  double ortho_height = 1.0;
  double fov_deg = 35.0;
  double tan_half_fov = 0.0;  // tan(fov / 2), precomputed
  int width = 1, height = 1;
};

struct CameraBuild {
  Camera camera;
  std::optional<Diagnostic> error;  // names the render.camera.* (or render.width/height) key
};

// Resolves [render.camera] against the (unpanned) region; `pan` is the moving-view offset.
// Errors: eye == look_at (render.camera.position); up of zero length or within ~1e-6 rad of
// the view direction (render.camera.up); perspective fov outside (0, 180) (render.camera.fov);
// ortho_height <= 0 (render.camera.ortho_height); the dome mode, which has its own camera
// (render.camera.mode); width or height <= 0.
CameraBuild make_camera(const CameraConfig& config, const Box& region, int width, int height,
                        const Vec3& pan = Vec3{0.0, 0.0, 0.0});

// The ray through continuous pixel coordinates (px, py); unit direction.
Ray camera_ray(const Camera& cam, double px, double py);
inline Ray pixel_ray(const Camera& cam, int i, int j) { return camera_ray(cam, i + 0.5, j + 0.5); }

// Inverse of camera_ray: the pixel coordinates whose ray passes through `world`, and the ray
// parameter t at which it does (origin + t dir = world). in_front says whether the point is
// drawable: t >= 0 for orthographic, strictly in front of the eye for perspective (behind it
// px, py are meaningless).
struct Projection {
  double px = 0.0, py = 0.0;
  double t = 0.0;
  bool in_front = false;
};
Projection project(const Camera& cam, const Vec3& world);

}  // namespace helio
