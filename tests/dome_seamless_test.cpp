// Seamlessness of the dome: the global field split into 8 and 27 blocks (even, uneven, the eye
// on a shared corner), each block rendered on its own and the fragments merged per pixel by
// depth, equals the one-block dome; and the depth merge equals the same fragments composited in
// the k-d visibility order.
//
// Every lattice sample is taken by exactly one block with the same value (shared face
// coordinates, one lattice from the eye), so the blocks differ from the one-block render only by
// where the front-to-back sum is cut and by the wire's rounding of each fragment:
//  - abuffer16f (wire = "rgba16f"): <= 1 LSB. A binary16 channel in [0, 1] is off by at most
//    2^-12 (0.06 LSB) and at most M = 7 fragments lie along a ray of a 3x3x3 split, so the sum
//    stays below one 8-bit step before the final rounding.
//  - abuffer (wire = "rgba8"): each fragment's colour and alpha are rounded to 8 bits (<= 1/2
//    LSB each); a colour error reaches the output attenuated by what lies in front, an alpha
//    error scales what lies behind (at most 1), so each fragment moves the output by at most
//    1 LSB: M + 2 with the one-block image's own rounding and the final one, M = planes + 1
//    (a half-line from the eye crosses each split plane at most once).
// The eye on the corner shared by all eight octants is a special case: every ray stays in
// one block, so the split image is the one-block image bit for bit, on either wire.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>

#include "sim_side/geometry/early_termination.hpp"
#include "tests/dome_scene.hpp"

namespace helio::test {
namespace {

struct Split {
  const char* name;
  std::array<std::vector<std::int64_t>, 3> cuts;  // for a 48^3 grid
  int crossing() const {  // most blocks a half-line can pass through
    return static_cast<int>(cuts[0].size() + cuts[1].size() + cuts[2].size()) + 1;
  }
};

std::vector<CellBox> boxes_of(const Split& s) { return split_at(CellBox{{0, 0, 0}, {48, 48, 48}}, s.cuts); }

const Split kEight{"8 (2x2x2, eye on the shared corner)", {{{24}, {24}, {24}}}};
const Split kEightUneven{"8 (uneven)", {{{29}, {17}, {26}}}};
const Split kTwentySeven{"27 (uneven 3x3x3)", {{{11, 30}, {16, 33}, {7, 29}}}};

struct DomeCase {
  const char* name;
  double fov;
  std::optional<double> radius;  // unset: default (half the shortest side)
  std::optional<std::array<double, 3>> position, look_at, up;
  bool run_early_term = false;  // stop where a run with the default early_term_alpha does
};

void PrintTo(const DomeCase& c, std::ostream* os) { *os << c.name; }

DomeScene scene_for(const DomeCase& c) {
  DomeScene sc;
  sc.field = fourier_field(48);
  sc.camera.dome_fov = c.fov;
  sc.camera.dome_radius = c.radius;
  sc.camera.position = c.position;
  sc.camera.look_at = c.look_at;
  sc.camera.up = c.up;
  if (c.run_early_term) {
    sc.early_term_alpha = early_term_threshold(RenderConfig{}.volume.early_term_alpha);
    sc.ramp = {{0.0, 0.0}, {0.45, 0.0}, {1.0, 0.2}};  // dense enough that most rays stop early
  }
  return sc;
}

class DomeSeamless : public ::testing::TestWithParam<DomeCase> {};

TEST_P(DomeSeamless, SplitsEqualOneBlockWithinOneLsbOnTheSixteenBitWire) {
  const DomeScene sc = scene_for(GetParam());
  const DomeImage whole = render_dome(sc, {sc.field.box}, 1, WireFormat::rgba16f);
  ASSERT_TRUE(whole.error.empty()) << whole.error;
  for (const Split& s : {kEight, kEightUneven, kTwentySeven}) {
    const DomeImage split = render_dome(sc, boxes_of(s), 3, WireFormat::rgba16f);
    ASSERT_TRUE(split.error.empty()) << split.error;
    const ImageDiff d = compare(whole.frame, split.frame);
    std::printf("[dome seamless rgba16f] %-26s %-36s %s\n", GetParam().name, s.name, d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << GetParam().name << ", " << s.name << ": " << d.summary();
    if (&s == &kEight && !GetParam().position) {
      EXPECT_EQ(d.max_lsb, 0) << "eye on the shared corner";
    }
  }
}

TEST_P(DomeSeamless, SplitsOnTheEightBitWireStayWithinTheRoundingBound) {
  const DomeScene sc = scene_for(GetParam());
  const DomeImage whole = render_dome(sc, {sc.field.box});
  ASSERT_TRUE(whole.error.empty()) << whole.error;
  for (const Split& s : {kEight, kEightUneven, kTwentySeven}) {
    const DomeImage split = render_dome(sc, boxes_of(s), 2);
    ASSERT_TRUE(split.error.empty()) << split.error;
    const ImageDiff d = compare(whole.frame, split.frame);
    std::printf("[dome seamless rgba8]   %-26s %-36s %s\n", GetParam().name, s.name, d.summary().c_str());
    EXPECT_LE(d.max_lsb, s.crossing() + 2) << GetParam().name << ", " << s.name << ": " << d.summary();
    if (&s == &kEight && !GetParam().position) {
      EXPECT_EQ(d.max_lsb, 0) << "eye on the shared corner";
    }
  }
}

TEST_P(DomeSeamless, DepthMergeEqualsVisibilityOrder) {
  const DomeScene sc = scene_for(GetParam());
  for (const Split& s : {kEightUneven, kTwentySeven}) {
    const auto boxes = boxes_of(s);
    const DomeImage merged = render_dome(sc, boxes, 1, WireFormat::rgba16f);
    ASSERT_TRUE(merged.error.empty()) << merged.error;
    const Rgb8Image ordered = ordered_composite(sc, merged.tiles, boxes);
    const ImageDiff d = compare(merged.frame, ordered);
    std::printf("[dome A-buffer vs k-d order] %-22s %-20s %s\n", GetParam().name, s.name, d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << GetParam().name << ", " << s.name << ": " << d.summary();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Views, DomeSeamless,
    ::testing::Values(DomeCase{"fov 180, default clip", 180.0, std::nullopt, {}, {}, {}},
                      DomeCase{"fov 360, default clip", 360.0, std::nullopt, {}, {}, {}},
                      DomeCase{"fov 180, no clip", 180.0, 0.0, {}, {}, {}},
                      DomeCase{"fov 360, no clip, eye off-centre tilted", 360.0, 0.0,
                               std::array<double, 3>{0.23, -0.31, 0.12}, std::array<double, 3>{0.9, 0.2, 0.8},
                               std::array<double, 3>{0.0, 0.0, 1.0}},
                      // The same with early termination as a run has it by default: the rays
                      // of an opaque shell stop, and the splits still agree within 1 LSB.
                      DomeCase{"fov 360, no clip, off-centre, run early-term", 360.0, 0.0,
                               std::array<double, 3>{0.23, -0.31, 0.12}, std::array<double, 3>{0.9, 0.2, 0.8},
                               std::array<double, 3>{0.0, 0.0, 1.0}, true}),
    [](const ::testing::TestParamInfo<DomeCase>& i) { return "case" + std::to_string(i.index); });

}  // namespace
}  // namespace helio::test
