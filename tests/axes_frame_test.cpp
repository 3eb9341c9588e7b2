// The axes as written frames: rendered data, the run's overlay (frame_overlay) drawn by the
// compositor's rasterizer, for every mode.
//  - The overlay does not depend on the decomposition: the display list a 1-block run sends
//    equals the split run's, and the pixels the overlay changes are the same set.
//  - Labels stay readable: every tick label and name lies inside the canvas and no two
//    overlap, at 256^2 and on a 4096^2 frame (measured with the compositor's own font).
//  - Artifacts for a person to look at: HELIO_BINARY_DIR/test-artifacts/axes_*.png.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "compositor/overlay_raster.hpp"
#include "tests/frame_render.hpp"
#include "tests/overlay_boxes.hpp"

namespace helio::test {
namespace {

constexpr const char* kFlat = R"(
[simulation]
name = "axes_flat"
[grid]
resolution = [64, 48]
extent = [[-4.0, 4.0], [0.0, 6.0]]
[render]
enable = true
interval = 1
width = 256
height = 256
axes = true
axis_labels = ["x [c/wp]", "y [c/wp]", "z"]
time_label = true
background = [0.08, 0.08, 0.1]
[[render.scene]]
field = "N"
colormap = "inferno"
label = "density"
)";

constexpr const char* kPolar = R"(
[simulation]
name = "axes_polar"
[grid]
resolution = [48, 64]
extent = [[1.0, 10.0], [0.0, 3.141592653589793]]
[grid.metric]
metric = "spherical"
[render]
enable = true
interval = 1
width = WIDTH
height = 256
axes = true
mirror = MIRROR
time_label = true
background = [0.05, 0.05, 0.08]
[[render.scene]]
field = "N"
colormap = "viridis"
label = "density"
)";

constexpr const char* kVolume = R"(
[simulation]
name = "axes_volume"
[grid]
resolution = [48, 48, 48]
extent = [[0.0, 4.0], [-1.0, 1.0], [0.0, 2.0]]
[render]
enable = true
interval = 1
width = 256
height = 256
axes = true
wire = "rgba16f"
time_label = true
background = [0.1, 0.1, 0.12]
[render.volume]
samples = 200
early_term_alpha = 1.0  # a block sees only its own alpha: stopping early would differ by split
[[render.scene]]
field = "N"
colormap = "plasma"
alpha = [[0.0, 0.0], [0.4, 0.0], [1.0, 0.08]]
)";

std::string polar(bool mirror) {
  std::string t = kPolar;
  t.replace(t.find("MIRROR"), 6, mirror ? "true" : "false");
  t.replace(t.find("WIDTH"), 5, mirror ? "256" : "144");
  return t;
}

// Smooth test data over the grid's cells, in [0, 1].
GlobalField field_for(const Config& cfg) {
  const GridConfig& g = cfg.simulation.grid;
  CellBox box;
  for (int a = 0; a < g.dim(); ++a) box.n[a] = g.resolution[static_cast<std::size_t>(a)];
  const int dim = g.dim();
  const double nx = static_cast<double>(box.n[0]), ny = static_cast<double>(box.n[1]), nz = static_cast<double>(box.n[2]);
  return make_field(box, dim, [=](double x, double y, double z) {
    const double u = x / nx, v = y / ny, w = dim == 3 ? z / nz : 0.5;
    return 0.5 + 0.5 * std::sin(6.0 * u + 1.0) * std::cos(5.0 * v) * std::cos(3.0 * w);
  });
}

struct Case {
  const char* name;
  std::string toml;
  std::array<std::vector<std::int64_t>, 3> cuts;
};

std::vector<Case> cases() {
  return {
      {"flat", kFlat, {{{20, 41}, {30}, {}}}},
      {"polar_mirrored", polar(true), {{{16, 30}, {20, 44}, {}}}},
      {"polar_half_disk", polar(false), {{{16, 30}, {20, 44}, {}}}},
      {"volume_orthographic", kVolume, {{{20}, {25}, {14}}}},
      {"volume_perspective",
       std::string(kVolume) + "[render.camera]\nmode = \"perspective\"\nposition = [6.0, -4.0, 3.5]\nfov = 40.0\n",
       {{{20}, {25}, {14}}}},
  };
}

// Pixels whose float value the overlay changed.
std::vector<bool> overlay_mask(const FullFrame& f) {
  std::vector<bool> m(f.with_overlay.rgb.size() / 3);
  for (std::size_t p = 0; p < m.size(); ++p)
    for (int c = 0; c < 3; ++c)
      if (std::fabs(f.with_overlay.rgb[3 * p + c] - f.without_overlay.rgb[3 * p + c]) > 1e-6f) m[p] = true;
  return m;
}

