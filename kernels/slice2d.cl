// 2D slice rasterizer: one opaque sample per pixel (see sim_side/slice_view.hpp for the
// pixel -> world -> code map this follows). One launch per local block over the block's
// footprint; a block paints only the pixels whose sample lies in its half-open code range,
// so the tiles of all blocks are disjoint and cover the domain exactly once.
#include "lut.cl"
#include "slice_map.cl"

__kernel void slice2d(SliceParams p, SliceBlock b, int box_x0, int box_y0, int box_w, int box_h,
                      __global const float* field,  // (n0 + 2) x (n1 + 2), x1 fastest
                      __global const float4* lut, Normalization norm,
                      __global float4* out,         // box_w x box_h
                      __global int* non_finite) {
  int lx = get_global_id(0), ly = get_global_id(1);
  if (lx >= box_w || ly >= box_h) return;
  int px = box_x0 + lx, py = box_y0 + ly;
  // Pixel centre relative to the frame centre: exact in float, and exactly antisymmetric, so
  // a mirrored frame samples X and -X alike and an odd frame's middle column sits on X = 0.
  float cx = ((float)px + 0.5f) - 0.5f * (float)p.canvas_w;
  float cy = ((float)py + 0.5f) - 0.5f * (float)p.canvas_h;
  float4 result = (float4)(0.0f);
  float2 c = helio_slice_code(p, cx, cy);
  if (helio_block_owns(p, b, c)) {
    float v = helio_slice_bilinear(field, b, c);
    if (isfinite(v)) {
      float4 col = helio_lookup(lut, norm.n_lut, helio_normalize(norm, v));
      result = (float4)(col.x * col.w, col.y * col.w, col.z * col.w, col.w);
    } else {
      atomic_inc(non_finite);
    }
  }
  out[ly * box_w + lx] = result;
}
