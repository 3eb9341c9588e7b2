// The pre-integrated march's two segment rules (sim_side/render/preintegration.hpp is the
// definition and builds the table): a full step from the (front, back) table, bilinear
// between its nodes; a step cut by a block face or the region's end integrated here, by the
// table's own rule, at its length. Include after lut_params.h.

#include "floor.cl"

// A cut step whose full step's table alpha is at most this is scaled from the table entry:
// the colour's error is of second order in the alpha, well under an LSB; a thicker one is
// integrated piece by piece (pi_cut_segment).
#define HELIO_PI_THIN 0.05f

// The table's cell of a full step from LUT position xf to xb (in [0, 1]): the offset of node
// (i, k) in the table read as floats, and the weights of i + 1 and k + 1.
__attribute__((always_inline)) inline int pi_table_entry(int n, float xf, float xb, float* fx, float* fy) {
  float x = xf * (float)(n - 1), y = xb * (float)(n - 1);
  int i = max(min((int)helio_floor(x), n - 2), 0), k = max(min((int)helio_floor(y), n - 2), 0);
  *fx = x - (float)i;
  *fy = y - (float)k;
  return 4 * (i + n * k);
}

// Bilinear between the cell's nodes, on four lanes: lo holds nodes (i, k) and (i + 1, k),
// hi the same at k + 1, four floats each, as one vector load reads them (segments.cl).
__attribute__((always_inline)) inline float4 pi_table_mix(float8 lo, float8 hi, float fx, float fy) {
  float4 l = lo.lo + (lo.hi - lo.lo) * fx, h = hi.lo + (hi.hi - hi.lo) * fx;
  return l + (h - l) * fy;
}

// The mean of ln(1 - alpha) along a piece where alpha runs linearly from a0 to a1
// (preintegration_mean_log_transmittance on the host).
inline float pi_mean_log_transmittance(float a0, float a1) {
  float d = a1 - a0;
  if (fabs(d) < 1e-3f) {
    float m = 1.0f - 0.5f * (a0 + a1);
    return m > 0.0f ? log(m) - d * d / (24.0f * m * m) : -INFINITY;
  }
  float g0 = a0 < 1.0f ? (1.0f - a0) * log1p(-a0) : 0.0f;
  float g1 = a1 < 1.0f ? (1.0f - a1) * log1p(-a1) : 0.0f;
  return (g0 - g1) / d - 1.0f;
}

inline float4 pi_lut_at(__global const float4* lut, int n, float x) {
  int i = max(min((int)helio_floor(x), n - 2), 0);
  float4 e = lut[i] + (lut[i + 1] - lut[i]) * (x - (float)i);
  e.w = clamp(e.w, 0.0f, 1.0f);
  return e;
}

// The same for a segment of r = length / ds0, piece by piece between the LUT entries it
// crosses, from the LUT at the reference step (straight colour, alpha at ds0) and, for the
// pieces that are whole intervals, their mean ln(1 - alpha) (interval_log): one exp each.
inline float4 pi_cut_segment(__global const float4* ref_lut, __global const float* interval_log, int n, float xf,
                             float xb, float r) {
  if (!(r > 0.0f)) return (float4)(0.0f);
  float x0 = xf * (float)(n - 1), x1 = xb * (float)(n - 1);
  float span = fabs(x1 - x0);
  int up = x1 >= x0;
  float x = x0, transmit = 1.0f;
  float3 C = (float3)(0.0f);
  float4 e0 = pi_lut_at(ref_lut, n, x);
  for (;;) {
    float node = up ? helio_floor(x) + 1.0f : helio_ceil(x) - 1.0f;
    int last = up ? node >= x1 : node <= x1;
    float xe = last ? x1 : node;
    float4 e1 = pi_lut_at(ref_lut, n, xe);
    // Between two entries: the interval's own mean (x is an entry once past the first piece).
    int whole = !last && x == helio_floor(x);
    float l = whole ? interval_log[up ? (int)x : (int)x - 1] : pi_mean_log_transmittance(e0.w, e1.w);
    float rp = r * (span > 0.0f ? fabs(xe - x) / span : 1.0f);
    float a = isinf(l) ? 1.0f : -expm1(l * rp);
    C += (transmit * a) * (0.5f * (e0.xyz + e1.xyz));
    transmit *= 1.0f - a;
    if (last) break;
    x = xe;
    e0 = e1;
  }
  return (float4)(C, 1.0f - transmit);
}
