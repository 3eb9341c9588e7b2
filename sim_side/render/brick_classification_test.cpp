// The separable brick classification (kernels/bricks.cl) and the host's one-pass version
// (scan_and_classify_bricks) must flag exactly the bricks that a direct loop over each
// brick's footprint flags: same cells (ghosts included), same handling
// of non-finite values, same LUT test. Block sizes that are not multiples of the brick or of
// the 16-cell rows reach the partial bricks and the rows' scalar tails.
#include "sim_side/render/brick_classification.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "kernels/kernel_sources.hpp"
#include "sim_side/render/device/kernel_args.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {
namespace {

// The brick-per-work-item loop the passes replace, kept here as the reference.
constexpr const char* kDirect = R"CL(
__kernel void direct(__global const float* field, int nx, int ny, int nz, int brick, Normalization norm,
                     __global const float4* lut, __global uchar* transparent) {
  int bx = get_global_id(0), by = get_global_id(1), bz = get_global_id(2);
  int nbx = (nx + brick - 1) / brick, nby = (ny + brick - 1) / brick;
  int3 n = (int3)(nx, ny, nz);
  int3 lo = (int3)(bx, by, bz) * brick - 1;
  int3 hi = min((int3)(bx + 1, by + 1, bz + 1) * brick, n);
  float vmin = INFINITY, vmax = -INFINITY;
  for (int k = lo.z; k <= hi.z; ++k)
    for (int j = lo.y; j <= hi.y; ++j)
      for (int i = lo.x; i <= hi.x; ++i) {
        float v = field[cell_index((int3)(i, j, k), n)];
        if (isfinite(v)) { vmin = fmin(vmin, v); vmax = fmax(vmax, v); }
      }
  uchar empty = HELIO_BRICK_TRANSPARENT;
  if (vmin <= vmax) {
    float t0 = helio_normalize(norm, vmin), t1 = helio_normalize(norm, vmax);
    if (t0 > t1) { float s = t0; t0 = t1; t1 = s; }
    int last = norm.n_lut - 1;
    int i0 = max(clamp((int)floor(t0 * (float)last), 0, last - 1) - 1, 0);
    int i1 = min(clamp((int)floor(t1 * (float)last), 0, last - 1) + 2, last);
    for (int i = i0; i <= i1; ++i) if (lut[i].w > 0.0f) { empty = 0; break; }
  }
  transparent[bx + nbx * (by + nby * bz)] = empty;
})CL";

struct Case {
  std::array<int, 3> n;
  bool log;
  bool high;  // the background above the band, else below it
};

