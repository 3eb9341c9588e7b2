#include "sim_side/render/brick_classification.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace helio {

BrickClassifier make_brick_classifier(const cl::Program& program) {
  BrickClassifier c;
  c.range_yz = cl::Kernel(program, "brick_range_yz");
  c.classify = cl::Kernel(program, "classify_bricks");
  return c;
}

void enqueue_brick_classification(OpenClRuntime& rt, BrickClassifier& c, const cl::Buffer& field,
                                  std::array<int, 3> n, int brick, const kernel_abi::Normalization& norm,
                                  const cl::Buffer& lut, const cl::Buffer& transparent) {
  std::array<std::size_t, 3> nb{};
  for (int a = 0; a < 3; ++a) nb[a] = static_cast<std::size_t>((n[a] + brick - 1) / brick);
  const std::size_t sx = static_cast<std::size_t>(n[0]) + 2;
  constexpr std::size_t kRange = 2 * sizeof(float);  // a minimum and a maximum
  cl::Buffer& byz = grow(rt, c.range_yz_buf, sx * nb[1] * nb[2] * kRange, CL_MEM_READ_WRITE);
  c.range_yz.setArg(0, field);
  for (int a = 0; a < 3; ++a) c.range_yz.setArg(1 + a, static_cast<cl_int>(n[a]));
  c.range_yz.setArg(4, static_cast<cl_int>(brick));
  c.range_yz.setArg(5, byz);
  constexpr std::size_t kVec = HELIO_RANGE_VEC;
  const std::size_t gx = (sx + kVec - 1) / kVec;  // work-items per row, kVec cells each
  rt.queue.enqueueNDRangeKernel(c.range_yz, cl::NullRange, cl::NDRange(gx, nb[1], nb[2]));
  c.classify.setArg(0, byz);
  for (int a = 0; a < 3; ++a) c.classify.setArg(1 + a, static_cast<cl_int>(n[a]));
  c.classify.setArg(4, static_cast<cl_int>(brick));
  c.classify.setArg(5, sizeof(norm), &norm);
  c.classify.setArg(6, lut);
  c.classify.setArg(7, transparent);
  rt.queue.enqueueNDRangeKernel(c.classify, cl::NullRange, cl::NDRange(nb[0], nb[1], nb[2]));
}