TEST(AxesFrames, OverlayPixelsDoNotMoveBetweenOneAndManyBlocks) {
  for (const Case& c : cases()) {
    const Config cfg = load_config(c.toml);
    const GlobalField field = field_for(cfg);
    const FullFrame one = render_full_frame(cfg, field, {field.box});
    const FullFrame many = render_full_frame(cfg, field, split_at(field.box, c.cuts));
    EXPECT_EQ(one.overlay, many.overlay) << c.name;
    const std::vector<bool> m1 = overlay_mask(one), mn = overlay_mask(many);
    ASSERT_EQ(m1.size(), mn.size());
    std::int64_t inked = 0, moved = 0;
    for (std::size_t p = 0; p < m1.size(); ++p) {
      inked += m1[p];
      moved += m1[p] != mn[p];
    }
    const ImageDiff d = compare(one.image, many.image);
    std::printf("[axes frame] %-20s canvas %dx%d, %lld overlay px, %lld moved; frames differ by %s\n", c.name,
                one.layout.width, one.layout.height, static_cast<long long>(inked), static_cast<long long>(moved),
                d.summary().c_str());
    EXPECT_GT(inked, 500) << c.name;
    EXPECT_EQ(moved, 0) << c.name;
    EXPECT_LE(d.max_lsb, 1) << c.name;
    save_artifact(one.image, std::string("axes_") + c.name);
  }
}

// Every 0- or 90-degree label inside the canvas and apart from the others.
void expect_readable(const CanvasLayout& l, const proto::DisplayList& list, const char* name) {
  Font font;
  ASSERT_TRUE(font.ok());
  std::vector<testing::Box> boxes;
  std::vector<std::string> texts;
  for (const auto& item : list.items) {
    const auto* t = std::get_if<proto::Text>(&item);
    if (!t || (t->angle_deg != 0.0f && t->angle_deg != 90.0f)) continue;
    const testing::Box b = testing::expected_ink_box(font, *t);
    EXPECT_TRUE(b.inside(0, 0, l.width, l.height))
        << name << ": \"" << t->utf8 << "\" at (" << b.x0 << ", " << b.y0 << ")-(" << b.x1 << ", " << b.y1
        << ") leaves the " << l.width << "x" << l.height << " canvas";
    for (std::size_t i = 0; i < boxes.size(); ++i)
      EXPECT_FALSE(boxes[i].overlaps(b)) << name << ": \"" << texts[i] << "\" and \"" << t->utf8 << "\" overlap";
    boxes.push_back(b);
    texts.push_back(t->utf8);
  }
  EXPECT_GT(boxes.size(), 8u) << name;
}

TEST(AxesFrames, LabelsStayOnTheCanvasAndApart) {
  for (const Case& c : cases()) {
    if (std::string(c.name).rfind("volume", 0) == 0) continue;  // rotated labels: see Axes3d tests
    const Config cfg = load_config(c.toml);
    const CanvasLayout l = frame_canvas_layout(cfg);
    const FrameOverlayBuild o = frame_overlay_at(cfg, l, 1.25);
    expect_readable(l, o.list, c.name);
  }
}

// Each text drawn alone with the compositor's rasterizer: its solid ink inside the canvas and
// off its 1-pixel edge, and apart from every other text's, with a gap (each ink grown by a fifth
// of the tick font stays clear of every other's: touching labels read as one, "10" and "10" as
// "1010").
void expect_ink_apart(const CanvasLayout& l, const proto::DisplayList& list, Font& font, const std::string& name,
                      std::size_t at_least) {
  std::vector<std::vector<bool>> inks;
  std::vector<std::string> texts;
  const int r = std::max(1, static_cast<int>(std::lround(0.2 * l.style.tick_font_px)));
  for (const auto& item : list.items) {
    const auto* t = std::get_if<proto::Text>(&item);
    if (!t) continue;
    RgbImage alone(l.width, l.height, 0.0f, 0.0f, 0.0f);
    proto::DisplayList one;
    proto::Text white = *t;
    white.color = {1, 1, 1, 1};
    one.items.push_back(white);
    ASSERT_EQ(draw_display_list(alone, one, font), "");
    std::vector<bool> ink(static_cast<std::size_t>(l.width) * l.height);
    std::size_t solid = 0, on_edge = 0;
    for (int y = 0; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * l.width + x;
        ink[p] = alone.rgb[3 * p] > 0.5f;  // solid ink, not its fringe
        solid += ink[p];
        on_edge += ink[p] && (x == 0 || y == 0 || x == l.width - 1 || y == l.height - 1);
      }
    // A text cut by the canvas leaves ink on its edge (or none at all, wholly outside).
    EXPECT_GT(solid, 0u) << name << ": \"" << t->utf8 << "\" draws nothing (off the canvas?)";
    EXPECT_EQ(on_edge, 0u) << name << ": \"" << t->utf8 << "\" touches the canvas edge";
    std::vector<bool> grown(ink.size());
    for (int y = 0; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x)
        if (ink[static_cast<std::size_t>(y) * l.width + x])
          for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
              const int X = x + dx, Y = y + dy;
              if (X >= 0 && Y >= 0 && X < l.width && Y < l.height) grown[static_cast<std::size_t>(Y) * l.width + X] = true;
            }
    for (std::size_t i = 0; i < inks.size(); ++i) {
      std::size_t near = 0;
      for (std::size_t p = 0; p < ink.size(); ++p) near += grown[p] && inks[i][p];
      EXPECT_EQ(near, 0u) << name << ": \"" << texts[i] << "\" and \"" << t->utf8 << "\" come within " << r
                          << " px of each other (" << near << " px)";
    }
    inks.push_back(std::move(ink));
    texts.push_back(t->utf8);
  }
  EXPECT_GE(inks.size(), at_least) << name;
}

