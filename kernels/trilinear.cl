// Trilinear sampling of a block's cell-centred values (one ghost layer, x fastest), the same
// rule as the volume ray-march: the cell index and weights come from the global code
// coordinate, so every block holding the same cells computes the same value.

inline int cell_index(int3 i, int3 n) {
  // Local cell i in [-1, n] per axis; storage has one ghost layer. (The host refuses blocks
  // whose storage does not fit an int.)
  return (i.x + 1) + (n.x + 2) * ((i.y + 1) + (n.y + 2) * (i.z + 1));
}

inline float lerp1(float a, float b, float f) { return a * (1.0f - f) + b * f; }

// Value at code point x (global code coordinates) of the block with first active cell lo and
// n active cells per axis. A non-finite corner makes the result non-finite (Inf * 0 is NaN),
// which callers treat as a transparent sample.
inline float trilinear(__global const float* f, int3 lo, int3 n, float3 x) {
  float3 g = x - 0.5f;
  float3 gl = floor(g);
  float3 w = g - gl;
  int3 i = convert_int3(gl) - lo;
  // Rounding can put x a few ulp outside the block; the ghost layer covers that. The clamp
  // only guards memory.
  i = clamp(i, (int3)(-1), n - 1);
  w = clamp(w, 0.0f, 1.0f);
  int sy = n.x + 2, sz = sy * (n.y + 2);
  int b = cell_index(i, n);
  float c000 = f[b], c100 = f[b + 1], c010 = f[b + sy], c110 = f[b + sy + 1];
  float c001 = f[b + sz], c101 = f[b + sz + 1], c011 = f[b + sz + sy], c111 = f[b + sz + sy + 1];
  float c00 = lerp1(c000, c100, w.x), c10 = lerp1(c010, c110, w.x);
  float c01 = lerp1(c001, c101, w.x), c11 = lerp1(c011, c111, w.x);
  return lerp1(lerp1(c00, c10, w.y), lerp1(c01, c11, w.y), w.z);
}
