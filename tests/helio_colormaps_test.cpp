// helio-colormaps draws every built-in map: run the real program and read its PNG back.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "compositor/png_reader.hpp"
#include "sim_side/color/colormap.hpp"

namespace helio {
namespace {

TEST(HelioColormaps, ChartShowsEveryMapWithItsColours) {
  const std::filesystem::path dir = std::filesystem::path(HELIO_BINARY_DIR) / "test-tmp";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "colormaps_chart.png").string();
  std::filesystem::remove(out);
  const std::string cmd = std::string(HELIO_BINARY_DIR) + "/bin/helio-colormaps " + out + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const PngReadResult png = read_png(out);
  ASSERT_TRUE(png.ok()) << png.error;
  const auto maps = builtin_colormaps();
  ASSERT_EQ(maps.size(), 16u);
  // Layout of the chart: rows of 44 px from y = 10, bars from x = 180 to 900.
  EXPECT_EQ(png.image.height, 16 * 44 + 10);
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const int y = 10 + static_cast<int>(m) * 44 + 17;
    for (int i : {5, 360, 714}) {
      const Rgb want = evaluate(maps[m], (i + 0.5) / 720.0);
      const std::uint8_t* p = png.image.pixel(180 + i, y);
      EXPECT_NEAR(p[0], want.r * 255, 1.0) << maps[m].name << " at " << i;
      EXPECT_NEAR(p[1], want.g * 255, 1.0) << maps[m].name << " at " << i;
      EXPECT_NEAR(p[2], want.b * 255, 1.0) << maps[m].name << " at " << i;
    }
    // The name is drawn in dark ink left of the bar.
    int ink = 0;
    for (int x = 10; x < 170; ++x)
      for (int dy = -8; dy <= 8; ++dy) ink += png.image.pixel(x, y + dy)[0] < 128;
    EXPECT_GT(ink, 20) << maps[m].name;
  }
}

}  // namespace
}  // namespace helio
