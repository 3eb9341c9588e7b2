#ifndef HELIO_KERNELS_DOME_PARAMS_H
#define HELIO_KERNELS_DOME_PARAMS_H
// The frame and block parameters of the dome march (dome.cl; host: sim_side/render/dome_renderer.cpp).
#include "abi_types.h"

HELIO_ABI_BEGIN

typedef struct {
  helio_f32 eye[3], zenith[3], right[3], up[3];  // camera, local world frame
  helio_f32 inv_h[3];        // 1 / cell size per axis (world -> code)
  helio_f32 centre_code[3];  // code coordinate of the local-world origin
  helio_f32 march_lo[3], march_hi[3];  // block box ∩ region, code coordinates
  helio_f32 half_fov;        // zenith angle at the rim, radians
  helio_f32 t_clip;          // rays end before this distance; INFINITY without a clip
  helio_f32 ds;              // lattice step, world units
  helio_f32 early_term;      // stop once the block's own alpha reaches this
  helio_i32 k_clip;            // rays take lattice indices below this (the host's exact decision)
  helio_i32 width, height;     // image (square)
  helio_i32 fx0, fy0, fw, fh;  // footprint: first pixel and size
  helio_i32 block_lo[3], block_n[3];  // the block's active cells (global index, count)
  helio_f32 inv_ds0;           // pre-integrated builds: 1 / ds0, world units
  // Field-line tubes (tubes.cl), as in the volume march: radius max(tube_min, tube_per_t t)
  // and a pixel's width tube_px_per_t t (the fisheye's radial pixel); buckets per brick of
  // 1 << brick_shift cells, brick_n per axis.
  helio_i32 tubes_on, volume_on, tube_mono;
  helio_f32 tube_per_t, tube_min, tube_px_per_t;
  helio_f32 tube_rgb[3];
  helio_i32 brick_shift, brick_n[3];
  // Empty-space skipping: the march reads the bricks' flags (brick_classification.hpp, bricks
  // of the tubes' size) and skips the transparent ones (with tubes, the runs between their
  // events that lie in them); with brick_plane > 0 the flags carry jump reaches, one plane of
  // brick_plane bytes per octant of ray directions (brick_octant_reach).
  helio_i32 skip_empty, brick_plane;
} DomeParams;

HELIO_ABI_END

#endif