TEST(BrickClassification, FlagsWhatADirectLoopOverEachFootprintFlags) {
  auto rt = open_opencl("auto");
  const cl::Program& prog = rt->program("raymarch", exact_division_options(rt->device));
  BrickClassifier c = make_brick_classifier(prog);
  cl::Program ref = rt->build_source("bricks_direct", kernel_program_source("raymarch") + kDirect);
  cl::Kernel direct(ref, "direct");

  const Colormap* map = find_colormap("viridis");
  ASSERT_NE(map, nullptr);
  // Alpha only in a band: bricks wholly below or above it are transparent.
  const AlphaPoint ramp[] = {{0.0, 0.0}, {0.45, 0.0}, {0.5, 0.3}, {0.55, 0.0}, {1.0, 0.0}};
  const auto lut = build_volume_lut(*map, ramp, 256, 1.0);
  std::mt19937 rng(7);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const Case cases[] = {{{16, 16, 16}, false, false}, {{37, 21, 19}, false, true}, {{37, 21, 19}, false, false},
                        {{9, 70, 8}, true, false},    {{1, 1, 1}, false, false},    {{48, 8, 17}, true, true}};
  for (const Case& cs : cases) {
    const auto [nx, ny, nz] = cs.n;
    const std::size_t cells = static_cast<std::size_t>(nx + 2) * (ny + 2) * (nz + 2);
    // Below or above the band everywhere but for single in-band cells, ghosts included, so one
    // cell decides a brick; speckled with NaN, +Inf and -Inf, which, spanning the whole range,
    // would make a brick opaque were they not left out.
    const float background = cs.log ? (cs.high ? 5.0f : 0.02f) : (cs.high ? 0.9f : 0.0f);
    std::vector<float> field(cells, background);
    const float hot = cs.log ? 0.3162f : 0.5f;  // t = 0.5 either way
    for (std::size_t i = 0; i < cells; ++i) {
      const float r = u(rng);
      field[i] = r < 0.0006f ? hot : r < 0.02f ? nan : r < 0.04f ? inf : r < 0.06f ? -inf : field[i];
    }
    const auto norm = normalization_arg(cs.log ? make_normalization(0.01, 10.0, true) : make_normalization(0.0, 1.0, false),
                                        lut.size());
    constexpr int kBrick = 8;
    const std::size_t nb = static_cast<std::size_t>((nx + kBrick - 1) / kBrick) * ((ny + kBrick - 1) / kBrick) *
                           ((nz + kBrick - 1) / kBrick);
    cl::Buffer bf(rt->context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, cells * 4, field.data());
    cl::Buffer bl(rt->context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, lut.size() * 16, const_cast<Rgba*>(lut.data()));
    cl::Buffer got_buf(rt->context, CL_MEM_READ_WRITE, nb), want_buf(rt->context, CL_MEM_READ_WRITE, nb);
    enqueue_brick_classification(*rt, c, bf, cs.n, kBrick, norm, bl, got_buf);
    direct.setArg(0, bf);
    for (int a = 0; a < 3; ++a) direct.setArg(1 + a, static_cast<cl_int>(cs.n[a]));
    direct.setArg(4, static_cast<cl_int>(kBrick));
    direct.setArg(5, sizeof(norm), &norm);
    direct.setArg(6, bl);
    direct.setArg(7, want_buf);
    rt->queue.enqueueNDRangeKernel(direct, cl::NullRange,
                                   cl::NDRange((nx + kBrick - 1) / kBrick, (ny + kBrick - 1) / kBrick, (nz + kBrick - 1) / kBrick));
    std::vector<cl_uchar> got(nb), want(nb);
    rt->queue.enqueueReadBuffer(got_buf, CL_TRUE, 0, nb, got.data());
    rt->queue.enqueueReadBuffer(want_buf, CL_TRUE, 0, nb, want.data());
    // The host's one-pass classification, and the scan that comes with it.
    ScalarBlock block(CellBox{{0, 0, 0}, {nx, ny, nz}}, 3);
    block.data = field;
    std::vector<std::uint8_t> host;
    const BlockScan scan = scan_and_classify_bricks(block, kBrick, lut,
                                                    cs.log ? make_normalization(0.01, 10.0, true) : make_normalization(0.0, 1.0, false),
                                                    host);
    const BlockScan plain = scan_block(block);
    // In slabs on threads: the same flags and scan.
    std::vector<std::uint8_t> threaded;
    const BlockScan scan3 = scan_and_classify_bricks(block, kBrick, lut,
                                                     cs.log ? make_normalization(0.01, 10.0, true) : make_normalization(0.0, 1.0, false),
                                                     threaded, 3);
    EXPECT_EQ(threaded, host) << nx << "x" << ny << "x" << nz;
    EXPECT_EQ(scan3.non_finite, plain.non_finite) << nx << "x" << ny << "x" << nz;
    EXPECT_EQ(scan3.lo, plain.lo) << nx << "x" << ny << "x" << nz;
    EXPECT_EQ(scan3.hi, plain.hi) << nx << "x" << ny << "x" << nz;
    EXPECT_EQ(scan.non_finite, plain.non_finite) << nx << "x" << ny << "x" << nz;
    EXPECT_EQ(scan.lo, plain.lo) << nx << "x" << ny << "x" << nz;
    EXPECT_EQ(scan.hi, plain.hi) << nx << "x" << ny << "x" << nz;
    ASSERT_EQ(host.size(), nb);
    int clear = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      EXPECT_EQ(got[b], want[b]) << nx << "x" << ny << "x" << nz << " brick " << b;
      EXPECT_EQ(host[b], want[b]) << nx << "x" << ny << "x" << nz << " brick " << b << " (host)";
      clear += want[b] != 0;
    }
    if (nb > 8) {
      EXPECT_GT(clear, 0) << nx << "x" << ny << "x" << nz << ": nothing transparent, the test shows little";
      EXPECT_LT(clear, static_cast<int>(nb)) << nx << "x" << ny << "x" << nz << ": everything transparent";
    }
  }
}

