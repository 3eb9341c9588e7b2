// Seamlessness of the volume renderer: the global field split into blocks (even and uneven,
// 2 to 27 of them), each rendered on its own, composited in visibility order like the daemon,
// equals the single-block render.
//
// Bounds:
//  - rgba16f wire: <= 1 LSB. Every lattice sample is taken by exactly one block with the
//    same value, so only float rounding of the over-composite and the binary16 wire differ;
//    a binary16 channel in [0, 1] is off by at most 2^-12 (0.06 LSB), at most 7 tiles lie
//    along a ray of a 3x3x3 split, so the sum stays under one 8-bit step.
//  - rgba8 wire: each tile's colour and alpha are rounded to 8 bits (<= 1/2 LSB each). A
//    colour error reaches the output attenuated by the transmittance in front; an alpha error
//    scales what lies behind (colour plus background, at most 1). So each tile along a ray
//    moves the output by at most 1 LSB, M tiles by M LSB, the single-block image by 1 LSB;
//    with the final rounding the two differ by at most M + 2, M = p + q + r - 2 for a p x q x r
//    split (the most blocks a ray can cross).
//  - early_term_alpha < 1: a block only sees its own alpha. The single-block ray stops once
//    A >= early_term_alpha, leaving a transmittance of at most 1 - early_term_alpha; blocks
//    further back keep marching, which can change the pixel by at most that transmittance
//    times a colour-or-background in [0, 1]: (1 - early_term_alpha) * 255 LSB, plus one LSB
//    of rgba16f rounding and the final rounding. A run never stops that early: it marches on
//    until the transmittance is below half an 8-bit step (early_termination.hpp), within
//    1 LSB like early_term_alpha = 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "compositor/tile_decode.hpp"
#include "sim_side/geometry/early_termination.hpp"
#include "tests/volume_scene.hpp"

