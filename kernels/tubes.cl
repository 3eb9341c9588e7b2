// Field-line tubes tested inside the ray-march (raymarch.cl; sim_side/render/volume_tubes.hpp is the
// definition and the host side).
//
// A tube is a line's segments grown by a radius R. Each line gives a ray one event per local
// minimum of the ray's distance to its segments (a segment whose two neighbours are no
// nearer): so consecutive segments neither double a silhouette nor leave beads at the joints.
// An event within R + half a pixel covers the pixel by the distance to the silhouette, is
// shaded by the surface where the ray enters the tube, and lies at the closest approach t: it
// belongs to the lattice sample k = round(t / ds) there, so it is owned by the one block that
// owns that sample, exactly like a volume sample, and is composited in (t, segment) order.
// Segments are bucketed by the block's bricks: a brick's bucket lists every segment that can
// have an event in the window of a sample inside it, so the march tests only that bucket.
// A segment is four float4: a (w = 1: a previous segment exists), b (w = 1: a next one), the
// previous segment's start and the next one's end.
// Include after lut.cl and trilinear.cl.

// Closest approach of the ray o + t d (|d| = 1, t >= 0) to the segment a + s (b - a),
// s in [0, 1]: returns the squared distance, *t the ray parameter, *s_out the segment's.
inline float helio_ray_segment_dist2(const float o[3], const float d[3], float4 a, float4 b, float* t,
                                     float* s_out) {
  float u[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
  float w[3] = {o[0] - a.x, o[1] - a.y, o[2] - a.z};
  float uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  float du = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
  float dw = d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
  float uw = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  float denom = uu - du * du;
  float s = denom > 1e-6f * uu ? (uw - du * dw) / denom : 0.0f;  // parallel: either end
  s = clamp(s, 0.0f, 1.0f);
  float tt = s * du - dw;
  if (tt < 0.0f) {
    tt = 0.0f;
    s = uu > 0.0f ? clamp(uw / uu, 0.0f, 1.0f) : 0.0f;
  }
  float r[3];
  for (int i = 0; i < 3; ++i) r[i] = w[i] + tt * d[i] - s * u[i];
  *t = tt;
  *s_out = s;
  return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
}

inline float3 helio_unit(float3 v) {
  float l = length(v);
  return l > 0.0f ? v / l : v;
}

// The headlight term n . (-d) where the ray enters the tube of radius r about the segment
// (segs[4 id ..]) whose closest approach (within r) is at tc, s. The tube's axis there runs
// through that closest point along the line's tangent, blended from the joints' tangents (the
// mean of the two segments' directions) as s goes from 0 to 1, so the shading is continuous
// along a line and across its joints. A line's rounded end is shaded as that cylinder too: a
// ball's normal would face the headlight and leave a bright speck at every end. Solved about
// the closest approach point, whose offsets are small, so the float terms do not cancel.
inline float helio_tube_facing(const float o[3], const float d[3], __global const float4* seg, float r, float tc,
                               float s) {
  float4 a = seg[0], b = seg[1];
  float3 pa = a.xyz, pb = b.xyz;
  float3 dir = (float3)(d[0], d[1], d[2]);
  float3 u = helio_unit(pb - pa);
  float3 c = pa + s * (pb - pa);
  float3 w = (float3)(o[0], o[1], o[2]) + tc * dir - c;
  float3 ta = a.w != 0.0f ? helio_unit(helio_unit(pa - seg[2].xyz) + u) : u;
  float3 tb = b.w != 0.0f ? helio_unit(u + helio_unit(seg[3].xyz - pb)) : u;
  float3 ax = helio_unit(ta + s * (tb - ta));
  float3 n = w - dot(w, ax) * ax;
  float3 dp = dir - dot(dir, ax) * ax;
  float qa = dot(dp, dp), qb = dot(n, dp), qc = dot(n, n) - r * r;
  float h = qb * qb - qa * qc;
  float dt = qa > 1e-12f && h >= 0.0f ? (-qb - sqrt(h)) / qa : 0.0f;
  float3 ne = n + dt * dp;
  float nn = length(ne);
  return nn > 0.0f ? clamp(-dot(ne, dir) / nn, 0.0f, 1.0f) : 1.0f;
}

typedef struct {
  float t;      // the event's depth
  uint id;      // its segment: the block's index, in the lines' global order (ties break alike)
  float alpha;  // pixel coverage
  float shade;  // 0.45 + 0.55 n . (-d)
} TubeEvent;

// The first tube event after (after_t, after_id) in (t, id) order among the bucket's segments
// items[i0 .. i1) whose sample lies in [k_lo, k_hi) (and, with in_brick.on, in that brick).
// Returns that sample's k, or -1.
typedef struct {
  int on;          // 0: any sample in [k_lo, k_hi)
  int brick;       // the brick (x fastest) the sample must lie in
  int shift;       // cells per brick edge = 1 << shift
  int3 blo, nbr;   // the block's first cell, bricks per axis
  float oc[3], dc[3];  // the ray in code coordinates
} TubeBrickFilter;

inline int helio_sample_brick(const TubeBrickFilter* f, float t) {
  float3 x = (float3)(f->oc[0] + t * f->dc[0], f->oc[1] + t * f->dc[1], f->oc[2] + t * f->dc[2]);
  int3 bi = clamp(convert_int3(floor(x - convert_float3(f->blo))) >> f->shift, (int3)(0), f->nbr - 1);
  return bi.x + f->nbr.x * (bi.y + f->nbr.y * bi.z);
}

inline int helio_tube_event(const float o[3], const float d[3], __global const float4* segs,
                            __global const uint* items, uint i0, uint i1, float ds, int k_lo, int k_hi,
                            float radius, float radius_per_t, float min_radius, float px0, float px_per_t,
                            float after_t, uint after_id, const TubeBrickFilter* in_brick, TubeEvent* ev) {
  int best_k = -1;
  ev->t = INFINITY;
  for (uint it = i0; it < i1; ++it) {
    uint id = items[it];
    float4 a = segs[4 * id], b = segs[4 * id + 1];
    float tc, sc;
    float d2 = helio_ray_segment_dist2(o, d, a, b, &tc, &sc);
    float r = fmax(min_radius, radius + radius_per_t * tc);
    float pw = fmax(px0 + px_per_t * tc, 1e-20f);  // the eye on the axis: no division by 0
    float reach = r + 0.5f * pw;
    if (!(d2 <= reach * reach)) continue;
    // A local minimum along the line only (the earlier segment keeps a tie).
    float tn, sn;
    if (a.w != 0.0f && helio_ray_segment_dist2(o, d, segs[4 * id + 2], a, &tn, &sn) <= d2) continue;
    if (b.w != 0.0f && helio_ray_segment_dist2(o, d, b, segs[4 * id + 3], &tn, &sn) < d2) continue;
    float dist = sqrt(d2);
    float t = tc;
    if (!(t > after_t || (t == after_t && id > after_id))) continue;
    if (!(t < ev->t)) continue;  // the first segment keeps a tie
    int k = (int)helio_floor(t / ds + 0.5f);
    if (k < k_lo || k >= k_hi) continue;
    if (in_brick->on && helio_sample_brick(in_brick, (float)k * ds) != in_brick->brick) continue;
    best_k = k;
    ev->t = t;
    ev->id = id;
    ev->alpha = clamp(0.5f + (r - dist) / pw, 0.0f, 1.0f);
    ev->shade = 0.45f + 0.55f * (dist < r ? helio_tube_facing(o, d, segs + 4 * id, r, tc, sc) : 0.0f);
  }
  return best_k;
}

// The event's colour, from its sample at code point x: the line colormap at the fine |field|
// there (inside the block, so every decomposition reads the same value), or the one colour.
inline float3 helio_tube_rgb(int mono, const float mono_rgb[3], __global const float4* lut, Normalization norm,
                             __global const float* strength, int3 blo, int3 bn, float3 x) {
  if (mono) return (float3)(mono_rgb[0], mono_rgb[1], mono_rgb[2]);
  return helio_lookup(lut, norm.n_lut, helio_normalize(norm, trilinear(strength, blo, bn, x))).xyz;
}

// Composites the event over (C, T), front to back (T the transmittance, as march_span
// carries it); returns 0 when it is opaque (the ray ends).
inline int helio_composite_tube(const TubeEvent* ev, float3 rgb, float3* C, float* T) {
  float w = *T * ev->alpha;
  *C += w * ev->shade * rgb;
  if (ev->alpha >= 1.0f) {
    *T = 0.0f;
    return 0;
  }
  *T *= 1.0f - ev->alpha;
  return 1;
}
