#pragma once
// Single-domain truth for the dome: plain C++ in double precision over the GLOBAL field
// array, sharing no code with kernels/dome.cl, sim_side/geometry/dome_camera.cpp or
// sim_side/render/dome_renderer.cpp. From the camera's frame it computes its own fisheye rays
// (azimuthal equidistant: zenith angle = disk radius * fov / 2, azimuth = the angle of the disk
// point), its own slab test on the region, its own trilinear interpolation (indices clamped at
// the global boundary, as the halo fill does), and the exact transfer function per sample
// (colormap evaluate, ramp_alpha, the pow of corrected_alpha; no LUT). Rules: lattice
// t_k = k ds with t_k in [t_enter, t_exit) of the region and, with a clip radius R > 0,
// k < samples when ds = R / samples, else k * ds < R (so a ray never samples at or beyond R);
// ds = step_size, else R / samples, else region diagonal / samples; opacity relative
// to ds0 = domain diagonal / 400; front-to-back "over", stopping once alpha >= early_term_alpha;
// non-finite corners make a sample transparent; pixels outside the disk are background.
// With `preintegrate`, segments over [t_enter, min(t_exit, R)) instead (march_reference.hpp).
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "sim_side/geometry/vec3.hpp"
#include "tests/reference/march_reference.hpp"

namespace helio::reference {

struct DomeRefCamera {
  Vec3 eye{0, 0, 0};
  Vec3 zenith{0, 0, 1}, right{-1, 0, 0}, up{0, 1, 0};  // orthonormal, right = zenith x up
  double fov_deg = 180.0;
  double clip_radius = 0.0;  // 0 = no clip
  int size = 1;              // square image
};

struct DomeRefScene : MarchRefScene {
  // When set, sampled instead of the grid (world point -> value): the continuous field.
  std::function<double(const Vec3&)> analytic;
};

// Pixels a float renderer may legitimately resolve the other way.
enum DomeAmbiguity : std::uint8_t {
  kDomeBoundary = 1,   // a lattice point within rounding of the region's entry or exit
  kDomeRim = 2,        // the pixel centre within rounding of the disk's rim
  kDomeEarlyTerm = 4,  // alpha within rounding of early_term_alpha where the march stops
};

// rgba, rgb8 and ambiguous (DomeAmbiguity bits) from MarchRefPixels.
struct DomeRefImage : MarchRefPixels {
  int size = 0;
  std::vector<std::uint8_t> in_disk;    // 1 where the pixel centre lies in the disk
};

DomeRefImage render_dome_reference(const DomeRefCamera& camera, const DomeRefScene& scene);

// The fisheye direction through pixel (i, j)'s centre; empty outside the disk. *rim: the
// centre lies within rounding of the rim.
std::optional<Vec3> dome_ref_direction(const DomeRefCamera& camera, int i, int j, bool* rim = nullptr);

// The lattice a dome ray takes: step ds and the clip index (k < k_clip; no limit without a
// clip radius).
struct DomeRefLattice {
  double ds = 0.0;
  std::int64_t k_clip = 0;
};
DomeRefLattice dome_ref_lattice(const DomeRefCamera& camera, const MarchRefScene& scene);

}  // namespace helio::reference
