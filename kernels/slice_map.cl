// The pixel -> code map of a 2D frame (sim_side/geometry/slice_view.hpp), block ownership and
// bilinear sampling, shared by the slice rasterizer (slice2d.cl) and the field-line overlay
// (fieldlines2d.cl), so that both agree on every pixel's sample point and owner.
#include "floor.cl"
#include "quasi_theta.cl"

#include "slice_params.h"


inline float helio_axis_code(int map, float x, float u_lo, float u_scale, float r0, float h) {
  float u = x;
  if (map == 1) u = x - r0 > 0.0f ? log(x - r0) : -INFINITY;
  else if (map == 2) u = helio_quasi_eta(x, h);
  return (u - u_lo) * u_scale;
}

inline float helio_dome_profile(int projection, float psi) {
  if (projection == 1) return tan(psi);
  if (projection == 2) return tan(0.5f * psi);
  if (projection == 3) return sin(psi);
  return psi;
}

// A block owns [lo, lo + n) on an axis; the block at the global upper face also owns the
// face itself, so that a sample exactly at r_max or theta = pi still belongs to someone.
inline int helio_owns(float c, int lo, int n, float cells) {
  float hi = (float)(lo + n);
  return c >= (float)lo && (c < hi || (hi == cells && c == hi));
}

// Code coordinates (c0, c1) of the frame point (cx, cy) pixels from the frame centre (x
// right, y down). c0 is NaN outside the dome's disk or, without mirror, in the X < 0 half.
inline float2 helio_slice_code(SliceParams p, float cx, float cy) {
  float c0 = NAN, c1 = NAN;
  if (p.kind == 0) {
    c0 = p.mid0 + cx * p.step0;
    c1 = p.mid1 - cy * p.step1;
  } else {
    float X = 0.0f, Z = 0.0f;
    int inside = 1;
    if (p.kind == 1) {
      X = p.mid0 + cx * p.step0;
      Z = p.mid1 - cy * p.step1;
    } else {
      // Disk coordinates: (0, 0) at the frame centre, 1 at the inscribed circle, y up.
      float u = cx * (2.0f / (float)p.canvas_w);
      float v = -cy * (2.0f / (float)p.canvas_h);
      float q = sqrt(u * u + v * v);
      inside = q <= 1.0f;
      if (p.kind == 2) {
        float g = q > 0.0f ? helio_dome_profile(p.projection, q * p.dome_half_fov) * p.dome_inv_p_rim / q : 0.0f;
        c0 = p.dome_c0 + u * g * p.dome_scale0;
        c1 = p.dome_c1 + v * g * p.dome_scale1;
      } else {
        X = u * p.dome_scale0;
        Z = v * p.dome_scale1;
      }
    }
    if (p.kind != 2) {
      if (!p.mirror && X < 0.0f) inside = 0;
      float r = sqrt(X * X + Z * Z);
      float theta = atan2(fabs(X), Z);
      c0 = helio_axis_code(p.map0, r, p.u_lo0, p.u_scale0, p.r0, p.h);
      c1 = helio_axis_code(p.map1, theta, p.u_lo1, p.u_scale1, p.r0, p.h);
      if (p.pole_lo) c1 = fmax(c1, 0.0f);
      if (p.pole_hi) c1 = fmin(c1, p.cells1);
    }
    if (!inside) c0 = NAN;
  }
  return (float2)(c0, c1);
}

inline int helio_block_owns(SliceParams p, SliceBlock b, float2 c) {
  return helio_owns(c.x, b.lo0, b.n0, p.cells0) && helio_owns(c.y, b.lo1, b.n1, p.cells1);
}

// Bilinear between cell centres (cell i at code i + 0.5), in global indices so that every
// block computes the same weights for the same pixel; the ghost layer supplies the
// neighbours (and the clamped boundary values). For an owned point only.
inline float helio_slice_bilinear(__global const float* field, SliceBlock b, float2 c) {
  float g0 = c.x - 0.5f, g1 = c.y - 0.5f;
  float fl0 = helio_floor(g0), fl1 = helio_floor(g1);
  float f0 = g0 - fl0, f1 = g1 - fl1;
  int i = clamp((int)fl0 - (b.lo0 - 1), 0, b.n0);
  int j = clamp((int)fl1 - (b.lo1 - 1), 0, b.n1);
  int stride = b.n0 + 2;
  __global const float* cell = field + j * stride + i;
  return (1.0f - f1) * ((1.0f - f0) * cell[0] + f0 * cell[1]) +
         f1 * ((1.0f - f0) * cell[stride] + f0 * cell[stride + 1]);
}
