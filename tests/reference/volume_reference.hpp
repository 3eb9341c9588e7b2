#pragma once
// Single-domain truth for the volume renderer: plain C++ in double precision over the GLOBAL
// field array. It shares no code with kernels/raymarch.cl or sim_side/render/volume_renderer.cpp; it
// computes its own rays from the camera parameters, its own slab test on the region box, its
// own trilinear interpolation, the exact transfer function per sample (colormap evaluate,
// ramp_alpha and the pow of corrected_alpha, no LUT), and its own ray-to-edge distances for
// the spine. The rules it implements are the renderer's contract (volume_renderer.hpp):
// lattice t_k = k ds on [t_enter, t_exit) with t >= 0, ds = step_size or region diagonal /
// samples, opacity relative to ds0 = domain diagonal / 400, front-to-back "over", early
// termination once alpha >= early_term_alpha (checked after visible samples only), non-finite corners make a sample transparent,
// the nearest spine hit ends the ray with the opaque spine colour.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sim_side/geometry/box.hpp"
#include "sim_side/render/colormap.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/vec3.hpp"

namespace helio::reference {

struct VolumeRefCamera {
  bool perspective = false;
  Vec3 eye{0, 0, 0};
  Vec3 forward{0, 0, -1}, right{1, 0, 0}, up{0, 1, 0};  // orthonormal, right-handed
  double ortho_height = 1.0;  // orthographic: vertical extent of the image in world units
  double fov_deg = 35.0;      // perspective: vertical field of view
  int width = 1, height = 1;
};

struct VolumeRefScene {
  std::span<const float> values;           // the global field, cell-centred, x1 fastest
  std::array<std::int64_t, 3> cells{1, 1, 1};
  Box domain;                              // world box of the grid
  Box region;                              // render region (inside the domain)
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 0.99;
  const Colormap* colormap = nullptr;
  std::vector<AlphaPoint> ramp;
  double min = 0.0, max = 1.0;
  bool log = false;
  bool spine = false;
  double spine_width = 2.0;
  std::array<double, 3> background{0, 0, 0};
};

// Per-pixel flags for ties a float renderer may legitimately break the other way.
enum AmbiguityFlag : std::uint8_t {
  kSpineEdge = 1,      // ray within 1e-3 of the tube radius of an edge
  kClipBoundary = 2,   // a lattice sample within rounding of the region's entry or exit
  kSpineDepth = 4,     // a lattice sample within rounding of the spine hit depth
  kEarlyTermTie = 8,   // accumulated alpha within rounding of early_term_alpha at the stop
};

struct VolumeRefImage {
  int width = 0, height = 0;
  std::vector<double> rgba;           // premultiplied, before the background; 4 per pixel
  std::vector<std::uint8_t> rgb8;     // over the background, rounded to 8 bits; 3 per pixel
  std::vector<std::uint8_t> ambiguous;  // AmbiguityFlag bits per pixel
  std::int64_t samples_taken = 0;     // lattice samples composited (transparent ones included)
};

VolumeRefImage render_volume_reference(const VolumeRefCamera& camera, const VolumeRefScene& scene);

}  // namespace helio::reference
