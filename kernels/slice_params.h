#ifndef HELIO_KERNELS_SLICE_PARAMS_H
#define HELIO_KERNELS_SLICE_PARAMS_H
// The pixel -> code map of a 2D frame and a block's cells (slice_map.cl; host: sim_side/render/slice_renderer.cpp).
#include "abi_types.h"

HELIO_ABI_BEGIN

typedef struct {
  helio_i32 kind;        // 0 flat, 1 meridional, 2 flat dome, 3 meridional dome
  helio_i32 mirror;      // meridional: draw X < 0 as the theta-reflected copy
  helio_i32 projection;  // flat dome: 0 equidistant, 1 gnomonic, 2 stereographic, 3 orthographic
  helio_i32 map0, map1;  // axis maps: 0 uniform, 1 log radius, 2 quasi theta
  helio_i32 pole_lo, pole_hi;  // theta grid reaches 0 / pi: keep the code index inside there
  helio_i32 canvas_w, canvas_h;
  helio_f32 cells0, cells1;  // global cells per axis
  helio_f32 u_lo0, u_lo1;    // code = (u - u_lo) * u_scale, u = X, chi = ln(r - r0) or eta
  helio_f32 u_scale0, u_scale1;
  helio_f32 r0, h;
  // flat: code = mid + (centre offset) * step (y: mid1 - ...); meridional: world X, Z the same
  helio_f32 mid0, mid1, step0, step1;
  // domes: flat: code = centre + disk offset * scale; meridional: world = disk offset * scale
  helio_f32 dome_c0, dome_c1, dome_scale0, dome_scale1;
  helio_f32 dome_half_fov;  // radians
  helio_f32 dome_inv_p_rim; // 1 / P(half fov)
} SliceParams;

typedef struct {
  helio_i32 lo0, lo1;  // first active cell (global index)
  helio_i32 n0, n1;    // active cells
} SliceBlock;

HELIO_ABI_END

#endif
