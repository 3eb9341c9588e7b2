// Volume ray-march of one block: every pixel of the block's footprint casts the camera ray,
// takes the global lattice samples t_k = k * ds that fall in the block's half-open
// [t_enter, t_exit) of (block box ∩ region), and composites them front to back.
// The host side is sim_side/volume_renderer.cpp; the parameter struct mirrors MarchParams
// there field by field (only 4-byte scalars, so both sides agree on the layout).
//
// Two frames are used, both derived on the host in double and handed over as floats:
//  - local world: world coordinates relative to the region centre (the camera, the spine);
//  - code: grid cell units, cell i covering [i, i+1) (the slab tests, sampling, bricks).
// The slab tests run on face coordinates that every block receives as identical floats, with
// one shared function, so adjacent blocks compute bit-identical times at a shared face and
// each lattice sample is taken by exactly one block.

// Contraction would let the compiler fuse a*b+c differently at different call sites; the
// partition argument needs every block to evaluate the same expression to the same bits.
#pragma OPENCL FP_CONTRACT OFF

#include "lut.cl"
#include "tubes.cl"

typedef struct {
  float eye[3], right[3], up[3], fwd[3];  // camera, local world frame
  float inv_h[3];        // 1 / cell size per axis (world -> code)
  float centre_code[3];  // code coordinate of the local-world origin
  float region_lo[3], region_hi[3];  // region in code coordinates, clipped to the grid
  float march_lo[3], march_hi[3];    // block box ∩ region, code coordinates
  float edge_lo[3], edge_hi[3];      // region in the local world frame (spine edges)
  float ortho_height, tan_half_fov, aspect;
  float ds;           // lattice step, world units
  float early_term;   // stop once the block's own alpha reaches this
  float spine_radius; // ortho: world radius; perspective: world radius per unit of t
  float spine_rgb[3]; // opaque spine colour
  int width, height;  // image
  int fx0, fy0, fw, fh;  // footprint: first pixel and size
  int block_lo[3], block_n[3];  // the block's active cells (global index, count)
  int brick_n[3];     // bricks per axis
  int brick_shift;    // cells per brick edge = 1 << brick_shift
  int perspective, spine_on, skip_empty;
  // Field-line tubes (tubes.cl): radius = max(tube_min, tube_radius + tube_per_t t), world.
  int tubes_on, volume_on, tube_mono;
  float tube_radius, tube_per_t, tube_min;
  float tube_rgb[3];  // tube_mono: the colour of every tube
} MarchParams;

// The slab test, the lattice rule and trilinear sampling are shared with the dome kernel.
#include "slab.cl"
#include "trilinear.cl"

// Closest approach of the ray (t >= 0) to the segment p + s e_a, s in [0, len], e_a the unit
// vector of axis a. Returns the squared distance; *t and *s receive the parameters.
inline float ray_segment(const float o[3], const float d[3], const float p[3], int a, float len,
                         float* t, float* s) {
  float w[3] = {o[0] - p[0], o[1] - p[1], o[2] - p[2]};
  float b = d[a];  // d . e
  float dw = d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
  float ew = w[a];
  float denom = 1.0f - b * b;
  float ss;
  if (denom > 1e-6f) {
    ss = (ew - b * dw) / denom;
  } else {
    ss = b > 0.0f ? 0.0f : len;  // parallel: the end met first along the ray
  }
  ss = clamp(ss, 0.0f, len);
  float tt = ss * b - dw;
  if (tt < 0.0f) {
    tt = 0.0f;
    ss = clamp(ew, 0.0f, len);
  }
  float r[3] = {w[0] + tt * d[0], w[1] + tt * d[1], w[2] + tt * d[2]};
  r[a] -= ss;
  *t = tt;
  *s = ss;
  return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
}

