#ifndef HELIO_KERNELS_LUT_PARAMS_H
#define HELIO_KERNELS_LUT_PARAMS_H
// How a value becomes a LUT position (lut.cl; the host fills it from a ValueNormalization).
#include "abi_types.h"

HELIO_ABI_BEGIN

typedef struct {
  helio_f32 offset;  // f(min), f = identity or log10
  helio_f32 scale;   // 1 / (f(max) - f(min)); 0 for an empty range
  helio_i32 log_scale; // non-zero: f = log10, values <= 0 count as below min
  helio_i32 n_lut;     // entries in the LUT, >= 2
} Normalization;

HELIO_ABI_END

#endif
