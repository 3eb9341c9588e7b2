// A scene with field lines coloured by strength gets a second colorbar for them, below its own
// in the same column: two gradients that do not overlap, inside the one bar's span, each with
// its title; monochrome lines, a lines-only scene and a scene without lines get one, and so
// does a column too short for two.
#include "sim_side/overlay/frame_overlay.hpp"

#include <gtest/gtest.h>

#include "sim_side/overlay/overlay_extent.hpp"

#include <string>
#include <vector>

namespace helio {
namespace {

Config islands(const std::string& lines) {
  const LoadResult r = load_config_string(R"([grid]
resolution = [64, 32]
extent = [[-2.0, 2.0], [-1.0, 1.0]]
[render]
width = 512
height = 256
[render.fieldlines]
)" + lines + R"(
[[render.scene]]
field = "N"
label = "N"
min = 0.1
max = 10.0
log = true
fieldlines = true
[[render.scene]]
field = "fieldlines"
)");
  EXPECT_TRUE(r.ok());
  return r.config;
}

std::vector<proto::Gradient> gradients(const proto::DisplayList& l) {
  std::vector<proto::Gradient> out;
  for (const auto& item : l.items)
    if (const auto* g = std::get_if<proto::Gradient>(&item)) out.push_back(*g);
  return out;
}

bool has_text(const proto::DisplayList& l, const std::string& s) {
  for (const auto& item : l.items)
    if (const auto* t = std::get_if<proto::Text>(&item); t && t->utf8 == s) return true;
  return false;
}

TEST(FrameOverlay, ColouredLinesGetASecondColorbarBelowTheScenes) {
  const Config c = islands("levels = 8");
  const FrameSetupResult f = resolve_frame_setup(c, 0.0);
  ASSERT_FALSE(f.error.has_value());
  const CanvasLayout layout = frame_canvas_layout(c);
  const SceneConfig& scene = c.render.scenes[0];
  const std::vector<proto::Rgba> colors = colorbar_colors(scene, 64);
  const FrameOverlayBuild one = build_frame_overlay(f.setup, c.render, layout, scene, colors);
  const std::optional<LinesColorbar> lines = lines_colorbar(scene, c.render.fieldlines, 0.25, 2.5, 64);
  ASSERT_TRUE(lines.has_value());
  const FrameOverlayBuild two = build_frame_overlay(f.setup, c.render, layout, scene, colors, &*lines);
  EXPECT_TRUE(two.warning.empty()) << two.warning;
  const std::vector<proto::Gradient> single = gradients(one.list), g = gradients(two.list);
  ASSERT_EQ(single.size(), 1u);
  ASSERT_EQ(g.size(), 2u);
  const proto::Gradient& whole = single[0];
  EXPECT_GE(g[0].y0, whole.y0);
  EXPECT_LT(g[0].y1, g[1].y0) << "the scene's bar above the lines'";
  EXPECT_LE(g[1].y1, whole.y1);
  EXPECT_GT(g[1].y1 - g[1].y0, 0.3f * (whole.y1 - whole.y0));
  EXPECT_TRUE(has_text(two.list, "N"));
  EXPECT_TRUE(has_text(two.list, "|B| (lines)"));
  EXPECT_TRUE(has_text(two.list, "2.5")) << "the lines' range ends as ticks";

  // A frame too short for two bars of six tick fonts: the scene's alone.
  Config small = c;
  small.render.width = 128;
  small.render.height = 64;
  const CanvasLayout tight = frame_canvas_layout(small);
  const FrameSetupResult fs = resolve_frame_setup(small, 0.0);
  EXPECT_EQ(gradients(build_frame_overlay(fs.setup, small.render, tight, scene, colors, &*lines).list).size(), 1u);

  // One colour for all lines, or no lines over the scene: nothing to explain.
  const Config mono = islands("color = [1.0, 1.0, 1.0]");
  EXPECT_FALSE(lines_colorbar(mono.render.scenes[0], mono.render.fieldlines, 0.25, 2.5, 64).has_value());
  SceneConfig plain = scene;
  plain.fieldlines = false;
  EXPECT_FALSE(lines_colorbar(plain, c.render.fieldlines, 0.25, 2.5, 64).has_value());
  // A lines-only scene's own colorbar is the lines'.
  EXPECT_FALSE(lines_colorbar(c.render.scenes[1], c.render.fieldlines, 0.25, 2.5, 64).has_value());
}

// On a dome master the lines' bar takes the other bottom corner, at the scene bar's height.
TEST(FrameOverlay, ADomeMastersLinesColorbarTakesTheOtherCorner) {
  const LoadResult r = load_config_string(R"([grid]
resolution = [32, 32, 32]
extent = [[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]]
[render]
resolution = 512
[render.camera]
mode = "dome"
[[render.scene]]
field = "N"
label = "N"
fieldlines = true
)");
  ASSERT_TRUE(r.ok());
  const Config& c = r.config;
  const FrameSetupResult f = resolve_frame_setup(c, 0.0);
  ASSERT_FALSE(f.error.has_value());
  const CanvasLayout layout = frame_canvas_layout(c);
  ASSERT_TRUE(layout.colorbar_in_corner);
  const SceneConfig& scene = c.render.scenes[0];
  const std::optional<LinesColorbar> lines = lines_colorbar(scene, c.render.fieldlines, 0.25, 2.5, 64);
  ASSERT_TRUE(lines.has_value());
  const FrameOverlayBuild o = build_frame_overlay(f.setup, c.render, layout, scene, colorbar_colors(scene, 64), &*lines);
  EXPECT_TRUE(o.warning.empty()) << o.warning;
  const std::vector<proto::Gradient> g = gradients(o.list);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_GT(g[0].x0, 256.0f) << "the scene's bar on the right";
  EXPECT_LT(g[1].x1, 256.0f) << "the lines' bar on the left";
  EXPECT_FLOAT_EQ(g[0].y0, g[1].y0);
  EXPECT_FLOAT_EQ(g[0].y1, g[1].y1);
  EXPECT_TRUE(has_text(o.list, "|B| (lines)"));
}

}  // namespace
}  // namespace helio