namespace {

// The LUT entries a sample of a value in [lo, hi] can interpolate (its entry and the next),
// with `margin` more on each side for rounding, clipped to the table (of 2 entries or more).
std::pair<int, int> lut_entries(double lo, double hi, std::size_t n_lut, const ValueNormalization& norm, int margin) {
  double t0 = normalize(norm, lo), t1 = normalize(norm, hi);
  if (t0 > t1) std::swap(t0, t1);
  const int last = static_cast<int>(n_lut) - 1;
  const auto entry = [&](double t) { return std::clamp(static_cast<int>(std::floor(t * last)), 0, last - 1); };
  return {std::max(entry(t0) - margin, 0), std::min(entry(t1) + 1 + margin, last)};
}

// Whether a brick whose footprint holds finite values in [lo, hi] (none: lo > hi) can only give
// samples of alpha 0, with bricks.cl's margin of one entry.
bool footprint_transparent(float lo, float hi, std::span<const Rgba> lut, const ValueNormalization& norm) {
  if (!(lo <= hi)) return true;
  const auto [i0, i1] = lut_entries(lo, hi, lut.size(), norm, 1);
  for (int i = i0; i <= i1; ++i)
    if (lut[static_cast<std::size_t>(i)].a > 0.0f) return false;
  return true;
}

// Eight floats as one value (GCC's vector extension: 256-bit lanes in the AVX2 build, two
// 128-bit halves in the baseline one), and the same width of int masks. Written out where
// used, not in helpers: a function taking or returning one has no AVX-independent ABI.
using F8 = float __attribute__((vector_size(32)));
using I8 = int __attribute__((vector_size(32)));

// Folds the nr consecutive storage rows of one brick row's y footprint in one plane (rows:
// the first; row_len cells each) into the accumulators of the NZ brick layers whose z
// footprints hold the plane (minima of the finite values into lo[z], maxima into hi[z]), and
// returns whether any of the rows' cells is not finite. Strips of 16 cells run down the rows
// with their minima and maxima in registers, so the accumulators are read and written once
// per strip rather than once per row (storing them for every row bounded the pass); each row
// of a strip asks for the cells `ahead` floats on (clipped at `last`, the block's last cell).
template <int NZ>
[[gnu::always_inline]] inline bool fold_footprint(const float* __restrict rows, std::size_t row_len, int nr,
                                                  std::size_t ahead, const float* last, float* const* lo,
                                                  float* const* hi) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  constexpr float kMax = std::numeric_limits<float>::max();
  const F8 inf = F8{} + kInf, ninf = F8{} - kInf, fmax = F8{} + kMax;
  const I8 abs_bits = I8{} + 0x7fffffff;
  I8 bad{};
  std::size_t i = 0;
  for (; i + 16 <= row_len; i += 16) {
    F8 l0 = inf, l1 = inf, h0 = ninf, h1 = ninf;
    const float* p = rows + i;
    for (int r = 0; r < nr; ++r, p += row_len) {
      __builtin_prefetch(p + std::min(ahead, static_cast<std::size_t>(last - p)));
      F8 v0, v1;
      std::memcpy(&v0, p, sizeof v0);
      std::memcpy(&v1, p + 8, sizeof v1);
      const I8 ok0 = reinterpret_cast<F8>(reinterpret_cast<I8>(v0) & abs_bits) <= fmax;  // false: NaN, Inf
      const I8 ok1 = reinterpret_cast<F8>(reinterpret_cast<I8>(v1) & abs_bits) <= fmax;
      const F8 a0 = ok0 ? v0 : inf, b0 = ok0 ? v0 : ninf, a1 = ok1 ? v1 : inf, b1 = ok1 ? v1 : ninf;
      // a < b ? a : b is x86's minps (and > maxps); none of these lanes is NaN.
      l0 = a0 < l0 ? a0 : l0, h0 = b0 > h0 ? b0 : h0;
      l1 = a1 < l1 ? a1 : l1, h1 = b1 > h1 ? b1 : h1;
      bad |= ~(ok0 & ok1);
    }
    for (int z = 0; z < NZ; ++z) {
      F8 acc[4];
      std::memcpy(&acc[0], lo[z] + i, sizeof acc[0]);
      std::memcpy(&acc[1], lo[z] + i + 8, sizeof acc[1]);
      std::memcpy(&acc[2], hi[z] + i, sizeof acc[2]);
      std::memcpy(&acc[3], hi[z] + i + 8, sizeof acc[3]);
      acc[0] = l0 < acc[0] ? l0 : acc[0], acc[1] = l1 < acc[1] ? l1 : acc[1];
      acc[2] = h0 > acc[2] ? h0 : acc[2], acc[3] = h1 > acc[3] ? h1 : acc[3];
      std::memcpy(lo[z] + i, &acc[0], sizeof acc[0]);
      std::memcpy(lo[z] + i + 8, &acc[1], sizeof acc[1]);
      std::memcpy(hi[z] + i, &acc[2], sizeof acc[2]);
      std::memcpy(hi[z] + i + 8, &acc[3], sizeof acc[3]);
    }
  }
  int any_bad = 0;
  for (int t = 0; t < 8; ++t) any_bad |= bad[t];
  for (; i < row_len; ++i) {  // the last cells of the row, one by one
    float l = kInf, h = -kInf;
    for (int r = 0; r < nr; ++r) {
      const float v = rows[row_len * static_cast<std::size_t>(r) + i];
      const bool ok = std::fabs(v) <= kMax;
      l = std::min(l, ok ? v : kInf), h = std::max(h, ok ? v : -kInf);
      any_bad |= ok ? 0 : 1;
    }
    for (int z = 0; z < NZ; ++z) lo[z][i] = std::min(lo[z][i], l), hi[z][i] = std::max(hi[z][i], h);
  }
  return any_bad != 0;
}

