// Field lines over a 2D frame (sim_side/fieldlines/slice_lines.hpp is the host side and the definition).
// Runs after slice2d on the same output box (or on a cleared one when the scene draws the
// lines alone) and composites an antialiased line over every pixel the block owns:
//   contours (flat frames):  d = |psi - nearest level| / |screen gradient of psi| pixels;
//   segments (meridional):   d = distance from the pixel centre to the nearest segment of
//                            the pixel's bucket, in pixels.
// coverage = clamp(half_width + 1/2 - d, 0, 1); colour = the line LUT at the fine |field| of
// the pixel's sample point (or one colour); out = coverage (colour, 1) + (1 - coverage) out.
// Ownership and the sample point are slice2d's, so the blocks paint disjoint pixels.
#include "lut.cl"
#include "slice_map.cl"

#include "line_params.h"

inline float helio_node(int c, int bin, int fine) {
  int lo = c * bin;
  return (float)lo + 0.5f * (float)min(bin, fine - lo);
}

// The interval and fraction of a code coordinate between psi nodes, clamped at the outer
// nodes (as node_weight in sim_side/fieldlines/coarse_field.cpp).
inline float helio_psi_axis(float code, int n, int bin, int fine, int* c0) {
  if (n < 2 || !isfinite(code)) {
    *c0 = 0;
    return 0.0f;
  }
  float q = helio_floor(code / (float)bin - 0.5f);
  int c = (int)clamp(q, 0.0f, (float)(n - 2));
  float x0 = helio_node(c, bin, fine), x1 = helio_node(c + 1, bin, fine);
  *c0 = c;
  return clamp((code - x0) / (x1 - x0), 0.0f, 1.0f);
}

// Catmull-Rom weights of nodes c - 1 .. c + 2 at fraction f of [c, c + 1].
inline float4 helio_catmull_rom(float f) {
  float f2 = f * f, f3 = f2 * f;
  return (float4)(0.5f * (-f3 + 2.0f * f2 - f), 0.5f * (3.0f * f3 - 5.0f * f2 + 2.0f),
                  0.5f * (-3.0f * f3 + 4.0f * f2 + f), 0.5f * (f3 - f2));
}

// Bicubic psi between nodes (FluxFunction::sample): a continuous gradient, so contours bend
// smoothly across node lines.
inline float helio_psi(LineParams lp, __global const float* psi, float2 c) {
  int i, j;
  float f0 = helio_psi_axis(c.x, lp.psi_n0, lp.bin, lp.fine0, &i);
  float f1 = helio_psi_axis(c.y, lp.psi_n1, lp.bin, lp.fine1, &j);
  float4 a = helio_catmull_rom(f0), b = helio_catmull_rom(f1);
  float wa[4] = {a.x, a.y, a.z, a.w}, wb[4] = {b.x, b.y, b.z, b.w};
  float v = 0.0f;
  for (int m = 0; m < 4; ++m) {
    int jj = clamp(j - 1 + m, 0, lp.psi_n1 - 1);
    float row = 0.0f;
    for (int l = 0; l < 4; ++l) row += wa[l] * psi[jj * lp.psi_n0 + clamp(i - 1 + l, 0, lp.psi_n0 - 1)];
    v += wb[m] * row;
  }
  return v;
}

// Distance in pixels from the frame point (cx, cy) to the nearest contour level.
inline float helio_contour_distance(SliceParams p, LineParams lp, __global const float* psi, float cx, float cy) {
  if (lp.levels < 1 || !(lp.psi_spacing > 0.0f)) return INFINITY;
  float v = helio_psi(lp, psi, helio_slice_code(p, cx, cy));
  // Screen gradient by central differences over one pixel: the same code for every map
  // (flat and dome), and the same numbers on every block.
  float gx = helio_psi(lp, psi, helio_slice_code(p, cx + 0.5f, cy)) - helio_psi(lp, psi, helio_slice_code(p, cx - 0.5f, cy));
  float gy = helio_psi(lp, psi, helio_slice_code(p, cx, cy + 0.5f)) - helio_psi(lp, psi, helio_slice_code(p, cx, cy - 0.5f));
  float g = sqrt(gx * gx + gy * gy);
  if (!(g > 0.0f) || !isfinite(v)) return INFINITY;
  float k = clamp(helio_floor((v - lp.psi_min) / lp.psi_spacing), 0.0f, (float)(lp.levels - 1));
  float level = lp.psi_min + (k + 0.5f) * lp.psi_spacing;
  return fabs(v - level) / g;
}

inline float helio_segment_distance(float2 q, float4 a, float4 b) {
  float2 ab = (float2)(b.x - a.x, b.y - a.y);
  float2 aq = (float2)(q.x - a.x, q.y - a.y);
  float len2 = ab.x * ab.x + ab.y * ab.y;
  float t = len2 > 0.0f ? clamp((aq.x * ab.x + aq.y * ab.y) / len2, 0.0f, 1.0f) : 0.0f;
  float2 r = (float2)(aq.x - t * ab.x, aq.y - t * ab.y);
  return sqrt(r.x * r.x + r.y * r.y);
}

__kernel void fieldlines2d(SliceParams p, SliceBlock b, int box_x0, int box_y0, int box_w, int box_h,
                           LineParams lp,
                           __global const float* strength,  // (n0 + 2) x (n1 + 2) when has_strength
                           __global const float4* lut, Normalization norm,
                           __global const float* psi,         // contours
                           __global const float4* segments,   // segments: a, b per segment
                           __global const uint* offsets,      // bucket_nx * bucket_ny + 1
                           __global const uint* items,
                           __global float4* out) {
  int lx = get_global_id(0), ly = get_global_id(1);
  if (lx >= box_w || ly >= box_h) return;
  int px = box_x0 + lx, py = box_y0 + ly;
  float cx = ((float)px + 0.5f) - 0.5f * (float)p.canvas_w;
  float cy = ((float)py + 0.5f) - 0.5f * (float)p.canvas_h;
  float2 c = helio_slice_code(p, cx, cy);
  if (!helio_block_owns(p, b, c)) return;

  float d = INFINITY;
  if (lp.mode == 0) {
    d = helio_contour_distance(p, lp, psi, cx, cy);
  } else {
    int bx = (px - lp.bucket_x0) / lp.bucket_size, by = (py - lp.bucket_y0) / lp.bucket_size;
    if (px >= lp.bucket_x0 && py >= lp.bucket_y0 && bx < lp.bucket_nx && by < lp.bucket_ny) {
      int cell = by * lp.bucket_nx + bx;
      float2 q = (float2)((float)px + 0.5f, (float)py + 0.5f);
      for (uint s = offsets[cell]; s < offsets[cell + 1]; ++s) {
        uint id = items[s];
        d = fmin(d, helio_segment_distance(q, segments[2 * id], segments[2 * id + 1]));
      }
    }
  }
  float cover = clamp(lp.half_width + 0.5f - d, 0.0f, 1.0f);
  if (!(cover > 0.0f)) return;
  float3 rgb = (float3)(lp.mono_r, lp.mono_g, lp.mono_b);
  if (!lp.mono && lp.has_strength) {
    float v = helio_slice_bilinear(strength, b, c);
    rgb = helio_lookup(lut, norm.n_lut, helio_normalize(norm, v)).xyz;
  }
  float4 under = out[ly * box_w + lx];
  out[ly * box_w + lx] = (float4)(cover * rgb, cover) + (1.0f - cover) * under;
}
