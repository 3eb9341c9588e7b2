#ifndef HELIO_KERNELS_MARCH_PARAMS_H
#define HELIO_KERNELS_MARCH_PARAMS_H
// The frame and block parameters of the volume ray-march (raymarch.cl; host: sim_side/render/volume_renderer.cpp).
#include "abi_types.h"

HELIO_ABI_BEGIN

// A brick's byte in the flags the march reads (bricks.cl writes the kind; the host adds the
// reach, brick_classification.hpp): in the plane of the ray's octant, every brick of the cube
// of reach + 1 bricks a side that starts at this one and extends the ray's way is of its kind,
// so the march may cross that cube in one step.
#define HELIO_BRICK_TRANSPARENT 0x80
#define HELIO_BRICK_RADIUS 0x7f
#define HELIO_BRICK_OCTANTS 8
// Pixels per side of a depth tile, and the most stretches of depth it keeps
// (sim_side/render/depth_tiles.hpp).
#define HELIO_DEPTH_TILE 8
#define HELIO_DEPTH_SPANS 4
// Cells of a row per work-item of the classification's first pass (bricks.cl, whose float16
// vectors are this wide).
#define HELIO_RANGE_VEC 16

typedef struct {
  helio_f32 eye[3], right[3], up[3], fwd[3];  // camera, local world frame
  helio_f32 inv_h[3];        // 1 / cell size per axis (world -> code)
  helio_f32 centre_code[3];  // code coordinate of the local-world origin
  helio_f32 region_lo[3], region_hi[3];  // region in code coordinates, clipped to the grid
  helio_f32 march_lo[3], march_hi[3];    // block box ∩ region, code coordinates
  helio_f32 edge_lo[3], edge_hi[3];      // region in the local world frame (spine edges)
  helio_f32 ortho_height, tan_half_fov, aspect;
  helio_f32 ds;           // lattice step, world units
  helio_f32 early_term;   // stop once the block's own alpha reaches this
  helio_f32 spine_radius; // ortho: world radius; perspective: world radius per unit of t
  helio_f32 spine_rgb[3]; // opaque spine colour
  helio_i32 width, height;  // image
  helio_i32 fx0, fy0, fw, fh;  // footprint: first pixel and size
  helio_i32 block_lo[3], block_n[3];  // the block's active cells (global index, count)
  helio_i32 brick_n[3];     // bricks per axis
  helio_i32 brick_shift;    // cells per brick edge = 1 << brick_shift
  helio_i32 perspective, spine_on, skip_empty;
  // Field-line tubes (tubes.cl): radius = max(tube_min, tube_radius + tube_per_t t), world;
  // a pixel's width there is tube_px0 + tube_px_per_t t (the anti-aliased silhouette).
  helio_i32 tubes_on, volume_on, tube_mono;
  helio_f32 tube_radius, tube_per_t, tube_min;
  helio_f32 tube_px0, tube_px_per_t;
  helio_f32 tube_rgb[3];  // tube_mono: the colour of every tube
  // Pre-integrated builds (preintegrate.cl): 1 / ds0 (world units) turns a cut segment's
  // length into its opacity exponent.
  helio_f32 inv_ds0;
  // Bricks per plane of reaches (one plane per octant of directions, plane o at o *
  // brick_plane); 0 when the flags hold the kind alone (tubes, no volume): no jumps then.
  helio_i32 brick_plane;
  // Depth tiles across the footprint (depth_tiles.hpp); 0: none, every ray walks its whole
  // block interval. With them, the box of the block's visible bricks (code coordinates,
  // grown by a cell), which clips each ray's stretches.
  helio_i32 depth_tiles_x;
  helio_f32 visible_lo[3], visible_hi[3];
  // Shaded builds (-DHELIO_SHADE=1, shade.cl): headlight Blinn-Phong terms.
  helio_f32 ambient, diffuse, specular, shininess;
} MarchParams;

HELIO_ABI_END

#endif