// The bricks of layers bz0 .. bz1 - 1 (their flags into `flags`), and the scan of the storage
// rows k0 .. k1 - 1 (each row counted by one slab), the block's range from these bricks.
// Built for AVX2 beside the baseline, picked at load time where the CPU has it: its lanes
// fold a strip in half the instructions.
__attribute__((target_clones("avx2", "default"))) BlockScan classify_slab(
    const ScalarBlock& block, int brick, std::span<const Rgba> lut, const ValueNormalization& norm, int bz0, int bz1,
    std::int64_t k0, std::int64_t k1, std::uint8_t* flags) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  constexpr float kMax = std::numeric_limits<float>::max();
  const auto e = block.extent();  // n + 2 per axis: one ghost layer (a volume block is 3D)
  const int n[3] = {static_cast<int>(block.box.n[0]), static_cast<int>(block.box.n[1]), static_cast<int>(block.box.n[2])};
  const int nb[3] = {(n[0] + brick - 1) / brick, (n[1] + brick - 1) / brick, (n[2] + brick - 1) / brick};
  const std::size_t row_len = static_cast<std::size_t>(e[0]);
  // First the ranges over the y and z footprints of every brick row (by, bz), cell by cell
  // along x: plane by plane, the rows of each brick row's y footprint are folded together
  // (fold_footprint; the two rows shared with the next brick row are read again, from cache)
  // into the one or two brick layers whose z footprints hold the plane. A layer's footprint
  // overlaps only the next one's, so two layers of accumulators (slot bz % 2) are live at a
  // time: a layer is finished along x as soon as its footprint's last plane is in.
  const std::size_t slot_len = row_len * nb[1];
  std::vector<float> acc_lo(2 * slot_len, kInf), acc_hi(2 * slot_len, -kInf);
  BlockScan scan;
  // Along x, over each brick's footprint of storage cells bx * brick .. bx * brick + brick + 1
  // (clipped to the row), and the LUT test; then the slot is cleared for layer bz + 2. Every
  // cell lies in some brick's footprint, so the bricks' ranges also give the block's.
  const auto finish_layer = [&](int bz) {
    float* lo_slot = acc_lo.data() + (bz % 2) * slot_len;
    float* hi_slot = acc_hi.data() + (bz % 2) * slot_len;
    for (int by = 0; by < nb[1]; ++by) {
      const float* lo = lo_slot + row_len * by;
      const float* hi = hi_slot + row_len * by;
      for (int bx = 0; bx < nb[0]; ++bx) {
        float l = kInf, h = -kInf;
        const std::size_t i0 = static_cast<std::size_t>(bx) * brick;
        const std::size_t i1 = std::min(i0 + brick + 2, row_len);
        for (std::size_t i = i0; i < i1; ++i) l = std::min(l, lo[i]), h = std::max(h, hi[i]);
        scan.lo = std::min(scan.lo, l);
        scan.hi = std::max(scan.hi, h);
        flags[bx + nb[0] * (by + static_cast<std::size_t>(nb[1]) * bz)] =
            footprint_transparent(l, h, lut, norm) ? HELIO_BRICK_TRANSPARENT : 0;
      }
    }
    std::fill(lo_slot, lo_slot + slot_len, kInf);
    std::fill(hi_slot, hi_slot + slot_len, -kInf);
  };
  // The storage rows of layer bz's footprint: local cells bz * brick - 1 .. (bz + 1) * brick
  // (clipped), storage rows one more.
  const auto last_row = [&](int bz) { return std::min<std::int64_t>(static_cast<std::int64_t>(bz) * brick + brick + 1, e[2] - 1); };
  const std::int64_t r0 = static_cast<std::int64_t>(bz0) * brick;
  const std::int64_t r1 = last_row(bz1 - 1) + 1;
  // Each footprint's rows are read strip by strip, which the hardware prefetcher does not
  // follow: the rows two brick rows ahead are asked for while these are folded.
  const std::size_t ahead = row_len * 2 * static_cast<std::size_t>(brick);
  const float* last = block.data.data() + (block.data.size() - 1);
  for (std::int64_t k = r0; k < r1; ++k) {
    const int z = static_cast<int>(k);
    const int lz0 = std::max(z >= 2 ? (z - 2) / brick : 0, bz0), lz1 = std::min(bz1 - 1, z / brick);
    const bool counted = k >= k0 && k < k1 && k >= 1 && k < e[2] - 1;  // this slab's, active
    for (int by = 0; by < nb[1]; ++by) {
      // Brick row by's footprint: storage rows by * brick .. by * brick + brick + 1 (clipped).
      const std::int64_t j0 = static_cast<std::int64_t>(by) * brick;
      const std::int64_t j1 = std::min<std::int64_t>(j0 + brick + 1, e[1] - 1);
      const float* rows = block.data.data() + row_len * static_cast<std::size_t>(j0 + e[1] * k);
      const int nr = static_cast<int>(j1 - j0 + 1);
      float* lo[2];
      float* hi[2];
      int targets = 0;
      for (int bz = lz0; bz <= lz1; ++bz) {
        const std::size_t at = (bz % 2) * slot_len + row_len * by;
        lo[targets] = acc_lo.data() + at;
        hi[targets] = acc_hi.data() + at;
        ++targets;
      }
      bool bad = false;
      switch (targets) {  // 1 or 2 brick layers
        case 1: bad = fold_footprint<1>(rows, row_len, nr, ahead, last, lo, hi); break;
        case 2: bad = fold_footprint<2>(rows, row_len, nr, ahead, last, lo, hi); break;
        default: bad = fold_footprint<0>(rows, row_len, nr, ahead, last, lo, hi); break;  // none: count only
      }
      if (!bad || !counted) continue;
      // Rare: count the non-finite active cells of the rows this brick row owns (footprints
      // overlap by two rows; each row is counted by the first brick row that holds it).
      const std::int64_t own1 = by == nb[1] - 1 ? e[1] : j0 + brick;
      for (std::int64_t j = std::max<std::int64_t>(j0, 1); j < std::min<std::int64_t>(own1, e[1] - 1); ++j) {
        const float* row = block.data.data() + row_len * static_cast<std::size_t>(j + e[1] * k);
        for (std::size_t i = 1; i + 1 < row_len; ++i) scan.non_finite += std::fabs(row[i]) <= kMax ? 0 : 1;
      }
    }
    for (int bz = lz0; bz <= lz1; ++bz)
      if (k == last_row(bz)) finish_layer(bz);
  }
  return scan;
}

}  // namespace