// The 3D axes' labels turn with their edges, so their ink is found by drawing each alone with
// the compositor's rasterizer: no two texts of the overlay (tick labels, names, colorbar,
// time) come near each other's solid ink. The
// cube seen along its diagonal (the default view) has two annotated edges meeting at its
// bottom corner, where both end labels ("10") used to print over each other.
TEST(AxesFrames, RotatedLabelsKeepAGap) {
  std::vector<std::pair<std::string, std::string>> views;
  for (const Case& c : cases())
    if (std::string(c.name).rfind("volume", 0) == 0) views.emplace_back(c.name, c.toml);
  std::string cube = kVolume;  // as examples/turbulence_volume.toml
  cube.replace(cube.find("extent = [[0.0, 4.0], [-1.0, 1.0], [0.0, 2.0]]"), 46,
               "extent = [[0.0, 10.0], [0.0, 10.0], [0.0, 10.0]]");
  for (const char* size : {"256", "512"}) {
    std::string c = cube;
    c.replace(c.find("width = 256"), 11, std::string("width = ") + size);
    c.replace(c.find("height = 256"), 12, std::string("height = ") + size);
    views.emplace_back(std::string("cube_default_view_") + size, c);
  }
  Font font;
  ASSERT_TRUE(font.ok());
  for (const auto& [name, toml] : views) {
    const Config cfg = load_config(toml);
    const CanvasLayout l = frame_canvas_layout(cfg);
    expect_ink_apart(l, frame_overlay_at(cfg, l, 1.25).list, font, name, 9);
  }
}

// Every example as it ships, every scene, at t = 0 and t = 10 (the time label's width changes): no two texts of
// the overlay come near each other's ink, and none leaves the canvas or crosses its edge.
TEST(AxesFrames, EveryExampleKeepsItsLabelsApartAndOnTheCanvas) {
  Font font;
  ASSERT_TRUE(font.ok());
  int examples = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HELIO_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() != ".toml") continue;
    ++examples;
    std::ifstream in(e.path());
    const std::string toml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Config cfg = load_config(toml);
    const CanvasLayout l = frame_canvas_layout(cfg);
    for (std::size_t scene = 0; scene < cfg.render.scenes.size(); ++scene)
      for (double t : {0.0, 10.0}) {
        const std::string name = e.path().stem().string() + " scene " + std::to_string(scene) + " t " + std::to_string(t);
        expect_ink_apart(l, frame_overlay_at(cfg, l, t, scene).list, font, name, 3);
      }
  }
  EXPECT_GE(examples, 8);
}

TEST(AxesFrames, ReadableAt4096) {
  // The display list of a 4096^2 Cartesian frame, and one overlay-only image of it.
  std::string text = kFlat;
  text.replace(text.find("width = 256"), 11, "width = 4096");
  text.replace(text.find("height = 256"), 12, "height = 4096");
  const Config cfg = load_config(text);
  const CanvasLayout l = frame_canvas_layout(cfg);
  const FrameOverlayBuild o = frame_overlay_at(cfg, l, 12.5);
  expect_readable(l, o.list, "flat 4096");
  int ticks = 0;
  for (const auto& item : o.list.items)
    if (const auto* t = std::get_if<proto::Text>(&item)) {
      EXPECT_GE(t->size_px, 0.02f * 4096) << t->utf8;  // about 90 px: the same share as at 256
      ticks += t->anchor == proto::Anchor::top || t->anchor == proto::Anchor::right;
    }
  EXPECT_GE(ticks, 10);
  Font font;
  RgbImage frame(l.width, l.height, 0.08f, 0.08f, 0.1f);
  EXPECT_EQ(draw_display_list(frame, o.list, font), "");
  save_artifact(to_rgb8(frame), "axes_overlay_4096");
}

TEST(AxesFrames, DomeMastersHaveNoAxesAndStaySquare) {
  const std::string dome = std::string(kVolume) + "[render.camera]\nmode = \"dome\"\ndome_fov = 180.0\n";
  const Config cfg = load_config(dome);
  ASSERT_TRUE(cfg.render.axes);
  std::string off = dome;
  off.replace(off.find("axes = true"), 11, "axes = false");
  const Config bare = load_config(off);
  const GlobalField field = field_for(cfg);
  const FullFrame f = render_full_frame(cfg, field, split_at(field.box, {{{20}, {25}, {14}}}));
  EXPECT_EQ(f.layout.width, 256);
  EXPECT_EQ(f.layout.height, 256);
  // The overlay is the colorbar (inside) and the time label only: what it is without axes.
  const CanvasLayout lb = frame_canvas_layout(bare);
  EXPECT_EQ(f.overlay, frame_overlay_at(bare, lb, 0.0).list);
  save_artifact(f.image, "dome_fisheye");
}

}  // namespace
}  // namespace helio::test
