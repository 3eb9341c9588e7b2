// 2D slice rasterizer: one opaque sample per pixel (see sim_side/geometry/slice_view.hpp for the
// pixel -> world -> code map this follows). One launch per local block over the block's
// footprint; a block paints only the pixels whose sample lies in its half-open code range,
// so the tiles of all blocks are disjoint and cover the domain exactly once. A painted pixel
// whose sample is NaN or infinite is left transparent and flagged in `non_finite` (a byte per
// footprint pixel, or a count per run for the kernels that write the wire's codes; summed on
// the host), so no work-item needs an atomic.
#include "lut.cl"
#include "slice_map.cl"
#include "wire_codes.cl"

// Pixel centre relative to the frame centre: exact in float, and exactly antisymmetric, so a
// mirrored frame samples X and -X alike and an odd frame's middle column sits on X = 0.
inline float helio_pixel_offset(int px, int canvas) { return ((float)px + 0.5f) - 0.5f * (float)canvas; }

// The colour of an owned sample, premultiplied, into out (4 floats); zero and a flag when the
// sample is not finite. `log_scale` 0 skips the log branch (its call keeps code off vector
// lanes); it is norm.log_scale or a constant 0 where the scale is known to be linear.
__attribute__((always_inline)) inline void helio_slice_paint(__global const float* lut, Normalization norm,
                                                             int log_scale, float v, int owned, __global float* out,
                                                             __global uchar* flag) {
  float r, g, b, a;
  helio_lookup_rgba(lut, norm.n_lut, log_scale ? helio_normalize(norm, v) : helio_normalize_f(norm, v), &r, &g, &b, &a);
  int ok = owned && isfinite(v);
  out[0] = ok ? r * a : 0.0f;
  out[1] = ok ? g * a : 0.0f;
  out[2] = ok ? b * a : 0.0f;
  out[3] = ok ? a : 0.0f;
  *flag = owned && !ok;
}

__kernel void slice2d(SliceParams p, SliceBlock b, int box_x0, int box_y0, int box_w, int box_h,
                      __global const float* field,  // (n0 + 2) x (n1 + 2), x1 fastest
                      __global const float4* lut, Normalization norm,
                      __global float4* out,         // box_w x box_h
                      __global uchar* non_finite) { // box_w x box_h
  int lx = get_global_id(0), ly = get_global_id(1);
  if (lx >= box_w || ly >= box_h) return;
  float2 c = helio_slice_code(p, helio_pixel_offset(box_x0 + lx, p.canvas_w), helio_pixel_offset(box_y0 + ly, p.canvas_h));
  int owned = helio_block_owns(p, b, c);
  float v = owned ? helio_slice_bilinear(field, b, c) : 0.0f;
  int i = ly * box_w + lx;
  helio_slice_paint((__global const float*)lut, norm, norm.log_scale, v, owned, (__global float*)(out + i),
                    non_finite + i);
}

// Pixels per work-item of slice2d_flat: a run along the row.
#define HELIO_SLICE_RUN 16

// The colours of one run of the flat map on a linear scale (kind 0, slice_view.hpp): the code
// point is helio_slice_code's flat expression, the value helio_slice_bilinear's and the colour
// helio_lookup_rgba's, operation for operation (the clamped indices make it safe for a point
// the block does not own, then dropped). The arithmetic runs in loops the compiler puts on
// vector lanes; the field's corners (one pair of rows for the whole run) and the LUT entries
// are read in loops of their own that it does not vectorize, as gathers cost more than the
// loads they replace (here, PoCL on AMD EPYC: 2048^2 field 0.87 -> 1.47 of the plain loop).
// Returns the run's length.
__attribute__((always_inline)) inline int helio_slice_flat_run(SliceParams p, SliceBlock b, int box_x0, int box_y0,
                                                                int box_w, __global const float* field,
                                                                __global const float* lutf, Normalization norm, int lx0,
                                                                int ly, float* vr, float* vg, float* vb, float* va,
                                                                uchar* bad) {
  int m = min(HELIO_SLICE_RUN, box_w - lx0);
  float c1 = p.mid1 - helio_pixel_offset(box_y0 + ly, p.canvas_h) * p.step1;
  int owned1 = helio_owns(c1, b.lo1, b.n1, p.cells1);
  float g1 = c1 - 0.5f;
  float fl1 = helio_floor(g1);
  float f1 = g1 - fl1;
  int stride = b.n0 + 2;
  __global const float* row0 = field + clamp((int)fl1 - (b.lo1 - 1), 0, b.n1) * stride;
  __global const float* row1 = row0 + stride;
  float c0[HELIO_SLICE_RUN], f0[HELIO_SLICE_RUN];
  int i0[HELIO_SLICE_RUN];
  for (int j = 0; j < m; ++j) {
    c0[j] = p.mid0 + helio_pixel_offset(box_x0 + lx0 + j, p.canvas_w) * p.step0;
    float g0 = c0[j] - 0.5f;
    float fl0 = helio_floor(g0);
    f0[j] = g0 - fl0;
    i0[j] = clamp((int)fl0 - (b.lo0 - 1), 0, b.n0);
  }
  // Each pair of corners along x is one 8-byte load.
  float q[HELIO_SLICE_RUN][4];
#pragma clang loop vectorize(disable)
  for (int j = 0; j < m; ++j) {
    vstore2(vload2(0, row0 + i0[j]), 0, &q[j][0]);
    vstore2(vload2(0, row1 + i0[j]), 0, &q[j][2]);
  }
  float v[HELIO_SLICE_RUN], lw[HELIO_SLICE_RUN];
  int le[HELIO_SLICE_RUN];
  for (int j = 0; j < m; ++j) {
    float w = f0[j];
    v[j] = (1.0f - f1) * ((1.0f - w) * q[j][0] + w * q[j][1]) + f1 * ((1.0f - w) * q[j][2] + w * q[j][3]);
    le[j] = helio_lut_entry(norm.n_lut, helio_normalize_f(norm, v[j]), &lw[j]);
  }
  // Entries i and i + 1 are eight neighbouring floats, copied as one (faster here than vload8).
  float e[HELIO_SLICE_RUN][8];
#pragma clang loop vectorize(disable)
  for (int j = 0; j < m; ++j)
    for (int c = 0; c < 8; ++c) e[j][c] = lutf[le[j] + c];
  for (int j = 0; j < m; ++j) {
    int owned = owned1 && helio_owns(c0[j], b.lo0, b.n0, p.cells0);
    float f = lw[j];
    float r = helio_lut_mix(e[j][0], e[j][4], f), g = helio_lut_mix(e[j][1], e[j][5], f);
    float bl = helio_lut_mix(e[j][2], e[j][6], f), a = helio_lut_mix(e[j][3], e[j][7], f);
    int ok = owned && isfinite(v[j]);
    vr[j] = ok ? r * a : 0.0f;
    vg[j] = ok ? g * a : 0.0f;
    vb[j] = ok ? bl * a : 0.0f;
    va[j] = ok ? a : 0.0f;
    bad[j] = owned && !ok;
  }
  return m;
}

