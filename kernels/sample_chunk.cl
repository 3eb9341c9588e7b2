// The field at the samples of a chunk of a ray, computed together (shared by the point and
// pre-integrated marches, march_span.cl and segments.cl). Include after trilinear.cl.

// Samples computed together before they are composited.
#ifndef HELIO_MARCH_CHUNK
#define HELIO_MARCH_CHUNK 32
#endif

// The trilinear mixes of m cells (storage indices of their lower corners, and weights): the
// eight corners of each are read in a loop the compiler does not vectorize, each pair along x
// as one 8-byte load, because gathers cost more than the loads they replace (PoCL on AMD EPYC;
// docs/PERFORMANCE.md); the mixes then run on vector lanes.
__attribute__((always_inline)) inline void trilinear_corners(__global const float* field, int3 bn, const int* cell,
                                                             const float* wx, const float* wy, const float* wz,
                                                             int m, float* v) {
  int sy = bn.x + 2, sz = sy * (bn.y + 2);
  float q[HELIO_MARCH_CHUNK][8];
#pragma clang loop vectorize(disable)
  for (int j = 0; j < m; ++j) {
    int b = cell[j];
    vstore2(vload2(0, field + b), 0, &q[j][0]);
    vstore2(vload2(0, field + b + sy), 0, &q[j][2]);
    vstore2(vload2(0, field + b + sz), 0, &q[j][4]);
    vstore2(vload2(0, field + b + sz + sy), 0, &q[j][6]);
  }
  for (int j = 0; j < m; ++j)
    v[j] = trilinear_mix(q[j][0], q[j][1], q[j][2], q[j][3], q[j][4], q[j][5], q[j][6], q[j][7], wx[j], wy[j], wz[j]);
}

// trilinear_at at oc + t[j] dc, j < m <= HELIO_MARCH_CHUNK, into v[j]: the same operations in
// loops of their own, the cells and weights on vector lanes.
__attribute__((always_inline)) inline void trilinear_chunk(__global const float* field, int3 blo, int3 bn,
                                                           const float oc[3], const float dc[3], const float* t,
                                                           int m, float* v) {
  float wx[HELIO_MARCH_CHUNK], wy[HELIO_MARCH_CHUNK], wz[HELIO_MARCH_CHUNK];
  int cell[HELIO_MARCH_CHUNK];
  for (int j = 0; j < m; ++j)
    cell[j] = trilinear_cell(blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, oc[0] + t[j] * dc[0], oc[1] + t[j] * dc[1],
                             oc[2] + t[j] * dc[2], &wx[j], &wy[j], &wz[j]);
  trilinear_corners(field, bn, cell, wx, wy, wz, m, v);
}

// trilinear_at at the points (x[j], y[j], z[j]), j < m, the same way.
__attribute__((always_inline)) inline void trilinear_points(__global const float* field, int3 blo, int3 bn,
                                                            const float* x, const float* y, const float* z, int m,
                                                            float* v) {
  float wx[HELIO_MARCH_CHUNK], wy[HELIO_MARCH_CHUNK], wz[HELIO_MARCH_CHUNK];
  int cell[HELIO_MARCH_CHUNK];
  for (int j = 0; j < m; ++j)
    cell[j] = trilinear_cell(blo.x, blo.y, blo.z, bn.x, bn.y, bn.z, x[j], y[j], z[j], &wx[j], &wy[j], &wz[j]);
  trilinear_corners(field, bn, cell, wx, wy, wz, m, v);
}