namespace helio::test {
namespace {

struct Split {
  const char* name;
  std::array<std::vector<std::int64_t>, 3> cuts;  // for a 48^3 grid
  int crossing() const {  // most blocks a single ray can pass through
    return static_cast<int>(cuts[0].size() + cuts[1].size() + cuts[2].size()) + 1;
  }
};

const std::vector<Split>& splits() {
  static const std::vector<Split> s{
      {"2 (x at 20)", {{{20}, {}, {}}}},
      {"3 (y at 10, 31)", {{{}, {10, 31}, {}}}},
      {"4 (x 30, z 17)", {{{30}, {}, {17}}}},
      {"8 (x 25, y 14, z 33)", {{{25}, {14}, {33}}}},
      {"27 (uneven 3x3x3)", {{{11, 30}, {16, 33}, {7, 29}}}},
  };
  return s;
}

struct ViewCase {
  const char* name;
  CameraMode mode;
  std::optional<std::array<double, 3>> position, look_at;
  double fov = 35.0;
};

void PrintTo(const ViewCase& v, std::ostream* os) { *os << v.name; }

VolumeScene seamless_scene(const ViewCase& v) {
  VolumeScene sc;
  sc.field = fourier_field(48);
  sc.min = -1.0;
  sc.max = 1.0;
  sc.colormap = "plasma";
  sc.ramp = {{0.0, 0.0}, {0.45, 0.0}, {1.0, 0.03}};  // about half the field is transparent
  sc.samples = 250;
  sc.early_term_alpha = 1.0;
  sc.spine = true;
  sc.spine_width = 2.0;
  sc.background = {0.1, 0.1, 0.1};
  sc.camera.mode = v.mode;
  sc.camera.position = v.position;
  sc.camera.look_at = v.look_at;
  sc.camera.fov = v.fov;
  return sc;
}

class VolumeSeamless : public ::testing::TestWithParam<ViewCase> {};

TEST_P(VolumeSeamless, SplitsEqualTheSingleBlock) {
  const ViewCase& v = GetParam();
  const VolumeScene sc = seamless_scene(v);
  const KernelImage one16 = render_kernel_whole(sc, WireFormat::rgba16f);
  const KernelImage one8 = render_kernel_whole(sc, WireFormat::rgba8);
  ASSERT_TRUE(one16.error.empty()) << one16.error;
  for (const Split& s : splits()) {
    const std::vector<CellBox> boxes = split_at(sc.field.box, s.cuts);
    const KernelImage n16 = render_kernel(sc, boxes, WireFormat::rgba16f);
    const KernelImage n8 = render_kernel(sc, boxes, WireFormat::rgba8);
    ASSERT_TRUE(n16.error.empty()) << n16.error;
    const ImageDiff d16 = compare(n16.frame, one16.frame);
    const ImageDiff d8 = compare(n8.frame, one8.frame);
    std::printf("[volume seamless] %-22s %-22s rgba16f: %s | rgba8: %s\n", v.name, s.name, d16.summary().c_str(),
                d8.summary().c_str());
    EXPECT_LE(d16.max_lsb, 1) << v.name << ", " << s.name << " rgba16f";
    EXPECT_LE(d8.max_lsb, s.crossing() + 2) << v.name << ", " << s.name << " rgba8";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Views, VolumeSeamless,
    ::testing::Values(
        ViewCase{"ortho default", CameraMode::orthographic, std::nullopt, std::nullopt},
        ViewCase{"ortho along -x", CameraMode::orthographic, std::array<double, 3>{6.0, 0.0, 0.0}, std::nullopt},
        ViewCase{"ortho from below", CameraMode::orthographic, std::array<double, 3>{0.7, -1.1, -4.0}, std::nullopt},
        ViewCase{"ortho oblique", CameraMode::orthographic, std::array<double, 3>{-3.0, 2.2, 1.3},
                 std::array<double, 3>{0.1, 0.0, -0.1}},
        ViewCase{"persp eye outside", CameraMode::perspective, std::array<double, 3>{2.8, -2.1, 1.9}, std::nullopt,
                 45.0},
        ViewCase{"persp eye inside", CameraMode::perspective, std::array<double, 3>{0.15, -0.3, 0.1},
                 std::array<double, 3>{-1.0, 0.4, 0.2}, 75.0}),
    [](const ::testing::TestParamInfo<ViewCase>& info) {
      std::string n = info.param.name;
      for (char& c : n)
        if (c == ' ' || c == '-') c = '_';
      return n;
    });

// A cropped region, one of whose faces is a block face: blocks beyond it send header-only
// tiles, the spine edges on that face are drawn once (by the blocks below it), and the
// composite still equals the single block.
TEST(VolumeSeamless, CroppedRegionOnABlockFace) {
  for (CameraMode mode : {CameraMode::orthographic, CameraMode::perspective}) {
    VolumeScene sc = seamless_scene({"crop", mode, std::nullopt, std::nullopt});
    sc.extent.axis[0] = std::array<double, 2>{-0.9, 0.0};  // x = 0 is the cut at cell 24
    sc.extent.axis[1] = std::array<double, 2>{-0.5, 0.75};
    const KernelImage one = render_kernel_whole(sc, WireFormat::rgba16f);
    for (const auto& cuts : {std::array<std::vector<std::int64_t>, 3>{{{24}, {20}, {30}}},
                             std::array<std::vector<std::int64_t>, 3>{{{10, 24}, {14, 36}, {7, 29}}}}) {
      const std::vector<CellBox> boxes = split_at(sc.field.box, cuts);
      const KernelImage n = render_kernel(sc, boxes, WireFormat::rgba16f);
      ASSERT_TRUE(n.error.empty()) << n.error;
      int empty = 0;
      for (std::size_t i = 0; i < boxes.size(); ++i)
        if (boxes[i].lo[0] >= 24) {
          EXPECT_TRUE(n.tiles[i].box.empty()) << "block " << i << " lies outside the region";
          ++empty;
        }
      EXPECT_GT(empty, 0);
      const ImageDiff d = compare(n.frame, one.frame);
      std::printf("[volume seamless] cropped on a block face, %s, %zu blocks: %s\n",
                  mode == CameraMode::perspective ? "persp" : "ortho", boxes.size(), d.summary().c_str());
      EXPECT_LE(d.max_lsb, 1);
    }
  }
}

// Over a fully transparent field the tiles hold nothing but spine, so ownership can be
// counted: every spine pixel of the single-block image is drawn by exactly one block of a
// split, and no other pixel by any. (Composites alone would hide a second, farther owner
// behind the opaque first one.)
TEST(VolumeSeamless, EachSpinePixelIsDrawnByExactlyOneBlock) {
  const std::vector<ViewCase> views{
      {"ortho default", CameraMode::orthographic, std::nullopt, std::nullopt},
      {"ortho along -x", CameraMode::orthographic, std::array<double, 3>{6.0, 0.0, 0.0}, std::nullopt},
      {"ortho along a face", CameraMode::orthographic, std::array<double, 3>{6.0, 6.0, 0.0}, std::nullopt},
      {"persp eye outside", CameraMode::perspective, std::array<double, 3>{2.8, -2.1, 1.9}, std::nullopt, 45.0},
      {"persp eye inside", CameraMode::perspective, std::array<double, 3>{0.15, -0.3, 0.1},
       std::array<double, 3>{-1.0, 0.4, 0.2}, 75.0}};
  auto coverage = [](const KernelImage& k, int w, int h) {
    std::vector<int> n(static_cast<std::size_t>(w) * h, 0);
    for (const proto::Tile& t : k.tiles) {
      const DecodedTile d = to_float_tile(t);
      EXPECT_FALSE(d.error) << d.error.message;
      for (std::uint32_t y = d.tile.box.y0; y < d.tile.box.y1(); ++y)
        for (std::uint32_t x = d.tile.box.x0; x < d.tile.box.x1(); ++x)
          n[std::size_t{y} * w + x] += d.tile.at(x, y)[3] > 0.0f;
    }
    return n;
  };
  for (const ViewCase& v : views) {
    for (bool crop : {false, true}) {
      VolumeScene sc = seamless_scene(v);
      std::fill(sc.field.values.begin(), sc.field.values.end(), -1.0f);  // alpha 0 everywhere
      if (crop) sc.extent.axis[2] = std::array<double, 2>{-1.0, 1.0 / 6.0};  // z top = cut at cell 28
      const std::vector<int> one = coverage(render_kernel_whole(sc), sc.width, sc.height);
      for (const auto& cuts : {std::array<std::vector<std::int64_t>, 3>{{{25}, {14}, {28}}},
                               std::array<std::vector<std::int64_t>, 3>{{{11, 24}, {16, 24}, {7, 28}}}}) {
        const std::vector<int> many = coverage(render_kernel(sc, split_at(sc.field.box, cuts)), sc.width, sc.height);
        std::int64_t spine = 0, wrong = 0;
        for (std::size_t p = 0; p < one.size(); ++p) {
          spine += one[p];
          wrong += many[p] != one[p];
        }
        EXPECT_GT(spine, 0) << v.name;
        EXPECT_EQ(wrong, 0) << v.name << (crop ? " cropped" : "") << ": pixels drawn by none or several blocks";
        std::printf("[volume spine ownership] %-22s %-8s %zu blocks: %lld spine px, %lld wrongly owned\n", v.name,
                    crop ? "cropped" : "full", split_at(sc.field.box, cuts).size(), static_cast<long long>(spine),
                    static_cast<long long>(wrong));
      }
    }
  }
}

// At the default early_term_alpha each block stops on its own alpha only, so the split image
// may keep a little of what the single block cut off; bounded as explained above.
TEST(VolumeSeamless, EarlyTerminationAtDefaultAlphaIsBounded) {
  ViewCase v{"ortho default", CameraMode::orthographic, std::nullopt, std::nullopt};
  VolumeScene sc = seamless_scene(v);
  sc.early_term_alpha = 0.99;
  sc.ramp = {{0.0, 0.0}, {0.45, 0.0}, {1.0, 0.2}};  // dense enough that most rays terminate
  const KernelImage one = render_kernel_whole(sc, WireFormat::rgba16f);
  int worst = 0;
  for (const Split& s : splits()) {
    const KernelImage n = render_kernel(sc, split_at(sc.field.box, s.cuts), WireFormat::rgba16f);
    const ImageDiff d = compare(n.frame, one.frame);
    std::printf("[volume early-term 0.99] %-22s %s\n", s.name, d.summary().c_str());
    worst = std::max(worst, d.max_lsb);
  }
  const int bound = static_cast<int>(std::ceil((1.0 - sc.early_term_alpha) * 255.0 + 1.0)) + 1;
  EXPECT_LE(worst, bound);
  // What a run marches with at that default (early_termination.hpp): the rays stop only where
  // the light behind is under half an 8-bit step, so the splits stay within 1 LSB.
  sc.early_term_alpha = early_term_threshold(0.99);
  const KernelImage whole = render_kernel_whole(sc, WireFormat::rgba16f);
  for (const Split& s : splits()) {
    const KernelImage n = render_kernel(sc, split_at(sc.field.box, s.cuts), WireFormat::rgba16f);
    const ImageDiff d = compare(n.frame, whole.frame);
    std::printf("[volume early-term run default %.4f] %-22s %s\n", sc.early_term_alpha, s.name, d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << s.name;
  }
}

}  // namespace
}  // namespace helio::test
