// Volume ray-march of one block: every pixel of the block's footprint casts the camera ray,
// takes the global lattice samples t_k = k * ds that fall in the block's half-open
// [t_enter, t_exit) of (block box ∩ region), and composites them front to back.
// The host side is sim_side/render/volume_renderer.cpp; both include the parameter struct
// from march_params.h.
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
#include "preintegrate.cl"

// Pre-integrated segments instead of point samples: a build of its own (the host passes
// -DHELIO_PREINTEGRATE=1), so the point-sampled march carries none of its code (with it
// compiled in behind a runtime flag the march lost 5%).
#ifndef HELIO_PREINTEGRATE
#define HELIO_PREINTEGRATE 0
#endif

#include "march_params.h"

// The brick walk, the point march's way through the bricks when the frame has tubes (their
// buckets are met brick by brick), and the pre-integrated march's: a build of its own too
// (-DHELIO_BRICK_WALK=1, always with pre-integration). Without tubes the point march takes
// its depth tiles' stretches, and with the walk's code compiled in beside them, never run,
// the peers' frame took 5% longer.
#ifndef HELIO_BRICK_WALK
#define HELIO_BRICK_WALK HELIO_PREINTEGRATE
#endif

// Headlight shading: a build of its own too (the host passes -DHELIO_SHADE=1), so the unshaded
// march carries none of its code. Never together with pre-integration.
#ifndef HELIO_SHADE
#define HELIO_SHADE 0
#endif

// The slab test, the lattice rule and trilinear sampling are shared with the dome kernel.
#include "slab.cl"
#include "trilinear.cl"
#include "tubes.cl"
#include "bricks.cl"
#include "segments.cl"
#include "shade.cl"
#include "march_span.cl"

