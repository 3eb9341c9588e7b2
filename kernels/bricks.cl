// Brick classification: a brick is transparent (flag HELIO_BRICK_TRANSPARENT, else 0) when
// every sample its cells can produce maps to LUT entries of alpha 0. The value range covers the trilinear footprint (the brick's
// cells plus one on each side, ghosts included) and ignores non-finite cells (those samples
// are skipped anyway). One LUT entry of margin on each side absorbs float rounding in the
// per-sample normalization, so skipping never changes a single bit of the image.
//
// The range is a min/max over a box, which separates by axis: first over the y and z footprint
// of a brick column, for 16 neighbouring cells of a row per work-item as one vector (PoCL keeps
// a per-work-item loop scalar, and a GPU reads the rows in long runs), then over x with the LUT
// test. Every cell is read about 1.56 times (10 x 10 rows per 8 x 8 for the overlap), against
// about 2 times, scalar and strided, for a loop over each brick's whole footprint, and the
// partial ranges are small: two planes, minima then maxima, of n.x + 2 values per brick row
// and layer. Requires cell_index (trilinear.cl), helio_normalize (lut.cl), march_params.h.

// The footprint of brick b along an axis of n cells: local cells lo .. hi inclusive.
inline int brick_lo(int b, int brick) { return b * brick - 1; }
inline int brick_hi(int b, int brick, int n) { return min((b + 1) * brick, n); }

// Where the ray leaves, along one axis, the bricks b - r .. b + r of the block (lo, n: its
// first cell and cell count on that axis; brick b alone for r = 0); INFINITY when it does not
// move along the axis. One expression for every step of the
// brick walk (raymarch.cl, dome.cl), so its times agree to the bit wherever they are compared.
__attribute__((always_inline)) inline float bricks_exit(int b, int r, int shift, int lo, int n, float oc, float dc,
                                                        float inv_dc) {
  if (dc == 0.0f) return INFINITY;
  int face = dc > 0.0f ? min((b + r + 1) << shift, n) : max((b - r) << shift, 0);
  return ((float)(lo + face) - oc) * inv_dc;
}

// A jump across the cube of q + 1 bricks a side that starts at brick b and extends the ray's
// way (its reach, brick_octant_reach): returns the time the ray leaves the cube, and moves b
// to the brick it enters there (across the exit face on the axes that reach it, from the
// position on the others, kept inside the cube, which the ray has not left; an ulp across a
// face stays within a brick's one-cell footprint margin), with that brick's exits in t_next.
// *stop when the cube's exit is not before t_end or the next brick lies beyond the block (b
// and t_next are then left part-way).
__attribute__((always_inline)) inline float bricks_jump(int b[3], const int nb[3], int q, int shift, const int lo[3],
                                                        const int n[3], const float oc[3], const float dc[3],
                                                        const float inv_dc[3], float t_end, float t_next[3],
                                                        int* stop) {
  float t_face[3];
  int far[3];  // the cube's last brick on each axis, within the block
  float t_cube = INFINITY;
  for (int a = 0; a < 3; ++a) {
    far[a] = clamp(b[a] + (dc[a] < 0.0f ? -q : q), 0, nb[a] - 1);
    t_face[a] = bricks_exit(far[a], 0, shift, lo[a], n[a], oc[a], dc[a], inv_dc[a]);
    t_cube = fmin(t_cube, t_face[a]);
  }
  *stop = !(t_cube < t_end);
  if (*stop) return t_cube;
  int outside = 0;
  for (int a = 0; a < 3; ++a) {
    int nxt;
    if (t_face[a] == t_cube) {
      nxt = far[a] + (dc[a] > 0.0f ? 1 : -1);
    } else {
      float x = oc[a] + t_cube * dc[a];
      nxt = clamp(((int)helio_floor(x - (float)lo[a])) >> shift, min(b[a], far[a]), max(b[a], far[a]));
    }
    outside = outside || nxt < 0 || nxt >= nb[a];
    b[a] = nxt;
  }
  *stop = outside;
  if (outside) return t_cube;
  for (int a = 0; a < 3; ++a) t_next[a] = bricks_exit(b[a], 0, shift, lo[a], n[a], oc[a], dc[a], inv_dc[a]);
  return t_cube;
}

