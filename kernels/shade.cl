// Headlight shading of a volume sample (the shaded build of raymarch.cl, -DHELIO_SHADE=1; the
// double reference is tests/reference/volume_reference.cpp). The gradient is the central
// difference of the trilinear field half a cell either side on each axis, so it reads only
// the block's cells and its one ghost layer (a sample lies in [lo, lo + n) of its block) and
// every decomposition computes it alike. The light comes from the eye along the ray, so the
// half vector is the light: with c = |G . d| / |G| (two-sided, world units),
//   rgb' = min(1, rgb (ambient + diffuse c) + specular c^shininess).
// A zero or non-finite gradient (a flat or broken neighbourhood) counts as facing the light.
__attribute__((always_inline)) inline float3 helio_shade(__global const float* f, int3 blo, int3 bn, float x,
                                                         float y, float z, const float dc[3], const float inv_h[3],
                                                         float ambient, float diffuse, float specular,
                                                         float shininess, float3 rgb) {
  float gx = trilinear_at(f, blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, x + 0.5f, y, z) -
             trilinear_at(f, blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, x - 0.5f, y, z);
  float gy = trilinear_at(f, blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, x, y + 0.5f, z) -
             trilinear_at(f, blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, x, y - 0.5f, z);
  float gz = trilinear_at(f, blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, x, y, z + 0.5f) -
             trilinear_at(f, blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, x, y, z - 0.5f);
  // World gradient: per cell times cells per world unit. The code direction dc is d * inv_h,
  // so G . d = sum g_a inv_h_a d_a = sum g_a dc_a.
  float wx = gx * inv_h[0], wy = gy * inv_h[1], wz = gz * inv_h[2];
  float g2 = wx * wx + wy * wy + wz * wz;
  float c = 1.0f;
  if (g2 > 0.0f && isfinite(g2)) c = fmin(1.0f, fabs(gx * dc[0] + gy * dc[1] + gz * dc[2]) / sqrt(g2));
  float k = ambient + diffuse * c;
  float s = specular * pow(c, shininess);
  return fmin((float3)(1.0f), rgb * k + (float3)(s));
}
