#ifndef HELIO_KERNELS_LINE_PARAMS_H
#define HELIO_KERNELS_LINE_PARAMS_H
// The field-line overlay of a 2D frame (fieldlines2d.cl; host: sim_side/render/slice_renderer.cpp).
#include "abi_types.h"

HELIO_ABI_BEGIN

typedef struct {
  helio_i32 mode;          // 0 contours, 1 segments
  helio_i32 mono;          // non-zero: every line in mono_rgb
  helio_i32 has_strength;  // the strength field is bound (colour by |field|)
  helio_f32 mono_r, mono_g, mono_b;
  helio_f32 half_width;  // pixels
  // contours: psi on coarse nodes (n0 x n1), node c at code c bin + min(bin, fine - c bin) / 2
  helio_i32 psi_n0, psi_n1, bin, fine0, fine1, levels;
  helio_f32 psi_min, psi_spacing;
  // segments: buckets of bucket_size pixels from (bucket_x0, bucket_y0), nx x ny of them
  helio_i32 bucket_x0, bucket_y0, bucket_nx, bucket_ny, bucket_size;
} LineParams;

HELIO_ABI_END

#endif
