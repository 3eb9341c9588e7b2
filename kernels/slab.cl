// Ray against axis-aligned box on face coordinates, and the first lattice sample of an
// interval: the float mirror of sim_side/geometry/ray_box.cpp. Every block calls these with the same
// shared face coordinates, so neighbours get bit-identical times at a shared face and each
// lattice sample t_k = k * ds falls in exactly one block's half-open [t_enter, t_exit).
// Include after `#pragma OPENCL FP_CONTRACT OFF` so no call site fuses differently.

// One axis of the half-open slab test: a zero direction gives no time bound and keeps the
// ray when lo <= o < hi.
inline int slab_axis(float o, float d, float lo, float hi, float* t0, float* t1) {
  if (d == 0.0f) return o >= lo && o < hi;
  float ta = (lo - o) / d;
  float tb = (hi - o) / d;
  if (ta > tb) {
    float s = ta;
    ta = tb;
    tb = s;
  }
  if (ta > *t0) *t0 = ta;
  if (tb < *t1) *t1 = tb;
  return 1;
}

// [t0, t1) of the ray in the box [lo, hi], t >= 0; 0 when missed.
inline int slab(const float o[3], const float d[3], const float lo[3], const float hi[3],
                float* t0, float* t1) {
  *t0 = 0.0f;
  *t1 = INFINITY;
  for (int a = 0; a < 3; ++a)
    if (!slab_axis(o[a], d[a], lo[a], hi[a], t0, t1)) return 0;
  return *t1 > *t0;
}

// First k >= 0 with k * ds >= t, decided by the product itself (as sample_range on the host).
inline int first_sample(float t, float ds) {
  float q = ceil(t / ds);
  int k = q > 0.0f ? (int)q : 0;
  while (k > 0 && (float)(k - 1) * ds >= t) --k;
  while ((float)k * ds < t) ++k;
  return k;
}