int host_pass_threads(const OpenClRuntime& rt) {
  if (!rt.host_memory) return 1;
  return static_cast<int>(std::clamp<cl_uint>(rt.device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>(), 1, 16));
}

BlockScan scan_and_classify_bricks(const ScalarBlock& block, int brick, std::span<const Rgba> lut,
                                   const ValueNormalization& norm, std::vector<std::uint8_t>& flags, int threads) {
  const auto e = block.extent();
  const int nb[3] = {static_cast<int>((block.box.n[0] + brick - 1) / brick),
                     static_cast<int>((block.box.n[1] + brick - 1) / brick),
                     static_cast<int>((block.box.n[2] + brick - 1) / brick)};
  // A plane lies in the footprints of at most two brick layers (a row in two brick rows'),
  // which classify_slab's accumulators are sized for.
  if (brick < 2) throw std::invalid_argument("scan_and_classify_bricks: bricks of at least 2 cells");
  flags.resize(static_cast<std::size_t>(nb[0]) * nb[1] * nb[2]);
  if (flags.empty()) return BlockScan{};  // a block without cells: nothing to scan or flag
  // Slabs of whole brick layers; slab s counts the storage rows from its first layer's first
  // row up to the next slab's (the last to the end).
  const int slabs = std::clamp(threads, 1, nb[2]);
  return scan_in_parts(slabs, [&](int s) {
    const int bz0 = nb[2] * s / slabs, bz1 = nb[2] * (s + 1) / slabs;
    const std::int64_t k0 = s == 0 ? 0 : static_cast<std::int64_t>(bz0) * brick;
    const std::int64_t k1 = s == slabs - 1 ? e[2] : static_cast<std::int64_t>(bz1) * brick;
    return classify_slab(block, brick, lut, norm, bz0, bz1, k0, k1, flags.data());
  });
}

std::vector<std::uint8_t> brick_octant_reach(std::span<const std::uint8_t> flags, std::array<int, 3> nb,
                                             std::uint8_t octants) {
  constexpr int kCap = HELIO_BRICK_RADIUS + 1;  // cube sizes are capped here
  const int nx = nb[0], ny = nb[1], nz = nb[2];
  const std::size_t n = flags.size();
  const auto at = [&](int x, int y, int z) { return static_cast<std::size_t>(x) + nx * (y + static_cast<std::size_t>(ny) * z); };
  std::vector<std::uint8_t> out(n * HELIO_BRICK_OCTANTS);
  for (int o = 0; o < HELIO_BRICK_OCTANTS; ++o) {
    if (!(octants & (1u << o))) continue;
    const int sx = (o & 1) ? -1 : 1, sy = (o & 2) ? -1 : 1, sz = (o & 4) ? -1 : 1;
    std::uint8_t* plane = out.data() + static_cast<std::size_t>(o) * n;
    // The seven neighbours ahead (b + s e, e in {0,1}^3 \ {0}) come before b in this order.
    for (int zi = 0; zi < nz; ++zi)
      for (int yi = 0; yi < ny; ++yi)
        for (int xi = 0; xi < nx; ++xi) {
          const int x = sx > 0 ? nx - 1 - xi : xi, y = sy > 0 ? ny - 1 - yi : yi, z = sz > 0 ? nz - 1 - zi : zi;
          const std::uint8_t kind = flags[at(x, y, z)] & HELIO_BRICK_TRANSPARENT;
          int size = kCap;
          for (int e = 1; e < 8; ++e) {
            const int qx = x + ((e & 1) ? sx : 0), qy = y + ((e & 2) ? sy : 0), qz = z + ((e & 4) ? sz : 0);
            if (qx < 0 || qx >= nx || qy < 0 || qy >= ny || qz < 0 || qz >= nz) continue;  // past the edge: no limit
            const std::uint8_t f = plane[at(qx, qy, qz)];
            const int ahead = (f & HELIO_BRICK_TRANSPARENT) == kind ? (f & HELIO_BRICK_RADIUS) + 1 : 0;
            size = std::min(size, ahead + 1);
          }
          plane[at(x, y, z)] = static_cast<std::uint8_t>(kind | (size - 1));
        }
  }
  return out;
}

