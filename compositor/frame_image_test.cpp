#include "compositor/frame_image.hpp"

#include <gtest/gtest.h>

#include <map>

namespace helio {
namespace {

proto::SessionBegin session() {
  proto::SessionBegin s;
  s.simulation_name = "run1";
  s.region_width = 4;
  s.region_height = 3;
  s.canvas_width = 7;
  s.canvas_height = 5;
  s.region_x = 2;
  s.region_y = 1;
  s.background = {0.2f, 0.4f, 0.6f};
  s.scenes = {proto::SceneInfo{.prefix = "N_", .label = "", .field = "N", .min = 0.5, .max = 2e3,
                               .log = true, .colormap = "viridis"}};
  return s;
}

// The region lands at its offset; outside it the canvas is the background; inside, a tile
// pixel is composited as c + (1 - a) * background, and region pixels the tile does not cover
// are the background too.
TEST(FrameImage, RegionSitsAtItsOffsetInTheCanvas) {
  FloatTile t = transparent_tile({1, 1, 1, 1});  // region pixel (1, 1) -> canvas (3, 2)
  t.rgba = {0.5f, 0.0f, 0.25f, 0.5f};
  Font font;
  ASSERT_TRUE(font.ok());
  const RgbImage img = compose_frame(t, session(), nullptr, font, nullptr);
  ASSERT_EQ(img.width, 7);
  ASSERT_EQ(img.height, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      const float* p = img.pixel(x, y);
      if (x == 3 && y == 2) {
        EXPECT_FLOAT_EQ(p[0], 0.5f + 0.5f * 0.2f);
        EXPECT_FLOAT_EQ(p[1], 0.0f + 0.5f * 0.4f);
        EXPECT_FLOAT_EQ(p[2], 0.25f + 0.5f * 0.6f);
      } else {
        EXPECT_FLOAT_EQ(p[0], 0.2f) << x << "," << y;
        EXPECT_FLOAT_EQ(p[1], 0.4f) << x << "," << y;
        EXPECT_FLOAT_EQ(p[2], 0.6f) << x << "," << y;
      }
    }
}

// Overlay coordinates are canvas pixels: an opaque rectangle over canvas pixel (0, 0), which
// lies outside the region, paints exactly that pixel.
TEST(FrameImage, OverlayIsDrawnInCanvasPixels) {
  proto::DisplayList list;
  proto::FilledRect r;
  r.x0 = 0;
  r.y0 = 0;
  r.x1 = 1;
  r.y1 = 1;
  r.color = {1, 0, 0, 1};
  list.items.push_back(r);
  Font font;
  std::string err = "not set";
  const RgbImage img = compose_frame({}, session(), &list, font, &err);
  EXPECT_EQ(err, "");
  EXPECT_FLOAT_EQ(img.pixel(0, 0)[0], 1.0f);
  EXPECT_FLOAT_EQ(img.pixel(0, 0)[1], 0.0f);
  EXPECT_FLOAT_EQ(img.pixel(1, 0)[0], 0.2f);

  proto::FilledRect bad = r;
  bad.color.a = 2;  // outside [0, 1]
  list.items = {bad};
  const RgbImage untouched = compose_frame({}, session(), &list, font, &err);
  EXPECT_NE(err, "");
  EXPECT_FLOAT_EQ(untouched.pixel(0, 0)[0], 0.2f);
}

TEST(FrameImage, TextChunksDescribeTheFrame) {
  const std::vector<PngText> text = frame_text(session(), 0, 120, 3.5, {});
  std::map<std::string, std::string> m;
  for (const PngText& t : text) m[t.key] = t.value;
  EXPECT_EQ(m["time"], "3.5");
  EXPECT_EQ(m["cycle"], "120");
  EXPECT_EQ(m["scene"], "0");
  EXPECT_EQ(m["field"], "N");
  EXPECT_EQ(m["min"], "0.5");
  EXPECT_EQ(m["max"], "2000");
  EXPECT_EQ(m["log"], "true");
  EXPECT_EQ(m["colormap"], "viridis");
  EXPECT_EQ(m.count("incomplete"), 0u);

  std::map<std::string, std::string> inc;
  for (const PngText& t : frame_text(session(), 0, 1, 0.1, {3, 5})) inc[t.key] = t.value;
  EXPECT_EQ(inc["incomplete"], "missing sim ranks: 3, 5");
  EXPECT_EQ(inc["time"], "0.1");
  std::map<std::string, std::string> both, overlay_only;
  for (const PngText& t : frame_text(session(), 0, 1, 0.1, {4}, true)) both[t.key] = t.value;
  for (const PngText& t : frame_text(session(), 0, 1, 0.1, {}, true)) overlay_only[t.key] = t.value;
  EXPECT_EQ(both["incomplete"], "missing sim ranks: 4; missing overlay");
  EXPECT_EQ(overlay_only["incomplete"], "missing overlay");

  // A frame's overlay carries the range its colours map (automatic ranges move per frame).
  proto::FrameOverlay o;
  o.range_min = -0.125;
  o.range_max = 37.5;
  std::map<std::string, std::string> own;
  for (const PngText& t : frame_text(session(), 0, 1, 0.1, {}, false, &o)) own[t.key] = t.value;
  EXPECT_EQ(own["min"], "-0.125");
  EXPECT_EQ(own["max"], "37.5");
}

TEST(FrameImage, RankListsJoinRunsAndStayShort) {
  EXPECT_EQ(rank_list({}), "");
  EXPECT_EQ(rank_list({2}), "2");
  EXPECT_EQ(rank_list({0, 1, 2, 5, 7, 8}), "0-2, 5, 7-8");
  std::vector<std::uint32_t> every_other;
  for (std::uint32_t r = 0; r < 1000; r += 2) every_other.push_back(r);
  const std::string s = rank_list(every_other);
  EXPECT_NE(s.find("126, ... (500 ranks)"), std::string::npos) << s;
  EXPECT_LT(s.size(), 400u);
}

}  // namespace
}  // namespace helio