// The flat map on a linear scale into float colours, for a frame that draws lines over them
// (fieldlines2d.cl). Global size: ceil(box_w / HELIO_SLICE_RUN) x box_h.
__kernel void slice2d_flat(SliceParams p, SliceBlock b, int box_x0, int box_y0, int box_w, int box_h,
                           __global const float* field, __global const float4* lut, Normalization norm,
                           __global float4* out, __global uchar* non_finite) {
  int lx0 = get_global_id(0) * HELIO_SLICE_RUN, ly = get_global_id(1);
  if (lx0 >= box_w || ly >= box_h) return;
  float vr[HELIO_SLICE_RUN], vg[HELIO_SLICE_RUN], vb[HELIO_SLICE_RUN], va[HELIO_SLICE_RUN];
  uchar bad[HELIO_SLICE_RUN];
  int m = helio_slice_flat_run(p, b, box_x0, box_y0, box_w, field, (__global const float*)lut, norm, lx0, ly, vr, vg,
                               vb, va, bad);
  int i0 = ly * box_w + lx0;
  for (int j = 0; j < m; ++j) {
    out[i0 + j] = (float4)(vr[j], vg[j], vb[j], va[j]);
    non_finite[i0 + j] = bad[j];
  }
}

// One pixel's wire code packed into an integer (little-endian, which the host checks), so
// that a run's stores are a plain copy: rgba8 in a uint, rgba16f in a ulong.
inline uint helio_pack_rgba8(float r, float g, float b, float a) {
  int ca = helio_code8_1(a);
  return (uint)min(helio_code8_1(r), ca) | ((uint)min(helio_code8_1(g), ca) << 8) |
         ((uint)min(helio_code8_1(b), ca) << 16) | ((uint)ca << 24);
}

inline ulong helio_pack_rgba16f(float r, float g, float b, float a) {
  ushort ca = helio_code16_1(a);  // non-negative halves order like their bit patterns
  return (ulong)min(helio_code16_1(r), ca) | ((ulong)min(helio_code16_1(g), ca) << 16) |
         ((ulong)min(helio_code16_1(b), ca) << 32) | ((ulong)ca << 48);
}

// The same, written straight in the wire's codes (wire_codes.cl), the bytes encode.cl would
// give for slice2d_flat's floats: a frame without lines never holds 16 bytes a pixel.
// `non_finite` has one count per run.
#define HELIO_SLICE_FLAT_CODES(NAME, CODE, PACK)                                                                    \
  __kernel void NAME(SliceParams p, SliceBlock b, int box_x0, int box_y0, int box_w, int box_h,                     \
                     __global const float* field, __global const float4* lut, Normalization norm,                 \
                     __global CODE* out, __global uchar* non_finite) {                                             \
    int run = get_global_id(0), lx0 = run * HELIO_SLICE_RUN, ly = get_global_id(1);                                \
    if (lx0 >= box_w || ly >= box_h) return;                                                                       \
    float vr[HELIO_SLICE_RUN], vg[HELIO_SLICE_RUN], vb[HELIO_SLICE_RUN], va[HELIO_SLICE_RUN];                      \
    uchar bad[HELIO_SLICE_RUN];                                                                                    \
    CODE code[HELIO_SLICE_RUN];                                                                                    \
    int m = helio_slice_flat_run(p, b, box_x0, box_y0, box_w, field, (__global const float*)lut, norm, lx0, ly,    \
                                 vr, vg, vb, va, bad);                                                             \
    int n_bad = 0;                                                                                                 \
    for (int j = 0; j < m; ++j) {                                                                                  \
      code[j] = PACK(vr[j], vg[j], vb[j], va[j]);                                                                  \
      n_bad += bad[j];                                                                                             \
    }                                                                                                              \
    int i0 = ly * box_w + lx0;                                                                                     \
    for (int j = 0; j < m; ++j) out[i0 + j] = code[j];                                                             \
    non_finite[ly * ((box_w + HELIO_SLICE_RUN - 1) / HELIO_SLICE_RUN) + run] = (uchar)n_bad;                      \
  }

HELIO_SLICE_FLAT_CODES(slice2d_flat_rgba8, uint, helio_pack_rgba8)
HELIO_SLICE_FLAT_CODES(slice2d_flat_rgba16f, ulong, helio_pack_rgba16f)