std::uint8_t ray_octants(const kernel_abi::MarchParams& p) {
  // Per axis: bit 0 when some ray's component is >= 0 (the kernel's "not negative"), bit 1
  // when some is < 0.
  int seen[3] = {0, 0, 0};
  if (!p.perspective) {
    for (int a = 0; a < 3; ++a) seen[a] = p.fwd[a] < 0.0f ? 2 : 1;
  } else {
    for (int c = 0; c < 4; ++c) {
      const double px = p.fx0 + ((c & 1) ? p.fw - 1 : 0) + 0.5, py = p.fy0 + ((c & 2) ? p.fh - 1 : 0) + 0.5;
      const double x = (2.0 * px / p.width - 1.0) * p.tan_half_fov * p.aspect;
      const double y = (1.0 - 2.0 * py / p.height) * p.tan_half_fov;
      for (int a = 0; a < 3; ++a) {
        const double d = p.fwd[a] + x * p.right[a] + y * p.up[a];
        const double slack = 1e-5 * (std::fabs(p.fwd[a]) + std::fabs(x * p.right[a]) + std::fabs(y * p.up[a]));
        if (d >= -slack) seen[a] |= 1;
        if (d < slack) seen[a] |= 2;
      }
    }
  }
  std::uint8_t mask = 0;
  for (int o = 0; o < HELIO_BRICK_OCTANTS; ++o) {
    bool taken = true;
    for (int a = 0; a < 3; ++a) taken = taken && (seen[a] & ((o >> a) & 1 ? 2 : 1));
    if (taken) mask = static_cast<std::uint8_t>(mask | (1u << o));
  }
  return mask;
}

bool may_hold_transparent_bricks(const BlockScan& scan, std::span<const Rgba> lut, const ValueNormalization& norm) {
  if (scan.non_finite > 0 || !(scan.lo <= scan.hi) || lut.size() < 2) return true;
  const auto [i0, i1] = lut_entries(scan.lo, scan.hi, lut.size(), norm, 2);  // one more than bricks.cl
  for (int i = i0; i <= i1; ++i)
    if (!(lut[static_cast<std::size_t>(i)].a > 0.0f)) return true;
  return false;
}

bool scan_block_for_skipping(const ScalarBlock& block, bool on_host, std::uint8_t& scan_first, int brick,
                             std::span<const Rgba> lut, const ValueNormalization& norm, int threads, BlockScan& scan,
                             std::vector<std::uint8_t>& flags) {
  if (!on_host) {
    scan = scan_block(block, threads);
    return false;
  }
  if (scan_first) {
    scan = scan_block(block, threads);
    if (!may_hold_transparent_bricks(scan, lut, norm)) return false;
  }
  // Classifying costs about what the scan alone does, so once a block's range allows a
  // transparent brick the next frame takes the one pass, not a scan and then the classification.
  scan = scan_and_classify_bricks(block, brick, lut, norm, flags, threads);
  scan_first = may_hold_transparent_bricks(scan, lut, norm) ? 0 : 1;
  return true;
}

bool block_skips(OpenClRuntime& rt, BrickClassifier& c, const cl::Buffer& field, std::array<int, 3> n, int brick,
                 const kernel_abi::Normalization& norm_arg, const cl::Buffer& lut_buf, const cl::Buffer& device_flags,
                 const BlockScan& scan, bool classified, std::span<const Rgba> lut, const ValueNormalization& norm,
                 std::vector<std::uint8_t>& flags) {
  if (!classified) {
    if (!may_hold_transparent_bricks(scan, lut, norm)) return false;
    enqueue_brick_classification(rt, c, field, n, brick, norm_arg, lut_buf, device_flags);
    std::size_t bricks = 1;
    for (int a = 0; a < 3; ++a) bricks *= static_cast<std::size_t>((n[a] + brick - 1) / brick);
    flags.resize(bricks);
    rt.queue.enqueueReadBuffer(device_flags, CL_TRUE, 0, bricks, flags.data());
  }
  return std::any_of(flags.begin(), flags.end(), [](std::uint8_t f) { return f != 0; });
}

}  // namespace helio
