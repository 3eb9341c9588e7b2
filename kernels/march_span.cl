// The point-sampled march of a stretch of a ray, in chunks that the compiler vectorizes
// (shared by the volume and dome marches). Include after `#pragma OPENCL FP_CONTRACT OFF`,
// lut.cl, trilinear.cl and shade.cl.

#include "sample_chunk.cl"

// The shaded build (raymarch.cl, -DHELIO_SHADE=1) lights each visible sample; other builds
// carry none of it.
#ifndef HELIO_SHADE
#define HELIO_SHADE 0
#endif

// The values of samples k0 .. k0 + m - 1 of the ray (trilinear_at in loops of their own:
// trilinear_chunk) into v, and their LUT entries and weights (helio_lookup's) into le and lw.
// `norm.log_scale` picks a loop of its own (log10 is a call that would keep the others scalar).
__attribute__((always_inline)) inline void march_entries(__global const float* field, int3 blo, int3 bn,
                                                         const float oc[3], const float dc[3], float ds,
                                                         Normalization norm, int k0, int m, float* v, int* le,
                                                         float* lw) {
  float t[HELIO_MARCH_CHUNK];
  for (int j = 0; j < m; ++j) t[j] = (float)(k0 + j) * ds;
  trilinear_chunk(field, blo, bn, oc, dc, t, m, v);
  if (norm.log_scale)
    for (int j = 0; j < m; ++j) le[j] = helio_lut_entry(norm.n_lut, helio_normalize(norm, v[j]), &lw[j]);
  else
    for (int j = 0; j < m; ++j) le[j] = helio_lut_entry(norm.n_lut, helio_normalize_f(norm, v[j]), &lw[j]);
}

// One sample's colour (premultiplied RGBA) from its LUT entry e and weight w: straight from
// the LUT, zero for a non-finite value v. The two entries are eight consecutive floats, read as
// one vector load and mixed on four lanes, one sample after another: spread across samples on
// vector lanes, the loop read them with eight gathers, which on AMD EPYC cost more than the
// whole trilinear step (the march 1.2-1.3x faster without them, docs/PERFORMANCE.md). The
// LUT (4 KiB at 256 entries) stays in L1.
__attribute__((always_inline)) inline float4 march_colour(__global const float* lutf, int e, float w, float v) {
  float8 q = vload8(0, lutf + e);
  float4 c = q.lo + (q.hi - q.lo) * w;
  return isfinite(v) ? c : (float4)(0.0f);
}

// Samples k0 .. k0 + m - 1 of the ray into s, for the shaded build to light.
__attribute__((always_inline)) inline void march_chunk(__global const float* field, int3 blo, int3 bn,
                                                       const float oc[3], const float dc[3], float ds,
                                                       __global const float* lutf, Normalization norm, int k0, int m,
                                                       float4* s) {
  float v[HELIO_MARCH_CHUNK], lw[HELIO_MARCH_CHUNK];
  int le[HELIO_MARCH_CHUNK];
  march_entries(field, blo, bn, oc, dc, ds, norm, k0, m, v, le, lw);
#pragma clang loop vectorize(disable)
  for (int j = 0; j < m; ++j) s[j] = march_colour(lutf, le[j], lw[j], v[j]);
}

// The shaded build's lit colours of a chunk's samples k0 .. k0 + m - 1 (s's rgb in place):
// each sample moved inside its block (helio_inside), the central differences half a cell
// either side on each axis, then the light, every step a loop of its own over the chunk.
__attribute__((always_inline)) inline void shade_chunk(__global const float* field, int3 blo, int3 bn,
                                                       const float oc[3], const float dc[3], float ds, int k0, int m,
                                                       const float inv_h[3], float4 light, float4* s) {
  float x[HELIO_MARCH_CHUNK], y[HELIO_MARCH_CHUNK], z[HELIO_MARCH_CHUNK];
  for (int j = 0; j < m; ++j) {
    float t = (float)(k0 + j) * ds;
    x[j] = helio_inside(oc[0] + t * dc[0], blo.x, bn.x);
    y[j] = helio_inside(oc[1] + t * dc[1], blo.y, bn.y);
    z[j] = helio_inside(oc[2] + t * dc[2], blo.z, bn.z);
  }
  float g[3][HELIO_MARCH_CHUNK];
  const float* at[3] = {x, y, z};
  for (int a = 0; a < 3; ++a) {
    float hi[HELIO_MARCH_CHUNK], lo[HELIO_MARCH_CHUNK], moved[HELIO_MARCH_CHUNK];
    const float* p[3] = {x, y, z};
    p[a] = moved;  // the points half a cell up, then down, along axis a
    for (int j = 0; j < m; ++j) moved[j] = at[a][j] + 0.5f;
    trilinear_points(field, blo, bn, p[0], p[1], p[2], m, hi);
    for (int j = 0; j < m; ++j) moved[j] = at[a][j] - 0.5f;
    trilinear_points(field, blo, bn, p[0], p[1], p[2], m, lo);
    for (int j = 0; j < m; ++j) g[a][j] = hi[j] - lo[j];
  }
  // The light: rgb' = min(1, rgb (ambient + diffuse c) + specular c^shininess).
  float c[HELIO_MARCH_CHUNK], h[HELIO_MARCH_CHUNK];
  for (int j = 0; j < m; ++j) c[j] = helio_facing(g[0][j], g[1][j], g[2][j], dc, inv_h);
  int n = (int)light.w;
  if ((float)n == light.w) {  // a whole shininess (the default 10): by squaring
    for (int j = 0; j < m; ++j) h[j] = helio_powi(c[j], n);
  } else {
    // exp2(shininess log2 c): PoCL's pow takes an extended-precision path (62% of a shaded
    // frame); shininess >= 1 and c in [0, 1], so c = 0 gives exp2(-inf) = 0.
    for (int j = 0; j < m; ++j) h[j] = exp2(light.w * log2(c[j]));
  }
  for (int j = 0; j < m; ++j) {
    float k = light.x + light.y * c[j];
    float spec = light.z * h[j];
    s[j].xyz = fmin(1.0f, s[j].xyz * k + spec);
  }
}

