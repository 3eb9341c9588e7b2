#pragma once
// Test-side plumbing shared by the seamlessness and accuracy tests: a global field on a grid,
// its split into blocks with halos, and the composite of the blocks' tiles done the way the
// compositor daemon does it (decode, order, ordered over-reduction, background, 8 bits).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "compositor/finalize.hpp"
#include "proto/tile.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/overlay/frame_overlay.hpp"

namespace helio::test {

// One scalar over the whole grid, cell-centred, x1 fastest.
struct GlobalField {
  CellBox box;
  int dim = 3;
  std::vector<float> values;
  float at(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return values[static_cast<std::size_t>((i - box.lo[0]) + box.n[0] * ((j - box.lo[1]) + box.n[1] * (k - box.lo[2])))];
  }
};

// Samples f at every cell centre (i + 0.5, j + 0.5, k + 0.5) in code coordinates.
GlobalField make_field(const CellBox& box, int dim, const std::function<double(double, double, double)>& f);

// Splits come from sim_side/field/decomposition.hpp (split_at, split_even).
using helio::split_at;
using helio::split_even;

// One ScalarBlock on `box` holding the field's active cells; ghosts left at zero.
ScalarBlock block_of(const GlobalField& field, const CellBox& box);

// Sets every ghost cell of `block` to `value`, so a test sees which ones a fill reached.
void poison_ghosts(ScalarBlock& block, float value);

// One ScalarBlock per box holding the field, ghosts filled by HaloExchange (no MPI).
std::vector<ScalarBlock> make_blocks(const GlobalField& field, const std::vector<CellBox>& boxes);

// Composites tiles as the daemon does (in order, or merged by depth for fragment tiles); a tile
// that fails to decode fails the test (ADD_FAILURE).
Rgb8Image composite(const std::vector<proto::Tile>& tiles, std::uint32_t width, std::uint32_t height,
                    const std::array<float, 3>& background);

struct ImageDiff {
  int max_lsb = 0;                 // largest |a - b| over all channels
  std::int64_t pixels_differing = 0;  // pixels with any channel differing
  std::int64_t pixels_over_1 = 0;     // pixels with some channel off by 2 or more
  double rmse_lsb = 0;
  std::string summary() const;
};
ImageDiff compare(const Rgb8Image& a, const Rgb8Image& b);

// With HELIO_TEST_DUMP_DIR set, writes `frame` there as <suite>.<test>.<n>.png (n counts the
// frames of the test): two runs of the suite can then be compared pixel for pixel, as a
// refactoring that must not change any image needs. composite() calls it on every frame.
void dump_frame(const Rgb8Image& frame);

// The overlay a run sends with a frame of cfg's scene `scene` at sim time `time`, built from the
// frame set up as the Renderer sets it up (resolve_frame_setup); a setup error fails the test.
FrameOverlayBuild frame_overlay_at(const Config& cfg, const CanvasLayout& layout, double time, std::size_t scene = 0);

// Writes a frame as PNG to HELIO_BINARY_DIR/test-artifacts/<name>.png for a person to look at.
void save_artifact(const Rgb8Image& frame, const std::string& name);

}  // namespace helio::test
