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
// With `preintegrate` it composites segments instead of samples: the lattice points split
// [t_enter, t_exit) into segments along which the value runs linearly between its two ends,
// each integrated in double from the exact transfer function (extinction ln(1 - alpha) per
// ds0, a midpoint rule fine enough to be converged), a segment with a non-finite end giving
// nothing; the same contract as sim_side/render/preintegration.hpp, with no table and no LUT.
#include <array>
#include <cstdint>
#include <vector>

#include "sim_side/geometry/vec3.hpp"
#include "tests/reference/march_reference.hpp"

namespace helio::reference {

struct VolumeRefCamera {
  bool perspective = false;
  Vec3 eye{0, 0, 0};
  Vec3 forward{0, 0, -1}, right{1, 0, 0}, up{0, 1, 0};  // orthonormal, right-handed
  double ortho_height = 1.0;  // orthographic: vertical extent of the image in world units
  double fov_deg = 35.0;      // perspective: vertical field of view
  int width = 1, height = 1;
};

// The ray through the centre of pixel (i, j); tan_half = tan(fov_deg / 2), which perspective uses.
RefRay camera_ray(const VolumeRefCamera& cam, double tan_half, int i, int j);

struct VolumeRefScene : MarchRefScene {
  bool spine = false;
  double spine_width = 2.0;
};

// Per-pixel flags for ties a float renderer may legitimately break the other way.
enum AmbiguityFlag : std::uint8_t {
  kSpineEdge = 1,      // ray within 1e-3 of the tube radius of an edge
  kClipBoundary = 2,   // a lattice sample within rounding of the region's entry or exit
  kSpineDepth = 4,     // a lattice sample within rounding of the spine hit depth
  kEarlyTermTie = 8,   // accumulated alpha within rounding of early_term_alpha at the stop
};

// rgba, rgb8 and ambiguous (AmbiguityFlag bits) from MarchRefPixels.
struct VolumeRefImage : MarchRefPixels {
  int width = 0, height = 0;
  std::int64_t samples_taken = 0;     // lattice samples composited (transparent ones included)
};

VolumeRefImage render_volume_reference(const VolumeRefCamera& camera, const VolumeRefScene& scene);

}  // namespace helio::reference