// Composites the lattice samples k_from .. k_to - 1 of the ray onto (C, T), front to back:
// premultiplied colour and the transmittance T = 1 - alpha, which the whole ray carries, so
// that each sample adds one multiply to the loop's chain (T *= 1 - a) rather than a subtract,
// a multiply and an add (A += (1 - A) a; docs/PERFORMANCE.md). Returns 0 once the ray has
// ended early (alpha reached early_term, T fell to 1 - early_term, on a visible sample).
// In chunks: first the chunk's values and LUT entries, independent of each other (a loop the
// compiler vectorizes, in scalar arithmetic), then the compositing in ray order, which reads
// each sample's colour itself (unshaded builds: off the chain, in its shadow). A non-finite
// sample gets zero colour and alpha, which composites to exactly nothing, as skipping it
// would; samples past an early end are computed and dropped.
// Shaded builds light each visible sample (shade.cl) as it is composited; `inv_h` and `light`
// (ambient, diffuse, specular, shininess) are unused otherwise.
__attribute__((always_inline)) inline int march_span(__global const float* field, int3 blo, int3 bn,
                                                     const float oc[3], const float dc[3], float ds,
                                                     __global const float4* lut, Normalization norm,
                                                     float early_term, int k_from, int k_to, float3* C_io,
                                                     float* T_io, const float inv_h[3], float4 light) {
  __global const float* lutf = (__global const float*)lut;
  float3 C = *C_io;
  float T = *T_io;
  const float t_end = 1.0f - early_term;
  int alive = 1;
  for (int k0 = k_from; alive && k0 < k_to; k0 += HELIO_MARCH_CHUNK) {
    int m = min(HELIO_MARCH_CHUNK, k_to - k0);
#if HELIO_SHADE
    // The shaded build lights every sample of the chunk, in loops that vectorize; only the
    // visible ones count.
    float4 s[HELIO_MARCH_CHUNK];
    march_chunk(field, blo, bn, oc, dc, ds, lutf, norm, k0, m, s);
    shade_chunk(field, blo, bn, oc, dc, ds, k0, m, inv_h, light, s);
#else
    float v[HELIO_MARCH_CHUNK], lw[HELIO_MARCH_CHUNK];
    int le[HELIO_MARCH_CHUNK];
    march_entries(field, blo, bn, oc, dc, ds, norm, k0, m, v, le, lw);
#endif
#pragma clang loop vectorize(disable)
    for (int j = 0; j < m; ++j) {
#if HELIO_SHADE
      float4 sj = s[j];
#else
      // The colour read in the compositing loop: its loads and mix are off the loop's chain
      // of dependent multiplies and adds, so they run in its shadow.
      float4 sj = march_colour(lutf, le[j], lw[j], v[j]);
#endif
      float w = T * sj.w;
      C += w * sj.xyz;
      T *= 1.0f - sj.w;
      // Only a visible sample can end the ray: with early_term_alpha = 0 a transparent one
      // must not, or skipping it would change the result. T first: it stays above t_end
      // until the end, a branch the CPU predicts, where w > 0 alternates with the field.
      if (T <= t_end && w > 0.0f) {
        alive = 0;
        break;
      }
    }
  }
  *C_io = C;
  *T_io = T;
  return alive;
}
