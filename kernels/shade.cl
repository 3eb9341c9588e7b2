// Headlight shading of a volume sample (the shaded build of raymarch.cl, -DHELIO_SHADE=1; the
// double reference is tests/reference/volume_reference.cpp). The gradient is the central
// difference of the trilinear field half a cell either side on each axis, so it reads only
// the block's cells and its one ghost layer (a sample lies in [lo, lo + n) of its block) and
// every decomposition computes it alike. The light comes from the eye along the ray, so the
// half vector is the light: with c = |G . d| / |G| (two-sided, world units),
//   rgb' = min(1, rgb (ambient + diffuse c) + specular c^shininess).
// A zero or non-finite gradient (a flat or broken neighbourhood) counts as facing the light.
// A sample that rounding put an ulp outside its block (or on its upper face) is moved just
// inside first: its half-cell reads would otherwise reach past the ghost layer, where the
// clamped index reads the wrong cells. The march lights a chunk of samples at a time
// (shade_chunk, march_span.cl).
inline float helio_inside(float x, int lo, int n) {
  return clamp(x, (float)lo, nextafter((float)(lo + n), -INFINITY));
}

// How much a sample faces the light, c in [0, 1], from its gradient (gx, gy, gz: per cell
// along each axis), in scalars so that a loop over a chunk's samples vectorizes.
__attribute__((always_inline)) inline float helio_facing(float gx, float gy, float gz, const float dc[3],
                                                         const float inv_h[3]) {
  // World gradient: per cell times cells per world unit, scaled by its largest component
  // before squaring (only its direction counts, and a field in cgs units would overflow or
  // underflow the squares), against the world direction d = dc / inv_h.
  float wx = gx * inv_h[0], wy = gy * inv_h[1], wz = gz * inv_h[2];
  float m = fmax(fabs(wx), fmax(fabs(wy), fabs(wz)));
  int lit = m > 0.0f && isfinite(m);
  wx /= m;
  wy /= m;
  wz /= m;
  float along = wx * (dc[0] / inv_h[0]) + wy * (dc[1] / inv_h[1]) + wz * (dc[2] / inv_h[2]);
  return lit ? fmin(1.0f, fabs(along) / sqrt(wx * wx + wy * wy + wz * wz)) : 1.0f;
}

// c^n for a whole exponent 1 <= n <= 255 by squaring, unrolled over n's bits so that a loop
// over samples vectorizes (PoCL's pow, and its exp2 and log2, stay scalar calls there).
__attribute__((always_inline)) inline float helio_powi(float c, int n) {
  float r = 1.0f;
#pragma unroll
  for (int bit = 0; bit < 8; ++bit) {
    r = (n >> bit) & 1 ? r * c : r;
    c *= c;
  }
  return r;
}