// The reaches against their definition, counted directly: per octant, the largest q (at most
// 127) with every brick of the cube of q + 1 bricks a side from the brick the octant's way, cut
// by the block's edges, of the brick's own kind.
TEST(BrickClassification, OctantReachesAreTheLargestCubesOfOneKind) {
  std::mt19937 rng(11);
  const std::array<int, 3> shapes[] = {{7, 5, 6}, {1, 1, 9}, {12, 3, 1}, {4, 4, 4}};
  for (const auto& nb : shapes)
    for (const double p_transparent : {0.0, 0.3, 0.8, 0.98, 1.0}) {
      const std::size_t n = static_cast<std::size_t>(nb[0]) * nb[1] * nb[2];
      std::bernoulli_distribution transparent(p_transparent);
      std::vector<std::uint8_t> flags(n);
      for (auto& f : flags) f = transparent(rng) ? HELIO_BRICK_TRANSPARENT : 0;
      const std::vector<std::uint8_t> reach = brick_octant_reach(flags, nb);
      ASSERT_EQ(reach.size(), n * HELIO_BRICK_OCTANTS);
      const auto index = [&](int x, int y, int z) {
        return static_cast<std::size_t>(x) + nb[0] * (y + static_cast<std::size_t>(nb[1]) * z);
      };
      const int span = std::max({nb[0], nb[1], nb[2]});
      for (int o = 0; o < HELIO_BRICK_OCTANTS; ++o) {
        const int s[3] = {(o & 1) ? -1 : 1, (o & 2) ? -1 : 1, (o & 4) ? -1 : 1};
        for (int z = 0; z < nb[2]; ++z)
          for (int y = 0; y < nb[1]; ++y)
            for (int x = 0; x < nb[0]; ++x) {
              const std::uint8_t kind = flags[index(x, y, z)];
              // Bricks past the block's edges are of either kind.
              const auto cube_of_kind = [&](int q) {
                for (int dz = 0; dz <= q; ++dz)
                  for (int dy = 0; dy <= q; ++dy)
                    for (int dx = 0; dx <= q; ++dx) {
                      const int qx = x + s[0] * dx, qy = y + s[1] * dy, qz = z + s[2] * dz;
                      if (qx < 0 || qy < 0 || qz < 0 || qx >= nb[0] || qy >= nb[1] || qz >= nb[2]) continue;
                      if (flags[index(qx, qy, qz)] != kind) return false;
                    }
                return true;
              };
              int q = 0;
              while (q < HELIO_BRICK_RADIUS) {
                if (q + 1 > span) {  // past the block on every axis: all larger cubes alike
                  q = HELIO_BRICK_RADIUS;
                  break;
                }
                if (!cube_of_kind(q + 1)) break;
                ++q;
              }
              EXPECT_EQ(int{reach[o * n + index(x, y, z)]}, kind | q)
                  << nb[0] << "x" << nb[1] << "x" << nb[2] << " p " << p_transparent << " octant " << o << " brick " << x
                  << "," << y << "," << z;
            }
      }
    }
}

// Every ray of a footprint takes an octant in ray_octants' mask: the kernel's directions,
// evaluated here as raymarch.cl does in float, for random perspective cameras (eyes inside
// and outside, footprints cut anywhere) and orthographic ones, some straight down an axis.
TEST(BrickClassification, RayOctantsHoldEveryRayOfTheFootprint) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int partial = 0;
  for (int trial = 0; trial < 200; ++trial) {
    kernel_abi::MarchParams p{};
    p.perspective = trial % 4 != 0;
    float f[3] = {u(rng), u(rng), u(rng)};
    if (trial % 8 == 4) f[0] = f[1] = 0.0f, f[2] = -1.0f;  // down an axis
    const float fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (float& c : f) c /= fl;
    // right and up: any orthonormal pair across f
    float r[3] = {f[1], -f[0], 0.0f};
    if (std::fabs(f[2]) > 0.9f) r[0] = 0.0f, r[1] = f[2], r[2] = -f[1];
    const float rl = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (float& c : r) c /= rl;
    const float up[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
    for (int a = 0; a < 3; ++a) p.fwd[a] = f[a], p.right[a] = r[a], p.up[a] = up[a];
    p.width = 64 + trial % 37;
    p.height = 48 + trial % 23;
    p.tan_half_fov = 0.1f + 1.5f * (u(rng) + 1.0f);  // up to a wide 145 degrees
    p.aspect = static_cast<float>(p.width) / static_cast<float>(p.height);
    p.fx0 = trial % 5;
    p.fy0 = trial % 7;
    p.fw = p.width - p.fx0 - trial % 3;
    p.fh = p.height - p.fy0 - trial % 4;
    const std::uint8_t mask = ray_octants(p);
    partial += mask != 0xff;
    for (int gy = 0; gy < p.fh; ++gy)
      for (int gx = 0; gx < p.fw; ++gx) {
        float d[3];
        if (p.perspective) {
          const float px = static_cast<float>(p.fx0 + gx) + 0.5f, py = static_cast<float>(p.fy0 + gy) + 0.5f;
          const float x = (2.0f * px / static_cast<float>(p.width) - 1.0f) * p.tan_half_fov * p.aspect;
          const float y = (1.0f - 2.0f * py / static_cast<float>(p.height)) * p.tan_half_fov;
          for (int a = 0; a < 3; ++a) d[a] = p.fwd[a] + x * p.right[a] + y * p.up[a];
        } else {
          for (int a = 0; a < 3; ++a) d[a] = p.fwd[a];
        }
        const int o = (d[0] < 0.0f ? 1 : 0) | (d[1] < 0.0f ? 2 : 0) | (d[2] < 0.0f ? 4 : 0);
        ASSERT_TRUE(mask & (1u << o)) << "trial " << trial << " pixel " << gx << "," << gy << " octant " << o
                                      << " mask " << int{mask};
      }
    if (!p.perspective) {
      EXPECT_EQ(std::popcount(mask), 1) << "trial " << trial;
    }
  }
  EXPECT_GT(partial, 100) << "the masks should mostly leave octants out";
}

