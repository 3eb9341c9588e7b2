// With the opacity correction, refining the step converges to the continuous integral: the
// renderer's error against a 4000-sample reference falls at every doubling of `samples`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "compositor/ordered_reduce.hpp"
#include "compositor/tile_decode.hpp"
#include "tests/volume_scene.hpp"

namespace helio::test {
namespace {

// Premultiplied RGBA of the composite over the whole image (no background), from rgba16f
// tiles reduced in visibility order.
std::vector<double> composite_rgba(const std::vector<proto::Tile>& tiles, int width, int height) {
  std::vector<const proto::Tile*> sorted;
  for (const proto::Tile& t : tiles) sorted.push_back(&t);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const proto::Tile* a, const proto::Tile* b) { return a->order_position < b->order_position; });
  std::vector<FloatTile> floats;
  for (const proto::Tile* tp : sorted) {
    const proto::Tile& t = *tp;
    DecodedTile d = to_float_tile(t);
    EXPECT_FALSE(d.error) << d.error.message;
    floats.push_back(std::move(d.tile));
  }
  const FloatTile all = ordered_reduce(std::move(floats));
  std::vector<double> out(4 * static_cast<std::size_t>(width) * height, 0.0);
  for (std::uint32_t y = all.box.y0; y < all.box.y1(); ++y)
    for (std::uint32_t x = all.box.x0; x < all.box.x1(); ++x)
      for (int c = 0; c < 4; ++c) out[4 * (std::size_t{y} * width + x) + c] = all.at(x, y)[c];
  return out;
}

TEST(VolumeConvergence, ErrorFallsAsSamplesDouble) {
  // A field that fills the box up to its faces: where the ray enters and leaves, the lattice
  // misses part of a step, which is the first-order error refinement removes. (Blobs that
  // vanish smoothly before the faces converge much faster and soon reach the rgba16f floor.)
  VolumeScene sc;
  sc.field = fourier_field(48);
  sc.min = -1.0;
  sc.max = 1.0;
  sc.ramp = {{0.0, 0.01}, {1.0, 0.04}};
  sc.early_term_alpha = 1.0;  // termination would cut rays at a sample-count-dependent place
  sc.samples = 4000;
  const reference::VolumeRefImage truth = render_reference(sc);
  std::printf("[volume convergence] RMSE of premultiplied RGBA vs the 4000-sample reference:");
  double previous = INFINITY, first = 0.0;
  for (int samples : {100, 200, 400, 800, 1600}) {
    sc.samples = samples;
    const KernelImage k = render_kernel(sc, split_even(sc.field.box, {2, 2, 1}), WireFormat::rgba16f);
    ASSERT_TRUE(k.error.empty()) << k.error;
    const std::vector<double> img = composite_rgba(k.tiles, sc.width, sc.height);
    double sq = 0.0;
    for (std::size_t i = 0; i < img.size(); ++i) sq += (img[i] - truth.rgba[i]) * (img[i] - truth.rgba[i]);
    const double rmse = std::sqrt(sq / static_cast<double>(img.size()));
    std::printf(" %d: %.3g", samples, rmse);
    EXPECT_LT(rmse, previous) << "samples = " << samples;
    if (samples == 100) first = rmse;
    previous = rmse;
  }
  std::printf("\n");
  // First order: 16x the samples should cut the error about 16x; the reference's own error
  // (its 4000 samples) keeps the last step from quite halving. Ask for 8x.
  EXPECT_LT(previous, first / 8.0);
}

}  // namespace
}  // namespace helio::test