// Brick classification: a brick is transparent (1) when every sample its cells can produce
// maps to LUT entries of alpha 0. The value range covers the trilinear footprint (the brick's
// cells plus one on each side) and ignores non-finite cells (those samples are skipped
// anyway). One LUT entry of margin on each side absorbs float rounding in the per-sample
// normalization, so skipping never changes a single bit of the image.
__kernel void classify_bricks(__global const float* field, int nx, int ny, int nz, int brick,
                              Normalization norm, __global const float4* lut,
                              __global uchar* transparent) {
  int bx = get_global_id(0), by = get_global_id(1), bz = get_global_id(2);
  int nbx = (nx + brick - 1) / brick, nby = (ny + brick - 1) / brick, nbz = (nz + brick - 1) / brick;
  if (bx >= nbx || by >= nby || bz >= nbz) return;
  int3 n = (int3)(nx, ny, nz);
  int3 lo = (int3)(bx, by, bz) * brick - 1;
  int3 hi = min((int3)(bx + 1, by + 1, bz + 1) * brick, n);  // inclusive (the +1 ghost side)
  float vmin = INFINITY, vmax = -INFINITY;
  for (int k = lo.z; k <= hi.z; ++k)
    for (int j = lo.y; j <= hi.y; ++j)
      for (int i = lo.x; i <= hi.x; ++i) {
        float v = field[cell_index((int3)(i, j, k), n)];
        if (isfinite(v)) {
          vmin = fmin(vmin, v);
          vmax = fmax(vmax, v);
        }
      }
  uchar empty = 1;
  if (vmin <= vmax) {
    float t0 = helio_normalize(norm, vmin), t1 = helio_normalize(norm, vmax);
    if (t0 > t1) {
      float s = t0;
      t0 = t1;
      t1 = s;
    }
    int last = norm.n_lut - 1;
    int i0 = clamp((int)floor(t0 * (float)last), 0, last - 1) - 1;
    int i1 = clamp((int)floor(t1 * (float)last), 0, last - 1) + 2;
    i0 = max(i0, 0);
    i1 = min(i1, last);
    for (int i = i0; i <= i1; ++i)
      if (lut[i].w > 0.0f) {
        empty = 0;
        break;
      }
  }
  transparent[bx + nbx * (by + nby * bz)] = empty;
}