namespace helio {
namespace {

// A fixed 3D view's canvas grows by what its axes reach past the region, no more: less than
// the uniform margins a moving view keeps, and still holding every label.
TEST(FrameOverlay, AFixedVolumeCanvasIsSizedToItsAxes) {
  const std::string base = R"([grid]
resolution = [16, 16, 16]
extent = [[0.0, 10.0], [0.0, 10.0], [0.0, 10.0]]
[render]
width = 512
height = 512
axes = true
[[render.scene]]
field = "N"
min = 0.0
max = 1.0
)";
  const LoadResult still = load_config_string(base);
  const LoadResult moving = load_config_string(base + "[render.moving_view]\nvelocity = [0.1, 0.0, 0.0]\n");
  ASSERT_TRUE(still.ok() && moving.ok());
  const CanvasLayout a = frame_canvas_layout(still.config), b = frame_canvas_layout(moving.config);
  EXPECT_LT(a.width, b.width);
  EXPECT_LT(a.height, b.height);
  const FrameSetupResult f = resolve_frame_setup(still.config, 0.0);
  ASSERT_FALSE(f.error.has_value());
  const FrameOverlayBuild o = build_frame_overlay(f.setup, still.config.render, a, still.config.render.scenes[0],
                                                  colorbar_colors(still.config.render.scenes[0], 64));
  const BoxF e = overlay_extent(o.list);
  EXPECT_GE(e.x0, 0.0f);
  EXPECT_GE(e.y0, 0.0f);
  EXPECT_LE(e.x1, static_cast<float>(a.width));
  EXPECT_LE(e.y1, static_cast<float>(a.height));
}

}  // namespace
}  // namespace helio
