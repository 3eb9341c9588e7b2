// Transfer-function lookup shared by every kernel; the same definition as
// sim_side/render/transfer_function.hpp (normalize, then linear interpolation between LUT entries).

#include "floor.cl"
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
  int i = min((int)helio_floor(x), n - 2);
  i = max(i, 0);
  float f = x - (float)i;
  float4 a = lut[i], b = lut[i + 1];
  return a + (b - a) * f;
}

// helio_lookup's entry for t: the offset of entry i in the LUT read as floats (4 * i) and
// the weight of entry i + 1.
__attribute__((always_inline)) inline int helio_lut_entry(int n, float t, float* f) {
  float x = t * (float)(n - 1);
  int i = min((int)helio_floor(x), n - 2);
  i = max(i, 0);
  *f = x - (float)i;
  return 4 * i;
}

// One channel between entries i (lo) and i + 1 (hi); for loops that read the entries in a
// loop of their own (march_span.cl, slice2d.cl).
__attribute__((always_inline)) inline float helio_lut_mix(float lo, float hi, float f) { return lo + (hi - lo) * f; }

// The same lookup channel by channel from the LUT read as floats (4 per entry): scalar
// arithmetic a loop over samples can vectorize, with the same bits as helio_lookup.
__attribute__((always_inline)) inline void helio_lookup_rgba(__global const float* lut, int n, float t, float* r, float* g, float* b, float* a) {
  float f;
  __global const float* e = lut + helio_lut_entry(n, t, &f);
  *r = helio_lut_mix(e[0], e[4], f);
  *g = helio_lut_mix(e[1], e[5], f);
  *b = helio_lut_mix(e[2], e[6], f);
  *a = helio_lut_mix(e[3], e[7], f);
}