// Closest approach of the ray (t >= 0) to the segment p + s e_a, s in [0, len], e_a the unit
// vector of axis a. Returns the squared distance; *t and *s receive the parameters.
__attribute__((always_inline)) inline float ray_segment(const float o[3], const float d[3], const float p[3], int a, float len,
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

// Samples k_from .. k_to - 1 of the stretch, or with pre-integration its segments k_from ..
// k_to (those already composited excepted): the walk below asks for either in the same terms.
__attribute__((always_inline)) inline int march_part(__global const float* field, int3 blo, int3 bn,
                                                     const float oc[3], const float dc[3], float ds, float t_lo,
                                                     float t_hi, __global const float4* lut,
                                                     __global const float4* table, __global const float4* ref_lut,
                                                     __global const float* interval_log,
                                                     Normalization norm, float inv_ds0, float early_term, int k_from,
                                                     int k_to, int* b_next, float3* C, float* T, const float inv_h[3],
                                                     float4 light) {
  if (HELIO_PREINTEGRATE)
    return march_segments(field, blo, bn, oc, dc, ds, t_lo, t_hi, table, ref_lut, interval_log, norm, inv_ds0,
                          early_term, k_from, k_to, b_next, C, T);
  return march_span(field, blo, bn, oc, dc, ds, lut, norm, early_term, k_from, k_to, C, T, inv_h, light);
}

__kernel void raymarch(MarchParams p, Normalization norm, __global const float* field,
                       __global const float4* lut, __global const uchar* bricks,
                       __global float4* out,
                       __global const float4* tube_segs,   // 4 per segment (tubes.cl), local world
                       __global const uint* tube_offsets,  // per brick + 1
                       __global const uint* tube_items,
                       __global const float* tube_strength,  // |field|, the block with ghosts
                       __global const float4* tube_lut, Normalization tube_norm,
                       __global const float4* pi_table,  // pre-integration (preintegration.hpp)
                       __global const float4* pi_lut,  // its LUT at the reference step
                       __global const float* pi_interval_log,
                       __global const float2* depth_tiles) {  // depth_tiles.hpp
  int gx = get_global_id(0), gy = get_global_id(1);
  if (gx >= p.fw || gy >= p.fh) return;
  // The stretches of the ray's depth tile (depth_tiles.hpp), when the frame has them. A ray
  // whose tile sees no visible brick (no stretch: its first is (inf, -inf)) takes no sample, so
  // without a spine it gives what the whole march below would (C = 0, T = 1), minus the camera
  // and the slabs: the empty rays of a sparse field are most.
  __global const float2* spans =
      depth_tiles +
      (p.depth_tiles_x > 0 ? HELIO_DEPTH_SPANS * (gx / HELIO_DEPTH_TILE + p.depth_tiles_x * (gy / HELIO_DEPTH_TILE)) : 0);
  if (p.depth_tiles_x > 0 && !p.spine_on && !(spans[0].x < INFINITY)) {
    out[gx + p.fw * gy] = (float4)(0.0f);
    return;
  }
  float px = (float)(p.fx0 + gx) + 0.5f;
  float py = (float)(p.fy0 + gy) + 0.5f;

  // The camera ray (sim_side/geometry/camera.hpp), in the local world frame.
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

  float T = 1.0f;  // the transmittance: alpha is 1 - T (march_span)
  float3 C = (float3)(0.0f);
  if (hit_block) {
    int3 blo = (int3)(p.block_lo[0], p.block_lo[1], p.block_lo[2]);
    int3 bn = (int3)(p.block_n[0], p.block_n[1], p.block_n[2]);
    int3 nbr = (int3)(p.brick_n[0], p.brick_n[1], p.brick_n[2]);
    float t_stop = fmin(b1, t_spine);
    // With depth tiles (depth_tiles.hpp), the ray's stretch inside the box of the visible
    // bricks (which holds every stretch of the tiles).
    float t_begin = b0, t_end = t_stop;
    int n_spans = 0, s0 = 0;
    if (p.depth_tiles_x > 0) {
      float v0, v1;
      if (slab(oc, dc, p.visible_lo, p.visible_hi, &v0, &v1)) {
        t_begin = fmax(b0, v0);
        t_end = fmin(t_stop, v1);
      }
      // Then from the first of its tile's stretches that the ray reaches to the last, which
      // gives the first sample; a ray that reaches none takes no sample.
      while (n_spans < HELIO_DEPTH_SPANS && spans[n_spans].x < t_end) ++n_spans;
      s0 = 0;
      while (s0 < n_spans && !(spans[s0].y > t_begin)) ++s0;
      if (s0 < n_spans) {
        t_begin = fmax(t_begin, spans[s0].x);
        t_end = fmin(t_end, spans[n_spans - 1].y);
      } else {
        t_end = t_begin;
      }
      if (!(t_begin < t_end)) t_begin = t_end = b0;  // nothing to march (and no infinite t_begin)
    }
    float ds = p.ds;
    float inv_dc[3];
    for (int a = 0; a < 3; ++a) inv_dc[a] = 1.0f / dc[a];
    int k = first_sample(t_begin, ds);
    float t = (float)k * ds;
    int alive = 1;
    int b_next = k;  // pre-integration: the first segment not composited yet
    const float4 light = (float4)(p.ambient, p.diffuse, p.specular, p.shininess);
#define MARCH(k_from, k_to)                                                                                       \
  march_part(field, blo, bn, oc, dc, ds, b0, t_stop, lut, pi_table, pi_lut, pi_interval_log, norm, p.inv_ds0,      \
             p.early_term, k_from, k_to, &b_next, &C, &T, p.inv_h, light)
    // The samples composited are the lattice samples with t < t_stop outside transparent
    // bricks, in ray order, and maybe some inside them, which composite to exactly nothing
    // (alpha 0: T and C keep their bits), so skipping changes no bit. Without skipping or
    // tubes that is one span; with depth tiles, the tile's stretches. Otherwise (tubes,
    // pre-integration) the ray walks the bricks in order (a 3D DDA: each brick's exit is its
    // nearest face crossing, (face - oc) / dc as a product with the reciprocal, the same
    // times the slab test gives to rounding), reading each flag and bucket once. A brick owns
    // the samples with t in [its entry, its exit); rounding can move a sample across a face by
    // an ulp, which stays within the brick's one-cell footprint margin, so a transparent
    // brick's samples are transparent whichever side they fall. Consecutive visible bricks
    // form one span and consecutive transparent ones one jump, so the sample index is worked
    // out only where the kind changes. A brick with tubes ends the stretch before it: its
    // samples and tube events in order; an opaque tube event ends the ray.
    if (!(p.skip_empty || p.tubes_on)) {
      MARCH(k, max(first_sample(t_stop, ds), k));
    } else if (p.depth_tiles_x > 0) {
      // The samples in the tile's stretches (in order, disjoint up to rounding, which the
      // running k absorbs), without walking the bricks: a step of the walk cost about as much
      // as ten samples (docs/PERFORMANCE.md, "Stretches instead of the walk"). Never with
      // tubes, whose buckets only the walk meets. One stretch is marched like a span without
      // skipping, its first sample found above: the loop over stretches, taken for a single
      // one, cost the peers' frame 2 ms.
      if (n_spans - s0 <= 1) {
        MARCH(k, max(first_sample(t_end, ds), k));
      } else {
        for (int s = s0; alive && s < n_spans; ++s) {
          float lo = fmax(t_begin, spans[s].x), hi = fmin(t_end, spans[s].y);
          if (!(lo < hi)) continue;
          int k_from = max(first_sample(lo, ds), k), k_to = max(first_sample(hi, ds), k_from);
          alive = MARCH(k_from, k_to);
          k = k_to;
        }
      }
    } else if (HELIO_BRICK_WALK && t_begin < t_end) {
      // The brick of the first sample. (An arithmetic shift floors, so a point a rounding
      // error below the block lands on brick -1 and is clamped to 0.)
      float3 x = (float3)(oc[0] + t * dc[0], oc[1] + t * dc[1], oc[2] + t * dc[2]);
      int3 bi = clamp(convert_int3(floor(x - convert_float3(blo))) >> p.brick_shift, (int3)(0), nbr - 1);
      int b[3] = {bi.x, bi.y, bi.z};
      int nb[3] = {nbr.x, nbr.y, nbr.z};
      float t_next[3];  // where the ray leaves the current brick on each axis
      for (int a = 0; a < 3; ++a)
        t_next[a] = bricks_exit(b[a], 0, p.brick_shift, p.block_lo[a], p.block_n[a], oc[a], dc[a], inv_dc[a]);
      // The reaches of the ray's octant (brick_octant_reach): negative on the axes of the set bits.
      int plane = ((dc[0] < 0.0f ? 1 : 0) | (dc[1] < 0.0f ? 2 : 0) | (dc[2] < 0.0f ? 4 : 0)) * p.brick_plane;
      int pending = 0;  // the open stretch: 0 none, 1 visible (from sample k), 2 transparent
      float t_in = t;   // entry of the current brick
      for (;;) {
        float t_out = fmin(fmin(t_next[0], t_next[1]), t_next[2]);
        int brick = b[0] + nb[0] * (b[1] + nb[1] * b[2]);
        int flag = p.skip_empty ? bricks[plane + brick] : 0;
        int visible = p.volume_on && !(flag & HELIO_BRICK_TRANSPARENT);
        uint i0 = 0, i1 = 0;
        if (p.tubes_on) {
          i0 = tube_offsets[brick];
          i1 = tube_offsets[brick + 1];
        }
        int kind = i0 < i1 ? 3 : (visible ? 1 : 2);
        if (pending && pending != kind) {
          // Close the stretch at this brick's entry.
          int k_end = max(first_sample(fmin(t_in, t_end), ds), k);
          if (pending == 1) alive = MARCH(k, k_end);
          pending = 0;
          if (!alive) break;
          k = k_end;
        }
        if (kind == 3) {
          // The brick's tube events in (t, segment) order, each after the samples before it;
          // an opaque one ends the ray.
          int k_end = max(first_sample(fmin(t_out, t_end), ds), k);
          TubeEvent ev;
          ev.t = -INFINITY;
          ev.id = 0;
          TubeBrickFilter any;  // the brick's samples are [k, k_end) already
          any.on = 0;
          for (;;) {
            int tube_k = helio_tube_event(o, d, tube_segs, tube_items, i0, i1, ds, k, k_end, p.tube_radius,
                                          p.tube_per_t, p.tube_min, p.tube_px0, p.tube_px_per_t, ev.t, ev.id,
                                          &any, &ev);
            if (tube_k < 0) break;
            if (visible) alive = MARCH(k, tube_k);
            if (!alive) break;
            k = tube_k;
            float tk = (float)tube_k * ds;
            float3 xk = (float3)(oc[0] + tk * dc[0], oc[1] + tk * dc[1], oc[2] + tk * dc[2]);
            alive = helio_composite_tube(
                &ev, helio_tube_rgb(p.tube_mono, p.tube_rgb, tube_lut, tube_norm, tube_strength, blo, bn, xk), &C, &T);
            if (!alive) break;
          }
          if (!alive) break;
          if (visible) alive = MARCH(k, k_end);
          if (!alive) break;
          k = k_end;
        } else {
          pending = kind;
        }
        // Reach q: the cube of q + 1 bricks a side from this one the ray's way is all of its
        // kind (without tubes only), so the ray's stretch up to its exit from that cube joins the
        // open stretch of that kind. (bricks_step, which the dome's walk takes, is these lines;
        // here it measured 3% slower on the 3/4-transparent field, so they stay inline.)
        int q = p.brick_plane ? flag & HELIO_BRICK_RADIUS : 0;
        if (q > 0) {
          int stop;
          float t_cube = bricks_jump(b, nb, q, p.brick_shift, p.block_lo, p.block_n, oc, dc, inv_dc, t_end, t_next,
                                     &stop);
          if (stop) break;
          t_in = t_cube;
          continue;
        }
        if (!(t_out < t_end)) break;
        // Step into the neighbour across the nearest face; at the block's edge the walk ends
        // (t_end lies at or within rounding of that face).
        int a = t_next[0] == t_out ? 0 : (t_next[1] == t_out ? 1 : 2);
        int nxt = b[a] + (dc[a] > 0.0f ? 1 : -1);
        if (nxt < 0 || nxt >= nb[a]) break;
        b[a] = nxt;
        t_next[a] = bricks_exit(nxt, 0, p.brick_shift, p.block_lo[a], p.block_n[a], oc[a], dc[a], inv_dc[a]);
        t_in = t_out;
      }
      if (alive && pending == 1)
        MARCH(k, max(first_sample(t_end, ds), k));
    }
#undef MARCH
  }
  if (owns_spine) {  // opaque: what light is left takes its colour
    C += T * (float3)(p.spine_rgb[0], p.spine_rgb[1], p.spine_rgb[2]);
    T = 0.0f;
  }
  out[gx + p.fw * gy] = (float4)(C, 1.0f - T);
}
