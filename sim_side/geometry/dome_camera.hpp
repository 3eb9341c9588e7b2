#pragma once
// The 3D fulldome camera: an azimuthal-equidistant fisheye (a planetarium dome master) seen
// from an eye that may sit inside the box.
//
// Frame: zenith = unit(look_at - eye); up = the up hint with its zenith component removed,
// normalized; right = zenith x up. This is the perspective camera's frame (camera.hpp) with
// forward = zenith, so the middle of the disk looks like a narrow perspective view up the
// zenith, screen-up at the top.
//
// Pixel (px, py) in continuous pixel coordinates of the square width x height image (pixel
// (i, j) has its centre at (i + 1/2, j + 1/2), y down) has disk coordinates
//   u = 2 px / width - 1,  v = 1 - 2 py / height,  q = sqrt(u^2 + v^2);
// q > 1 lies outside the disk (background). Inside, the zenith angle grows linearly with q up
// to half the field of view at the rim, and the azimuth is the angle of (u, v):
//   theta = q * dome_fov / 2,  direction = cos(theta) zenith + sin(theta) (u right + v up) / q
// (the zenith itself at q = 0). dome_fov = 360 puts the nadir on the rim.
//
// Rays start at the eye and end at clip_radius from it (0: no clip, they run to the region's
// far side). Defaults: eye = the domain centre, look_at = eye + (0, 0, 1) (zenith +z),
// up = +y (+z when the zenith lies along y), clip_radius = half the domain's shortest side.
// A moving view shifts the eye (and look_at) by the pan offset.
#include <optional>

#include "sim_side/geometry/box.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/ray_box.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio {

struct DomeCamera {
  Vec3 eye{0.0, 0.0, 0.0};
  Vec3 zenith{0.0, 0.0, 1.0}, right{-1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};
  double fov_deg = 180.0;
  double half_fov = 0.0;     // radians: the zenith angle at the rim
  double clip_radius = 0.0;  // world units; 0 = no clip
  int width = 1, height = 1;
};

struct DomeCameraBuild {
  DomeCamera camera;
  std::optional<Diagnostic> error;  // names the render.camera.* (or frame size) key
};

// Resolves [render.camera] with mode = "dome" against the global domain; `pan` is the
// moving-view offset. Errors: another mode (render.camera.mode); a frame that is not square or
// has no pixels (render.camera.mode, naming width and height); dome_fov outside (0, 360]
// (render.camera.dome_fov); dome_radius < 0 or not finite (render.camera.dome_radius);
// eye == look_at (render.camera.look_at); an up given parallel to the zenith
// (render.camera.up); non-finite vectors (their key).
DomeCameraBuild make_dome_camera(const CameraConfig& config, const Box& domain, int width, int height,
                                 const Vec3& pan = Vec3{0.0, 0.0, 0.0});

// The view direction through continuous pixel coordinates (px, py); empty outside the disk.
std::optional<Vec3> dome_direction(const DomeCamera& cam, double px, double py);

// The ray of pixel (i, j) (its centre); empty outside the disk.
std::optional<Ray> dome_pixel_ray(const DomeCamera& cam, int i, int j);

// Inverse of dome_direction: the continuous pixel coordinates at which `world` is seen (they
// may lie outside the disk when the point is beyond the field of view). Empty for the eye
// itself and for points straight below it (the nadir has no azimuth).
struct DomePoint {
  double px = 0.0, py = 0.0;
  double zenith_angle = 0.0;  // radians
  double distance = 0.0;      // from the eye
};
std::optional<DomePoint> dome_project(const DomeCamera& cam, const Vec3& world);

}  // namespace helio
