// Trilinear sampling of a block's cell-centred values (one ghost layer, x fastest), the same
// rule as the volume ray-march: the cell index and weights come from the global code
// coordinate, so every block holding the same cells computes the same value.

#include "floor.cl"

inline int cell_index(int3 i, int3 n) {
  // Local cell i in [-1, n] per axis; storage has one ghost layer. (The host refuses blocks
  // whose storage does not fit an int.)
  return (i.x + 1) + (n.x + 2) * ((i.y + 1) + (n.y + 2) * (i.z + 1));
}

inline float lerp1(float a, float b, float f) { return a * (1.0f - f) + b * f; }

// The cell of code point (x, y, z) (global code coordinates) of the block with first active
// cell lo and n active cells per axis: the storage index of its lower corner and the weights
// along each axis. Rounding can put x a few ulp outside the block; the ghost layer covers
// that. The clamp only guards memory.
__attribute__((always_inline)) inline int trilinear_cell(int lox, int loy, int loz, int nx, int ny, int nz, float x,
                                                         float y, float z, float* wx, float* wy, float* wz) {
  float gx = x - 0.5f, gy = y - 0.5f, gz = z - 0.5f;
  float flx = helio_floor(gx), fly = helio_floor(gy), flz = helio_floor(gz);
  int ix = clamp((int)flx - lox, -1, nx - 1);
  int iy = clamp((int)fly - loy, -1, ny - 1);
  int iz = clamp((int)flz - loz, -1, nz - 1);
  *wx = clamp(gx - flx, 0.0f, 1.0f);
  *wy = clamp(gy - fly, 0.0f, 1.0f);
  *wz = clamp(gz - flz, 0.0f, 1.0f);
  return (ix + 1) + (nx + 2) * ((iy + 1) + (ny + 2) * (iz + 1));  // cell_index, in scalars
}

// The trilinear mix of a cell's eight corners (c_xyz: the corner at +x, +y, +z when 1).
__attribute__((always_inline)) inline float trilinear_mix(float c000, float c100, float c010, float c110, float c001,
                                                          float c101, float c011, float c111, float wx, float wy,
                                                          float wz) {
  float c00 = lerp1(c000, c100, wx), c10 = lerp1(c010, c110, wx);
  float c01 = lerp1(c001, c101, wx), c11 = lerp1(c011, c111, wx);
  return lerp1(lerp1(c00, c10, wy), lerp1(c01, c11, wy), wz);
}

// Value at code point (x, y, z). A non-finite corner makes the result non-finite (Inf * 0 is
// NaN), which callers treat as a transparent sample. Scalar arithmetic only, so a loop over
// samples can be vectorized (the compiler widens scalars, not float3); trilinear() below is
// the same operations on vector arguments, bit for bit, and trilinear_chunk (sample_chunk.cl)
// the same operations with the corners read in a loop of their own.
__attribute__((always_inline)) inline float trilinear_at(__global const float* f, int lox, int loy, int loz, int nx, int ny, int nz,
                          float x, float y, float z) {
  float wx, wy, wz;
  int b = trilinear_cell(lox, loy, loz, nx, ny, nz, x, y, z, &wx, &wy, &wz);
  int sy = nx + 2, sz = sy * (ny + 2);
  return trilinear_mix(f[b], f[b + 1], f[b + sy], f[b + sy + 1], f[b + sz], f[b + sz + 1], f[b + sz + sy],
                       f[b + sz + sy + 1], wx, wy, wz);
}

__attribute__((always_inline)) inline float trilinear(__global const float* f, int3 lo, int3 n, float3 x) {
  return trilinear_at(f, lo.x, lo.y, lo.z, n.x, n.y, n.z, x.x, x.y, x.z);
}