// One step of the brick walk from brick b, whose byte is `flag`: across the cube of its kind
// that its reach gives (reaches: whether the bytes carry them), else into the neighbour across
// the nearest face. Returns the time the ray enters the next brick, moving b there with its
// exits in t_next; *stop when the walk ends first: the step would not start before t_end, or
// it leaves the block (t_end lies at or within rounding of the block's face there).
__attribute__((always_inline)) inline float bricks_step(int b[3], const int nb[3], int flag, int reaches, int shift,
                                                        const int lo[3], const int n[3], const float oc[3],
                                                        const float dc[3], const float inv_dc[3], float t_end,
                                                        float t_next[3], int* stop) {
  int q = reaches ? flag & HELIO_BRICK_RADIUS : 0;
  if (q > 0) return bricks_jump(b, nb, q, shift, lo, n, oc, dc, inv_dc, t_end, t_next, stop);
  float t_out = fmin(fmin(t_next[0], t_next[1]), t_next[2]);
  *stop = 1;
  if (!(t_out < t_end)) return t_out;
  int a = t_next[0] == t_out ? 0 : (t_next[1] == t_out ? 1 : 2);
  int nxt = b[a] + (dc[a] > 0.0f ? 1 : -1);
  if (nxt < 0 || nxt >= nb[a]) return t_out;
  *stop = 0;
  b[a] = nxt;
  t_next[a] = bricks_exit(nxt, 0, shift, lo[a], n[a], oc[a], dc[a], inv_dc[a]);
  return t_out;
}

// Pass 1: the range of the finite values over the y and z footprint of brick (by, bz), for the
// columns x .. x + 15 (x over [-1, n], ghosts included; fewer at the row's end). No finite cell
// gives (inf, -inf).
__kernel void brick_range_yz(__global const float* field, int nx, int ny, int nz, int brick,
                             __global float* range_yz) {
  int x = (int)get_global_id(0) * HELIO_RANGE_VEC, by = get_global_id(1), bz = get_global_id(2);
  int nby = (ny + brick - 1) / brick, nbz = (nz + brick - 1) / brick, sx = nx + 2;
  if (x >= sx || by >= nby || bz >= nbz) return;
  int3 n = (int3)(nx, ny, nz);
  int y0 = brick_lo(by, brick), y1 = brick_hi(by, brick, ny);
  int z0 = brick_lo(bz, brick), z1 = brick_hi(bz, brick, nz);
  int to = x + sx * (by + nby * bz), plane = sx * nby * nbz;
  if (x + HELIO_RANGE_VEC <= sx) {
    float16 vmin = (float16)(INFINITY), vmax = (float16)(-INFINITY);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y) {
        float16 v = vload16(0, field + cell_index((int3)(x - 1, y, z), n));
        int16 ok = isfinite(v);
        vmin = fmin(vmin, select((float16)(INFINITY), v, ok));
        vmax = fmax(vmax, select((float16)(-INFINITY), v, ok));
      }
    vstore16(vmin, 0, range_yz + to);
    vstore16(vmax, 0, range_yz + plane + to);
    return;
  }
  for (int i = 0; x + i < sx; ++i) {
    float vmin = INFINITY, vmax = -INFINITY;
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y) {
        float v = field[cell_index((int3)(x - 1 + i, y, z), n)];
        if (isfinite(v)) {
          vmin = fmin(vmin, v);
          vmax = fmax(vmax, v);
        }
      }
    range_yz[to + i] = vmin;
    range_yz[plane + to + i] = vmax;
  }
}

// Pass 2: range over the x footprint, then the LUT test.
__kernel void classify_bricks(__global const float* range_yz, int nx, int ny, int nz, int brick,
                              Normalization norm, __global const float4* lut,
                              __global uchar* transparent) {
  int bx = get_global_id(0), by = get_global_id(1), bz = get_global_id(2);
  int nbx = (nx + brick - 1) / brick, nby = (ny + brick - 1) / brick, nbz = (nz + brick - 1) / brick;
  if (bx >= nbx || by >= nby || bz >= nbz) return;
  float vmin = INFINITY, vmax = -INFINITY;
  int row = (nx + 2) * (by + nby * bz), plane = (nx + 2) * nby * nbz;
  for (int x = brick_lo(bx, brick); x <= brick_hi(bx, brick, nx); ++x) {
    vmin = fmin(vmin, range_yz[row + x + 1]);
    vmax = fmax(vmax, range_yz[plane + row + x + 1]);
  }
  uchar empty = HELIO_BRICK_TRANSPARENT;
  if (vmin <= vmax) {
    float t0 = helio_normalize(norm, vmin), t1 = helio_normalize(norm, vmax);
    if (t0 > t1) {
      float s = t0;
      t0 = t1;
      t1 = s;
    }
    int last = norm.n_lut - 1;
    int i0 = clamp((int)helio_floor(t0 * (float)last), 0, last - 1) - 1;
    int i1 = clamp((int)helio_floor(t1 * (float)last), 0, last - 1) + 2;
    i0 = max(i0, 0);
    i1 = min(i1, last);
    for (int i = i0; i <= i1; ++i)
      if (lut[i].w > 0.0f) {
        empty = 0;
        break;
      }
  }
  transparent[bx + nbx * (by + nby * bz)] = empty;
}
