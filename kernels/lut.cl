// Transfer-function lookup shared by every kernel; the same definition as
// sim_side/render/transfer_function.hpp (normalize, then linear interpolation between LUT entries).

#include "lut_params.h"

// The linear part: t in [0, 1] from f = v or log10 v; NaN gives 0.
__attribute__((always_inline)) inline float helio_normalize_f(Normalization n, float f) {
  float t = (f - n.offset) * n.scale;
  if (isnan(t)) return 0.0f;  // also catches inf * 0 on an empty range
  return clamp(t, 0.0f, 1.0f);
}

// t in [0, 1]; NaN, -inf and (log) v <= 0 give 0, +inf gives 1.
inline float helio_normalize(Normalization n, float v) {
  float f = v;
  if (n.log_scale) f = v > 0.0f ? log10(v) : -INFINITY;
  return helio_normalize_f(n, f);
}

// Straight RGBA at t from a LUT of n entries, linear between entries.
inline float4 helio_lookup(__global const float4* lut, int n, float t) {
  float x = t * (float)(n - 1);
  int i = min((int)floor(x), n - 2);
  i = max(i, 0);
  float f = x - (float)i;
  float4 a = lut[i], b = lut[i + 1];
  return a + (b - a) * f;
}

// The same lookup channel by channel from the LUT read as floats (4 per entry): scalar
// arithmetic a loop over samples can vectorize, with the same bits as helio_lookup.
__attribute__((always_inline)) inline void helio_lookup_rgba(__global const float* lut, int n, float t, float* r, float* g, float* b, float* a) {
  float x = t * (float)(n - 1);
  int i = min((int)floor(x), n - 2);
  i = max(i, 0);
  float f = x - (float)i;
  __global const float* e = lut + 4 * i;
  *r = e[0] + (e[4] - e[0]) * f;
  *g = e[1] + (e[5] - e[1]) * f;
  *b = e[2] + (e[6] - e[2]) * f;
  *a = e[3] + (e[7] - e[3]) * f;
}
