// The pre-integrated march of a block's stretch of a ray, segment by segment (shared by the
// volume and dome marches; sim_side/render/preintegration.hpp is the rule). Include after
// lut.cl, preintegrate.cl and trilinear.cl.

#include "sample_chunk.cl"

// The LUT position of the field at ray parameter t, or -1 where the value is not finite.
__attribute__((always_inline)) inline float march_position(__global const float* field, int3 blo, int3 bn,
                                                           const float oc[3], const float dc[3], Normalization norm,
                                                           int log_scale, float t) {
  float v = trilinear_at(field, blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, oc[0] + t * dc[0], oc[1] + t * dc[1],
                         oc[2] + t * dc[2]);
  float x = log_scale ? helio_normalize(norm, v) : helio_normalize_f(norm, v);
  return isfinite(v) ? x : -1.0f;
}

// Pre-integrated: composites the segments b = b_from .. b_to of the block's stretch
// [t_lo, t_hi), segment b running from max(t_(b-1), t_lo) to min(t_b, t_hi), so the lattice
// samples split the stretch and its two ends are cut at the block's faces (a neighbour
// integrates the rest; the face value is the same float in both). A segment is a function of
// b alone, whichever span asks for it, so skipping changes no bit; *b_next keeps a segment
// asked for by two neighbouring spans from being composited twice. A segment with a
// non-finite end composites nothing. Returns 0 once the ray has ended early. The values are
// computed in chunks, as march_span does, then the segments composited in ray order.
__attribute__((always_inline)) inline int march_segments(__global const float* field, int3 blo, int3 bn,
                                                         const float oc[3], const float dc[3], float ds, float t_lo,
                                                         float t_hi, __global const float4* table,
                                                         __global const float4* ref_lut,
                                                         __global const float* interval_log, Normalization norm,
                                                         float inv_ds0, float early_term, int b_from, int b_to,
                                                         int* b_next, float3* C_io, float* T_io) {
  b_from = max(b_from, *b_next);
  if (b_from > b_to) return 1;
  *b_next = b_to + 1;
  int n = norm.n_lut;
  float3 C = *C_io;
  float T = *T_io;  // the transmittance, as march_span carries it
  const float t_end = 1.0f - early_term;
  float t_front = (float)(b_from - 1) * ds;
  int front_cut = !(t_front >= t_lo);
  t_front = front_cut ? t_lo : t_front;
  float x_front = march_position(field, blo, bn, oc, dc, norm, norm.log_scale, t_front);
  int alive = 1;
  __global const float* tf = (__global const float*)table;
  float inv_r_step = 1.0f / (ds * inv_ds0);  // 1 / (the table's step in units of ds0)
  for (int c0 = b_from; alive && c0 <= b_to; c0 += HELIO_MARCH_CHUNK) {
    int m = min(HELIO_MARCH_CHUNK, b_to - c0 + 1);
    // march_position at each segment's back, the field read by trilinear_chunk.
    float xs[HELIO_MARCH_CHUNK + 1];  // xs[j], xs[j + 1]: the ends of segment c0 + j
    float ts[HELIO_MARCH_CHUNK], v[HELIO_MARCH_CHUNK];
    xs[0] = x_front;
    for (int j = 0; j < m; ++j) ts[j] = fmin((float)(c0 + j) * ds, t_hi);
    trilinear_chunk(field, blo, bn, oc, dc, ts, m, v);
    if (norm.log_scale)
      for (int j = 0; j < m; ++j) xs[j + 1] = isfinite(v[j]) ? helio_normalize(norm, v[j]) : -1.0f;
    else
      for (int j = 0; j < m; ++j) xs[j + 1] = isfinite(v[j]) ? helio_normalize_f(norm, v[j]) : -1.0f;
    // Each segment's cell in the table, independent of each other (a loop that vectorizes);
    // the compositing loop reads the cell's two rows of eight floats, each one vector load,
    // and mixes them on four lanes, off its chain of dependent multiplies (as march_span
    // reads the LUT). A non-finite end gives 0; a cut segment is redone there.
    float fx[HELIO_MARCH_CHUNK], fy[HELIO_MARCH_CHUNK];
    int at[HELIO_MARCH_CHUNK];
    for (int j = 0; j < m; ++j) at[j] = pi_table_entry(n, xs[j], xs[j + 1], &fx[j], &fy[j]);
#pragma clang loop vectorize(disable)
    for (int j = 0; j < m; ++j) {
      float4 s = pi_table_mix(vload8(0, tf + at[j]), vload8(0, tf + at[j] + 4 * n), fx[j], fy[j]);
      if (!(xs[j] >= 0.0f && xs[j + 1] >= 0.0f)) s = (float4)(0.0f);
      // Only the call's first segment can start at the face, only the block's last end at it.
      int b = c0 + j;
      float t_back = (float)b * ds;
      int back_cut = !(t_back < t_hi);
      if (((front_cut && b == b_from) || back_cut) && s.w > 0.0f) {
        float r = (fmin(t_back, t_hi) - (b == b_from ? t_front : (float)(b - 1) * ds)) * inv_ds0;
        if (s.w <= HELIO_PI_THIN) {
          // Optically thin: the full step's table entry at the cut's share of its depth
          // (exact in alpha, to second order in colour).
          float a = -expm1(r * inv_r_step * log1p(-s.w));
          float k = a / s.w;
          s = (float4)(s.x * k, s.y * k, s.z * k, a);
        } else {
          s = pi_cut_segment(ref_lut, interval_log, n, xs[j], xs[j + 1], r);
        }
      }
      float w = T * s.w;
      C += T * s.xyz;
      T *= 1.0f - s.w;
      if (T <= t_end && w > 0.0f) {
        alive = 0;
        break;
      }
    }
    x_front = xs[m];
  }
  *C_io = C;
  *T_io = T;
  return alive;
}

