#pragma once
// The scene every peer renders: an analytic field sampled at the cell centres of an n^3 grid
// over [-1, 1]^3, an axis-aligned orthographic camera looking down -z with +y up (so each
// tool's camera can be set to the same rays exactly), viridis with a linear opacity ramp and a
// dark, non-black background (so a tool that drops the background shows it).
//
// scene.json (written by write_scene_json) states everything a peer needs in plain numbers:
// the grid, the camera, the colormap's own table, the ramp, the reference step ds0 its alphas
// are given for, the value range and the background.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim_side/color/colormap.hpp"
#include "sim_side/config/config.hpp"

namespace helio::bench {

enum class PeerFieldKind {
  blobs,     // three Gaussian blobs, a shell 3 cells thick and a ripple; transparent near the faces
  constant,  // 0.15 everywhere: the convention check (its image is known in closed form)
};

struct PeerScene {
  PeerFieldKind kind = PeerFieldKind::blobs;
  std::int64_t cells = 256;
  int image = 512;  // width = height
  std::array<double, 3> lo{-1, -1, -1}, hi{1, 1, 1};
  std::array<double, 3> eye{0, 0, 3}, look_at{0, 0, 0}, up{0, 1, 0};
  double ortho_height = 2.25;  // a margin of background around the box
  std::string colormap = "viridis";
  std::vector<AlphaPoint> ramp{{0.0, 0.0}, {0.1, 0.0}, {1.0, 0.08}};
  double min = 0.0, max = 1.0;
  std::array<double, 3> background{0.1, 0.1, 0.15};
  double constant_value = 0.15;

  double diagonal() const;
  double ds0() const;  // the step the ramp's alphas are given for (transfer_function.hpp)
};

// Cell-centred values, x fastest (cell (i, j, k) at lo + (i + 1/2, j + 1/2, k + 1/2) h).
std::vector<float> peer_field(const PeerScene& scene);

// False on a write error (reported on stderr). The constant field's scene also holds its
// closed-form pixel (constant_field_pixel).
bool write_scene_json(const PeerScene& scene, const Colormap& map, const std::string& path);

// The constant field's pixel inside the box, over the background, in [0, 1]: colour c with
// the continuous opacity of the ramp's alpha a per ds0 over the box depth L,
// c (1 - T) + T bg with T = (1 - a)^(L / ds0).
std::array<double, 3> constant_field_pixel(const PeerScene& scene, const Colormap& map);

}  // namespace helio::bench
