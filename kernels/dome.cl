// Dome (fulldome fisheye) march of one block: every pixel of the block's footprint that lies
// in the disk casts its fisheye ray from the eye (sim_side/geometry/dome_camera.hpp), takes the global
// lattice samples t_k = k * ds in the block's half-open [t_enter, t_exit) of
// (block box ∩ region) with k below the clip index, and composites them front to back.
// The pixel's fragment is its premultiplied RGBA and the entry depth t_enter; the compositor
// merges the fragments of all blocks per pixel by that depth (an A-buffer), so the blocks
// need no common visibility order.
// The host side is sim_side/render/dome_renderer.cpp; both include DomeParams from
// dome_params.h.
// Field-line tubes (sim_side/render/volume_tubes.hpp) are events at lattice samples, as in the
// volume march: found in the bucket of the brick that holds the event's sample, composited
// before that sample in (t, segment) order; an opaque one ends the ray. Their fragments merge
// like any other.
//
// Frames, as in the volume ray-march: local world (relative to the region centre) for the
// camera, code coordinates (cell units) for the slab tests and sampling.

// The partition of samples between blocks needs every block to evaluate the same expressions
// to the same bits: no contraction into fused multiply-adds.
#pragma OPENCL FP_CONTRACT OFF

#include "lut.cl"
#include "preintegrate.cl"
#include "slab.cl"
#include "trilinear.cl"

#include "dome_params.h"
#include "march_params.h"
#include "tubes.cl"
#include "bricks.cl"

// Pre-integrated segments instead of point samples: a build of its own, as in raymarch.cl.
#ifndef HELIO_PREINTEGRATE
#define HELIO_PREINTEGRATE 0
#endif
#include "segments.cl"
#include "shade.cl"
#include "march_span.cl"

