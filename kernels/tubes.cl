// Field-line tubes tested inside the ray-march (raymarch.cl; sim_side/render/volume_tubes.hpp is the
// definition and the host side).
//
// A ray hits the tube of segment [a, b] when its closest approach to the segment's axis is
// within the tube radius R(t) there (t the ray parameter of that approach). The hit belongs to
// the lattice sample k = round(t / ds), whose window [t_k - ds/2, t_k + ds/2) holds t, so it is
// owned by the one block that owns that sample, exactly like a volume sample.
// Segments are bucketed by the block's bricks: a brick's bucket lists every segment that can
// hit the window of a sample inside it, so the march tests only the current brick's bucket.

// Closest approach of the ray o + t d (|d| = 1, t >= 0) to the segment a + s (b - a),
// s in [0, 1]: returns the squared distance, *t the ray parameter.
inline float helio_ray_segment_dist2(const float o[3], const float d[3], float4 a, float4 b, float* t) {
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
  return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
}

// The earliest tube hit among the bucket's segments items[i0 .. i1) whose sample lies in
// [k_lo, k_hi). Returns that sample's k, or -1; *q = distance / radius at the hit (shading).
// The first segment wins a tie, and buckets list segments in one global order, so every
// decomposition picks the same one.
inline int helio_tube_hit(const float o[3], const float d[3], __global const float4* segs,
                          __global const uint* items, uint i0, uint i1, float ds, int k_lo, int k_hi,
                          float radius, float radius_per_t, float min_radius, float* q) {
  float best_t = INFINITY;
  int best_k = -1;
  for (uint it = i0; it < i1; ++it) {
    uint id = items[it];
    float t;
    float d2 = helio_ray_segment_dist2(o, d, segs[2 * id], segs[2 * id + 1], &t);
    float r = fmax(min_radius, radius + radius_per_t * t);
    if (!(d2 <= r * r) || !(t < best_t)) continue;
    int k = (int)floor(t / ds + 0.5f);
    if (k < k_lo || k >= k_hi) continue;
    best_t = t;
    best_k = k;
    *q = sqrt(d2) / r;
  }
  return best_k;
}