__kernel void raymarch(MarchParams p, Normalization norm, __global const float* field,
                       __global const float4* lut, __global const uchar* bricks,
                       __global float4* out,
                       __global const float4* tube_segs,   // a, b per segment (local world)
                       __global const uint* tube_offsets,  // per brick + 1
                       __global const uint* tube_items,
                       __global const float* tube_strength,  // |field|, the block with ghosts
                       __global const float4* tube_lut, Normalization tube_norm) {
  int gx = get_global_id(0), gy = get_global_id(1);
  if (gx >= p.fw || gy >= p.fh) return;
  float px = (float)(p.fx0 + gx) + 0.5f;
  float py = (float)(p.fy0 + gy) + 0.5f;

  // The camera ray (sim_side/camera.hpp), in the local world frame.
  float o[3], d[3];
  if (p.perspective) {
    float x = (2.0f * px / (float)p.width - 1.0f) * p.tan_half_fov * p.aspect;
    float y = (1.0f - 2.0f * py / (float)p.height) * p.tan_half_fov;
    float l2 = 0.0f;
    for (int a = 0; a < 3; ++a) {
      d[a] = p.fwd[a] + x * p.right[a] + y * p.up[a];
      l2 += d[a] * d[a];
    }
    float inv = 1.0f / sqrt(l2);
    for (int a = 0; a < 3; ++a) {
      d[a] *= inv;
      o[a] = p.eye[a];
    }
  } else {
    float u = (px / (float)p.width - 0.5f) * p.ortho_height * p.aspect;
    float v = (0.5f - py / (float)p.height) * p.ortho_height;
    for (int a = 0; a < 3; ++a) {
      o[a] = p.eye[a] + u * p.right[a] + v * p.up[a];
      d[a] = p.fwd[a];
    }
  }
  float oc[3], dc[3];
  for (int a = 0; a < 3; ++a) {
    oc[a] = o[a] * p.inv_h[a] + p.centre_code[a];
    dc[a] = d[a] * p.inv_h[a];
  }

  float r0, r1, b0, b1;
  int hit_region = slab(oc, dc, p.region_lo, p.region_hi, &r0, &r1);
  int hit_block = hit_region && slab(oc, dc, p.march_lo, p.march_hi, &b0, &b1);

  // Spine: the nearest hit of the 12 region edges as tubes, and whether this block owns it.
  float t_spine = INFINITY;
  int owns_spine = 0;
  if (p.spine_on) {
    int best_axis = -1;
    float best_s = 0.0f;
    float corner[3];
    for (int a = 0; a < 3; ++a) {
      int b = (a + 1) % 3, c = (a + 2) % 3;
      float len = p.edge_hi[a] - p.edge_lo[a];
      for (int m = 0; m < 4; ++m) {
        float q[3];
        q[a] = p.edge_lo[a];
        q[b] = (m & 1) ? p.edge_hi[b] : p.edge_lo[b];
        q[c] = (m & 2) ? p.edge_hi[c] : p.edge_lo[c];
        float t, s;
        float dist2 = ray_segment(o, d, q, a, len, &t, &s);
        float r = p.perspective ? p.spine_radius * t : p.spine_radius;
        if (dist2 <= r * r && t < t_spine) {
          t_spine = t;
          best_axis = a;
          best_s = s;
          corner[a] = 0.0f;
          corner[b] = (m & 1) ? p.region_hi[b] : p.region_lo[b];
          corner[c] = (m & 2) ? p.region_hi[c] : p.region_lo[c];
        }
      }
    }
    if (best_axis >= 0) {
      if (hit_region) {
        // The block whose interval holds t_spine; the first block also takes hits in front of
        // the region, the last one hits behind it.
        owns_spine = hit_block && ((t_spine >= b0 && t_spine < b1) || (b0 == r0 && t_spine < r0) ||
                                   (b1 == r1 && t_spine >= r1));
      } else {
        // The ray passes outside the region: the block holding the edge point nearest to the
        // ray draws it. Upper faces close at the region's upper boundary so the edge points
        // there have an owner too.
        int a = best_axis;
        float x = (p.edge_lo[a] + best_s) * p.inv_h[a] + p.centre_code[a];
        corner[a] = clamp(x, p.region_lo[a], p.region_hi[a]);
        owns_spine = 1;
        for (int e = 0; e < 3; ++e) {
          float lo = p.march_lo[e], hi = p.march_hi[e];
          int in = corner[e] >= lo && (corner[e] < hi || (hi == p.region_hi[e] && corner[e] == hi));
          owns_spine = owns_spine && in;
        }
      }
    }
  }

  float A = 0.0f;
  float3 C = (float3)(0.0f);
  if (hit_block) {
    int3 blo = (int3)(p.block_lo[0], p.block_lo[1], p.block_lo[2]);
    int3 bn = (int3)(p.block_n[0], p.block_n[1], p.block_n[2]);
    int3 nbr = (int3)(p.brick_n[0], p.brick_n[1], p.brick_n[2]);
    float t_stop = fmin(b1, t_spine);
    float ds = p.ds;
    float inv_dc[3];
    for (int a = 0; a < 3; ++a) inv_dc[a] = 1.0f / dc[a];
    int k = first_sample(b0, ds);
    float t = (float)k * ds;
    int alive = 1;
    // Segments: with skipping or tubes, one brick at a time (its flag and bucket read once);
    // otherwise the whole interval. Either way the samples composited are the lattice samples
    // with t < t_stop outside transparent bricks, computed the same way, so skipping changes
    // no bit. A tube hit at sample k ends the ray there: samples before k, then the tube.
    int walk = p.skip_empty || p.tubes_on;
    while (alive && t < t_stop) {
      float seg_end = t_stop;
      int tube_k = -1;
      float tube_q = 0.0f;
      int transparent = 0;
      if (walk) {
        float3 x = (float3)(oc[0] + t * dc[0], oc[1] + t * dc[1], oc[2] + t * dc[2]);
        // (An arithmetic shift floors, so a point a rounding error below the block lands on
        // brick -1 and is clamped to 0.)
        int3 bi = clamp(convert_int3(floor(x - convert_float3(blo))) >> p.brick_shift, (int3)(0), nbr - 1);
        int bia[3] = {bi.x, bi.y, bi.z};
        float t_exit = INFINITY;
        for (int a = 0; a < 3; ++a) {
          if (dc[a] == 0.0f) continue;
          int face = dc[a] > 0.0f ? min((bia[a] + 1) << p.brick_shift, p.block_n[a]) : bia[a] << p.brick_shift;
          // Rounding here only moves the jump by an ulp: the samples skipped stay inside the
          // brick's one-cell footprint margin, so a reciprocal is as good as a division.
          t_exit = fmin(t_exit, ((float)(p.block_lo[a] + face) - oc[a]) * inv_dc[a]);
        }
        int brick = bi.x + nbr.x * (bi.y + nbr.y * bi.z);
        transparent = p.skip_empty && bricks[brick];
        uint i0 = 0, i1 = 0;
        if (p.tubes_on) {
          i0 = tube_offsets[brick];
          i1 = tube_offsets[brick + 1];
        }
        if (transparent && i0 == i1) {
          // Nothing visible in this brick: resume at the first lattice sample past its exit.
          if (!(t_exit < t_stop)) break;
          k = max(first_sample(t_exit, ds), k + 1);
          t = (float)k * ds;
          continue;
        }
        seg_end = fmin(t_exit, t_stop);
        if (i0 < i1) {
          // The samples of this span: k up to the first at or past seg_end (at least one).
          int k_end = max(first_sample(seg_end, ds), k + 1);
          tube_k = helio_tube_hit(o, d, tube_segs, tube_items, i0, i1, ds, k, k_end, p.tube_radius,
                                  p.tube_per_t, p.tube_min, &tube_q);
        }
      }
      do {  // at least one sample, so a rounding-sized segment still advances
        float3 x = (float3)(oc[0] + t * dc[0], oc[1] + t * dc[1], oc[2] + t * dc[2]);
        if (k == tube_k) {
          // The tube: opaque, coloured by |field| at this sample (inside the block, so every
          // decomposition reads the same value), shaded by how far off its axis the ray passes.
          float3 rgb = (float3)(p.tube_rgb[0], p.tube_rgb[1], p.tube_rgb[2]);
          if (!p.tube_mono)
            rgb = helio_lookup(tube_lut, tube_norm.n_lut,
                               helio_normalize(tube_norm, trilinear(tube_strength, blo, bn, x))).xyz;
          float shade = 0.45f + 0.55f * sqrt(fmax(0.0f, 1.0f - tube_q * tube_q));
          C += (1.0f - A) * shade * rgb;
          A = 1.0f;
          alive = 0;
          break;
        }
        if (p.volume_on && !transparent) {
          float v = trilinear(field, blo, bn, x);
          if (isfinite(v)) {
            float4 s = helio_lookup(lut, norm.n_lut, helio_normalize(norm, v));
            float w = (1.0f - A) * s.w;
            C += w * s.xyz;
            A += w;
            // Only a visible sample can end the ray: with early_term_alpha = 0 a transparent
            // one must not, or skipping it would change the result.
            if (w > 0.0f && A >= p.early_term) {
              alive = 0;
              break;
            }
          }
        }
        ++k;
        t = (float)k * ds;
      } while (t < seg_end);
    }
  }
  if (owns_spine) {
    float w = 1.0f - A;
    C += w * (float3)(p.spine_rgb[0], p.spine_rgb[1], p.spine_rgb[2]);
    A += w;
  }
  out[gx + p.fw * gy] = (float4)(C, A);
}