__kernel void dome(DomeParams p, Normalization norm, __global const float* field,
                   __global const float4* lut, __global float4* out, __global float* depth,
                   __global const float4* pi_table, __global const float4* pi_lut,
                   __global const float* pi_interval_log,
                   __global const float4* tube_segs,     // 4 per segment (tubes.cl), local world
                   __global const uint* tube_offsets,    // per brick + 1
                   __global const uint* tube_items,
                   __global const float* tube_strength,  // |field|, the block with ghosts
                   __global const float4* tube_lut, Normalization tube_norm,
                   __global const uchar* bricks) {  // HELIO_BRICK_TRANSPARENT flags, p.skip_empty
  int gx = get_global_id(0), gy = get_global_id(1);
  if (gx >= p.fw || gy >= p.fh) return;
  float px = (float)(p.fx0 + gx) + 0.5f;
  float py = (float)(p.fy0 + gy) + 0.5f;
  float u = 2.0f * px / (float)p.width - 1.0f;
  float v = 1.0f - 2.0f * py / (float)p.height;
  float q = sqrt(u * u + v * v);

  float T = 1.0f;  // the transmittance: alpha is 1 - T (march_span)
  float3 C = (float3)(0.0f);
  float entry = INFINITY;
  if (q <= 1.0f) {
    float theta = q * p.half_fov;
    float ct = cos(theta);
    float sq = q > 0.0f ? sin(theta) / q : p.half_fov;  // sin(theta) / q -> half_fov at q = 0
    float oc[3], dc[3], dw[3];
    for (int a = 0; a < 3; ++a) {
      dw[a] = ct * p.zenith[a] + sq * (u * p.right[a] + v * p.up[a]);
      oc[a] = p.eye[a] * p.inv_h[a] + p.centre_code[a];
      dc[a] = dw[a] * p.inv_h[a];
    }
    float b0, b1;
    if (slab(oc, dc, p.march_lo, p.march_hi, &b0, &b1) && b0 < p.t_clip) {
      entry = b0;
      int3 blo = (int3)(p.block_lo[0], p.block_lo[1], p.block_lo[2]);
      int3 bn = (int3)(p.block_n[0], p.block_n[1], p.block_n[2]);
      float t_stop = b1;
      float ds = p.ds;
      int k = first_sample(b0, ds);
      // Pre-integrated segments over [b0, min(b1, clip radius)): the clip cuts the last step as
      // a face does. With tubes they run in pieces between the tubes' samples.
      float t_hi = fmin(t_stop, p.t_clip);
      int k_end = max(first_sample(t_hi, ds), k);
      int b_next = k;
      int alive = 1;
      int k_hi = min(max(first_sample(t_stop, ds), k), p.k_clip);  // the block's samples end here
      const float no_shading[3] = {0.0f, 0.0f, 0.0f};
      // Without tubes: point samples k .. k_hi - 1 (t_k < t_stop, k below the clip index) in the
      // volume march's chunked span, or pre-integrated segments k .. k_end, over the whole
      // block or, with skipping, over its visible bricks only.
#define DOME_MARCH(k_from, k_to)                                                                                  \
  (HELIO_PREINTEGRATE ? march_segments(field, blo, bn, oc, dc, ds, b0, t_hi, pi_table, pi_lut, pi_interval_log, norm, \
                                       p.inv_ds0, p.early_term, k_from, k_to, &b_next, &C, &T)                   \
                      : march_span(field, blo, bn, oc, dc, ds, lut, norm, p.early_term, k_from, k_to, &C, &T,      \
                                   no_shading, (float4)(0.0f)))
      int k_lim = HELIO_PREINTEGRATE ? k_end : k_hi;
      if (!p.tubes_on && p.volume_on && !p.skip_empty) DOME_MARCH(k, k_lim);
      // (A pre-integrated block with no lattice sample inside still has segment k, from its
      // entry to its exit.)
      if (!p.tubes_on && p.volume_on && p.skip_empty && (HELIO_PREINTEGRATE ? k <= k_lim : k < k_lim)) {
        // The bricks in ray order (a 3D DDA with raymarch.cl's face times, crossing a cube of
        // bricks of one kind in one step where the reaches allow): a run of visible bricks is
        // one span, the samples of transparent ones are skipped, so the image is the same bit
        // for bit (a sample an ulp across a face stays within the brick's one-cell footprint
        // margin). The walk ends past the last sample or segment (t_lim) or at the block's edge.
        float t_lim = HELIO_PREINTEGRATE ? t_hi : fmin(t_stop, (float)p.k_clip * ds);
        float t = (float)k * ds;
        int b[3], nb[3] = {p.brick_n[0], p.brick_n[1], p.brick_n[2]};
        float t_next[3], inv_dc[3];
        for (int a = 0; a < 3; ++a) {
          // The brick of the first sample (an arithmetic shift floors; clamped for a point a
          // rounding error outside the block).
          b[a] = clamp(((int)helio_floor(oc[a] + t * dc[a] - (float)p.block_lo[a])) >> p.brick_shift, 0, nb[a] - 1);
          inv_dc[a] = 1.0f / dc[a];
          t_next[a] = bricks_exit(b[a], 0, p.brick_shift, p.block_lo[a], p.block_n[a], oc[a], dc[a], inv_dc[a]);
        }
        // The reaches of the ray's octant (brick_octant_reach): negative on the axes of the set bits.
        int plane = ((dc[0] < 0.0f ? 1 : 0) | (dc[1] < 0.0f ? 2 : 0) | (dc[2] < 0.0f ? 4 : 0)) * p.brick_plane;
        float t_in = t;  // the current brick's entry
        int open = -1;   // the first sample (segment) of the open visible run, -1 for none
        for (;;) {
          int flag = bricks[plane + b[0] + nb[0] * (b[1] + nb[1] * b[2])];
          int visible = !(flag & HELIO_BRICK_TRANSPARENT);
          if (visible && open < 0) {
            open = max(first_sample(t_in, ds), k);
          } else if (!visible && open >= 0) {
            alive = DOME_MARCH(open, min(max(first_sample(t_in, ds), open), k_lim));
            open = -1;
            if (!alive) break;
          }
          int stop;
          t_in = bricks_step(b, nb, flag, p.brick_plane, p.brick_shift, p.block_lo, p.block_n, oc, dc, inv_dc, t_lim,
                             t_next, &stop);
          if (stop) break;
        }
        if (alive && open >= 0) DOME_MARCH(open, k_lim);
      }
#undef DOME_MARCH
      int k_seg = k;  // pre-integrated with tubes: the first sample not composited yet
      // Tubes: a brick's bucket is searched when the ray enters the brick (its samples there are
      // contiguous) for the next event whose sample lies in it, and again after each event.
      TubeBrickFilter in_brick;
      in_brick.on = 1;
      in_brick.brick = -1;
      in_brick.shift = p.brick_shift;
      in_brick.blo = blo;
      in_brick.nbr = (int3)(p.brick_n[0], p.brick_n[1], p.brick_n[2]);
      for (int a = 0; a < 3; ++a) {
        in_brick.oc[a] = oc[a];
        in_brick.dc[a] = dc[a];
      }
      TubeEvent ev;
      int next_k = -1;
      uint i0 = 0, i1 = 0;
      // With tubes, the samples in runs: from k on, those in k's brick and before its next
      // event, marched as one span as without tubes; the events between runs, at their samples.
      while (p.tubes_on && alive && k < k_hi) {
        float t = (float)k * ds;
        int brick = helio_sample_brick(&in_brick, t);
        if (brick != in_brick.brick) {
          in_brick.brick = brick;
          i0 = tube_offsets[brick];
          i1 = tube_offsets[brick + 1];
          ev.t = -INFINITY;
          ev.id = 0;
          next_k = i0 < i1 ? helio_tube_event(p.eye, dw, tube_segs, tube_items, i0, i1, ds, k, k_hi, 0.0f,
                                              p.tube_per_t, p.tube_min, 0.0f, p.tube_px_per_t, ev.t, ev.id,
                                              &in_brick, &ev)
                           : -1;
        }
        while (next_k == k) {
          if (HELIO_PREINTEGRATE && p.volume_on) {
            alive = march_segments(field, blo, bn, oc, dc, ds, b0, t_hi, pi_table, pi_lut, pi_interval_log, norm,
                                   p.inv_ds0, p.early_term, k_seg, k, &b_next, &C, &T);
            k_seg = k;
            if (!alive) break;
          }
          float3 x = (float3)(oc[0] + t * dc[0], oc[1] + t * dc[1], oc[2] + t * dc[2]);
          alive = helio_composite_tube(
              &ev, helio_tube_rgb(p.tube_mono, p.tube_rgb, tube_lut, tube_norm, tube_strength, blo, bn, x), &C, &T);
          if (!alive) break;
          next_k = helio_tube_event(p.eye, dw, tube_segs, tube_items, i0, i1, ds, k, k_hi, 0.0f, p.tube_per_t,
                                    p.tube_min, 0.0f, p.tube_px_per_t, ev.t, ev.id, &in_brick, &ev);
        }
        if (!alive) break;
        int k_last = next_k > k ? min(next_k, k_hi) : k_hi;
        int k_run = k + 1;
        while (k_run < k_last && helio_sample_brick(&in_brick, (float)k_run * ds) == in_brick.brick) ++k_run;
        // Skipping: the run's samples all lie in its brick (by position, as its events' do), so
        // a transparent brick's are transparent and are left out.
        if (!HELIO_PREINTEGRATE && p.volume_on && !(p.skip_empty && (bricks[in_brick.brick] & HELIO_BRICK_TRANSPARENT)))
          alive = march_span(field, blo, bn, oc, dc, ds, lut, norm, p.early_term, k, k_run, &C, &T, no_shading,
                             (float4)(0.0f));
        k = k_run;
      }
      if (HELIO_PREINTEGRATE && p.tubes_on && p.volume_on && alive)
        march_segments(field, blo, bn, oc, dc, ds, b0, t_hi, pi_table, pi_lut, pi_interval_log, norm, p.inv_ds0,
                       p.early_term, k_seg, k_end, &b_next, &C, &T);
    }
  }
  out[gx + p.fw * gy] = (float4)(C, 1.0f - T);
  depth[gx + p.fw * gy] = entry;
}