// A block without cells along an axis has no bricks: no flags, nothing counted, no slab
// arithmetic over zero layers.
TEST(BrickClassification, ABlockWithoutCellsHasNoBricks) {
  const Colormap* map = find_colormap("viridis");
  ASSERT_NE(map, nullptr);
  const AlphaPoint ramp[] = {{0.0, 0.0}, {1.0, 0.5}};
  const auto lut = build_volume_lut(*map, ramp, 256, 1.0);
  for (const std::array<std::int64_t, 3> n : {std::array<std::int64_t, 3>{4, 4, 0}, {0, 3, 5}, {6, 0, 2}}) {
    ScalarBlock block(CellBox{{0, 0, 0}, n}, 3);
    std::vector<std::uint8_t> flags(3, 1);
    const BlockScan scan = scan_and_classify_bricks(block, 8, lut, make_normalization(0.0, 1.0, false), flags, 2);
    EXPECT_TRUE(flags.empty());
    EXPECT_EQ(scan.non_finite, 0);
  }
}

// The host's shortcut may only say "nothing to classify" when no brick could be transparent.
TEST(BrickClassification, BlocksWithNothingTransparentAreKnownFromTheirRange) {
  const Colormap* map = find_colormap("viridis");
  ASSERT_NE(map, nullptr);
  // Alpha 0 on [0, 0.2] and [0.8, 1], above 0 between (entries 52 .. 203 of 256).
  const AlphaPoint ramp[] = {{0.0, 0.0}, {0.2, 0.0}, {0.5, 0.4}, {0.8, 0.0}, {1.0, 0.0}};
  const auto lut = build_volume_lut(*map, ramp, 256, 1.0);
  int first = -1, last = -1;
  for (int i = 0; i < 256; ++i)
    if (lut[static_cast<std::size_t>(i)].a > 0.0f) last = i, first = first < 0 ? i : first;
  ASSERT_GT(first, 10);
  ASSERT_LT(last, 245);
  const ValueNormalization lin = make_normalization(0.0, 1.0, false);
  const auto scan = [](float lo, float hi, std::int64_t bad = 0) {
    BlockScan s;
    s.lo = lo, s.hi = hi, s.non_finite = bad;
    return s;
  };
  const auto at = [](int i) { return static_cast<float>(i) / 255.0f; };
  EXPECT_FALSE(may_hold_transparent_bricks(scan(at(first + 5), at(last - 5)), lut, lin));
  EXPECT_TRUE(may_hold_transparent_bricks(scan(at(first + 5), at(last - 5), 1), lut, lin)) << "non-finite cells";
  EXPECT_TRUE(may_hold_transparent_bricks(scan(at(first - 1), at(last - 5)), lut, lin)) << "a clear entry in range";
  EXPECT_TRUE(may_hold_transparent_bricks(scan(at(first + 1), at(last - 5)), lut, lin)) << "within the margin";
  EXPECT_TRUE(may_hold_transparent_bricks(scan(at(first + 5), at(last)), lut, lin)) << "within the margin";
  EXPECT_TRUE(may_hold_transparent_bricks(scan(1.0f, 0.0f), lut, lin)) << "no finite cell";
  // Log scale: values <= 0 map to 0, where alpha is 0.
  const ValueNormalization lg = make_normalization(0.01, 100.0, true);
  EXPECT_TRUE(may_hold_transparent_bricks(scan(-1.0f, 1.0f), lut, lg));
  EXPECT_FALSE(may_hold_transparent_bricks(scan(0.5f, 2.0f), lut, lg));  // t 0.42 .. 0.58
}

