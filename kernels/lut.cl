// Transfer-function lookup shared by every kernel; the same definition as
// sim_side/transfer_function.hpp (normalize, then linear interpolation between LUT entries).

typedef struct {
  float offset;  // f(min), f = identity or log10
  float scale;   // 1 / (f(max) - f(min)); 0 for an empty range
  int log_scale; // non-zero: f = log10, values <= 0 count as below min
  int n_lut;     // entries in the LUT, >= 2
} Normalization;

// t in [0, 1]; NaN, -inf and (log) v <= 0 give 0, +inf gives 1.
inline float helio_normalize(Normalization n, float v) {
  float f = v;
  if (n.log_scale) f = v > 0.0f ? log10(v) : -INFINITY;
  float t = (f - n.offset) * n.scale;
  if (isnan(t)) return 0.0f;  // also catches inf * 0 on an empty range
  return clamp(t, 0.0f, 1.0f);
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