// The block's memory between frames picks the passes, never the flags: a block whose range
// allowed no transparent brick is scanned alone next time (and classified only when its new
// range allows one); a block whose range allowed one takes the single scan-and-classify pass
// again, even when that found nothing transparent (a dense field), rather than a scan and
// then the classification.
TEST(BrickClassification, TheBlocksMemoryPicksThePassesNotTheFlags) {
  const Colormap* map = find_colormap("viridis");
  ASSERT_NE(map, nullptr);
  const AlphaPoint ramp[] = {{0.0, 0.0}, {0.3, 0.0}, {1.0, 0.5}};  // alpha 0 up to 0.3
  const auto lut = build_volume_lut(*map, ramp, 256, 1.0);
  const ValueNormalization lin = make_normalization(0.0, 1.0, false);
  ScalarBlock block(CellBox{{0, 0, 0}, {20, 12, 9}}, 3);  // storage 22 x 14 x 11
  const auto fill = [&block](float base, float wave) {
    for (std::size_t i = 0; i < block.data.size(); ++i)
      block.data[i] = base + wave * static_cast<float>((i * 7919) % 101) / 100.0f;
  };
  const auto frame = [&](std::uint8_t& memory, BlockScan& scan, std::vector<std::uint8_t>& flags) {
    flags.clear();
    return scan_block_for_skipping(block, true, memory, 8, lut, lin, 2, scan, flags);
  };
  const auto direct = [&](std::vector<std::uint8_t>& flags) { return scan_and_classify_bricks(block, 8, lut, lin, flags, 1); };
  std::uint8_t memory = 0;
  BlockScan scan, want;
  std::vector<std::uint8_t> flags, want_flags;

  fill(0.6f, 0.3f);  // 0.6 .. 0.9: no brick can be transparent
  EXPECT_TRUE(frame(memory, scan, flags)) << "the first frame classifies";
  EXPECT_EQ(memory, 1);
  EXPECT_TRUE(std::none_of(flags.begin(), flags.end(), [](std::uint8_t f) { return f != 0; }));
  EXPECT_FALSE(frame(memory, scan, flags)) << "then a scan alone";
  EXPECT_TRUE(flags.empty());
  want = direct(want_flags);
  EXPECT_EQ(scan.lo, want.lo);
  EXPECT_EQ(scan.hi, want.hi);
  EXPECT_EQ(memory, 1);

  fill(0.25f, 0.6f);  // 0.25 .. 0.85: the range now allows a transparent brick, none is
  EXPECT_TRUE(frame(memory, scan, flags)) << "scanned, then classified";
  want = direct(want_flags);
  EXPECT_EQ(flags, want_flags);
  EXPECT_TRUE(std::none_of(flags.begin(), flags.end(), [](std::uint8_t f) { return f != 0; }));
  EXPECT_EQ(memory, 0) << "the next frame takes the one pass";
  EXPECT_TRUE(frame(memory, scan, flags));
  EXPECT_EQ(flags, want_flags);
  EXPECT_EQ(memory, 0);

  // A transparent corner (the first brick's footprint, storage cells 0 .. 9 on each axis):
  // flagged as the direct pass flags it.
  for (std::int64_t k = 0; k < 11; ++k)
    for (std::int64_t j = 0; j < 11; ++j)
      for (std::int64_t i = 0; i < 11; ++i) block.data[static_cast<std::size_t>(i + 22 * (j + 14 * k))] = 0.1f;
  EXPECT_TRUE(frame(memory, scan, flags));
  want = direct(want_flags);
  EXPECT_EQ(flags, want_flags);
  EXPECT_TRUE(std::any_of(flags.begin(), flags.end(), [](std::uint8_t f) { return f != 0; }));
  EXPECT_EQ(scan.lo, want.lo);
  EXPECT_EQ(scan.non_finite, want.non_finite);
}

}  // namespace
}  // namespace helio
