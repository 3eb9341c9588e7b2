#include "sim_side/overlay/axes_cartesian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace helio {
namespace {

CanvasLayout layout_with_axes(int w, int h) {
  CanvasOptions o;
  o.colorbar = false;
  const AxesMargins m = cartesian_axes_margins(annotation_style(h, o.background));
  o.margin_left = m.left;
  o.margin_right = m.right;
  o.margin_top = m.top;
  o.margin_bottom = m.bottom;
  return layout_canvas(w, h, o);
}

std::vector<proto::Text> texts(const proto::DisplayList& l) {
  std::vector<proto::Text> out;
  for (const auto& item : l.items)
    if (const auto* t = std::get_if<proto::Text>(&item)) out.push_back(*t);
  return out;
}

std::vector<proto::Polyline> lines(const proto::DisplayList& l) {
  std::vector<proto::Polyline> out;
  for (const auto& item : l.items)
    if (const auto* p = std::get_if<proto::Polyline>(&item)) out.push_back(*p);
  return out;
}

const proto::Text* find_text(const std::vector<proto::Text>& ts, const std::string& s) {
  for (const auto& t : ts)
    if (t.utf8 == s) return &t;
  return nullptr;
}

TEST(CartesianAxes, TicksSitOverTheirWorldValues) {
  // Window [0, 10] x [0, 5] on 200 x 100 pixels: 20 px per unit on both axes.
  const CanvasLayout l = layout_with_axes(200, 100);
  proto::DisplayList list;
  AxesSpec spec;
  spec.names = {"x [c/wp]", "y", "z"};
  append_cartesian_axes(list, l, Window{{0, 0}, {10, 5}}, spec);
  const auto ts = texts(list);
  const float x0 = static_cast<float>(l.region.x), y0 = static_cast<float>(l.region.y);
  // x: step 2 (10 / 5), labels below the region at x0 + 20 v, anchored at their top centre.
  for (int v : {0, 2, 4, 6, 8, 10}) {
    const proto::Text* t = find_text(ts, std::to_string(v));
    ASSERT_NE(t, nullptr) << v;
    // "0", "2", "4" are also y labels; pick the one hanging below the region.
    const proto::Text* below = nullptr;
    for (const auto& c : ts)
      if (c.utf8 == std::to_string(v) && c.anchor == proto::Anchor::top) below = &c;
    ASSERT_NE(below, nullptr) << v;
    EXPECT_NEAR(below->x, x0 + 20 * v, 0.5f) << v;
    EXPECT_GT(below->y, static_cast<float>(l.region.bottom()) + l.style.tick_px);
  }
  // y: step 1 (5 / 5), labels left of the region at y0 + 20 (5 - v), right-aligned.
  for (int v : {0, 1, 2, 3, 4, 5}) {
    const proto::Text* left = nullptr;
    for (const auto& c : ts)
      if (c.utf8 == std::to_string(v) && c.anchor == proto::Anchor::right) left = &c;
    ASSERT_NE(left, nullptr) << v;
    EXPECT_NEAR(left->y, y0 + 20 * (5 - v), 0.5f) << v;
    EXPECT_LT(left->x, static_cast<float>(l.region.x) - l.style.tick_px);
  }
  // Tick marks: vertical strokes below the region at the same columns, pointing out of it.
  int x_ticks = 0;
  for (const auto& p : lines(list)) {
    if (p.points.size() != 2 || p.points[0].x != p.points[1].x) continue;
    ++x_ticks;
    EXPECT_GE(p.points[0].y, static_cast<float>(l.region.bottom()));
    EXPECT_GT(p.points[1].y, p.points[0].y);
  }
  EXPECT_EQ(x_ticks, 6);
  // Names: x centred under the region, y reading upwards left of the labels.
  const proto::Text* xn = find_text(ts, "x [c/wp]");
  const proto::Text* yn = find_text(ts, "y");
  ASSERT_TRUE(xn && yn);
  EXPECT_NEAR(xn->x, x0 + 100, 0.5f);
  EXPECT_GT(xn->y, l.region.bottom());
  EXPECT_EQ(yn->angle_deg, 90.0f);
  EXPECT_LT(yn->x, l.region.x);
  EXPECT_GT(yn->x, 0.0f);
  EXPECT_NEAR(yn->y, y0 + 50, 0.5f);
}

TEST(CartesianAxes, OffsetWindowAndFewerTicksWhenLabelsWouldTouch) {
  // [-3.7, 1.2] at 100 px: step 1 -> -3, -2, -1, 0, 1 at x0 + (v + 3.7) * 100 / 4.9.
  const CanvasLayout l = layout_with_axes(100, 100);
  proto::DisplayList list;
  AxesSpec spec;
  append_cartesian_axes(list, l, Window{{-3.7, 100.0}, {1.2, 104.9}}, spec);
  const auto ts = texts(list);
  for (int v : {-3, -2, -1, 0, 1}) {
    const proto::Text* t = nullptr;
    for (const auto& c : ts)
      if (c.utf8 == std::to_string(v) && c.anchor == proto::Anchor::top) t = &c;
    ASSERT_NE(t, nullptr) << v;
    EXPECT_NEAR(t->x, l.region.x + (v + 3.7) * 100 / 4.9, 0.5) << v;
  }
  // y from 100 to 104.9: labels "100" .. "104" fit the 3.6 em room.
  EXPECT_NE(find_text(ts, "104"), nullptr);

  // 40 ticks asked on a 100 px axis: thinned until the labels keep apart.
  proto::DisplayList dense;
  spec.target_ticks = 40;
  append_cartesian_axes(dense, l, Window{{0, 0}, {1000, 1000}}, spec);
  std::vector<float> xs;
  for (const auto& c : texts(dense))
    if (c.anchor == proto::Anchor::top && c.size_px == l.style.tick_font_px) xs.push_back(c.x);
  ASSERT_GE(xs.size(), 2u);
  EXPECT_LT(xs.size(), 10u);
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_GE(xs[i] - xs[i - 1], 3 * l.style.tick_font_px);
}

TEST(CartesianAxes, ScaleWithTheImageFrom256To4096) {
  const CanvasLayout small = layout_with_axes(256, 256), big = layout_with_axes(4096, 4096);
  EXPECT_EQ(small.style.tick_font_px, 9.0f);  // the legible minimum
  EXPECT_NEAR(big.style.tick_font_px, 0.022f * 4096, 1e-3);
  // Margins hold the labels at both sizes, and grow with the fonts.
  const AxesMargins ms = cartesian_axes_margins(small.style), mb = cartesian_axes_margins(big.style);
  EXPECT_NEAR(static_cast<double>(mb.left) / ms.left, big.style.tick_font_px / small.style.tick_font_px, 0.5);
  proto::DisplayList a, b;
  const Window w{{-1, -1}, {1, 1}};
  append_cartesian_axes(a, small, w, AxesSpec{});
  append_cartesian_axes(b, big, w, AxesSpec{});
  const auto ta = texts(a), tb = texts(b);
  ASSERT_EQ(ta.size(), tb.size());
  const double font_ratio = big.style.tick_font_px / small.style.tick_font_px;  // 10
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].utf8, tb[i].utf8);
    const bool below = ta[i].anchor == proto::Anchor::top;  // x labels and the x name
    ASSERT_EQ(ta[i].anchor, tb[i].anchor) << ta[i].utf8;
    // Along its axis a label sits at the same place relative to the region, 16 times farther
    // out (within the half-pixel stroke snapping); across, its offset grows with the fonts.
    if (below) {
      EXPECT_NEAR((tb[i].x - big.region.x) / 16.0, ta[i].x - small.region.x, 0.6) << ta[i].utf8;
      EXPECT_NEAR((tb[i].y - big.region.bottom()) / font_ratio, ta[i].y - small.region.bottom(),
                  0.15 * (ta[i].y - small.region.bottom()))
          << ta[i].utf8;
    } else {
      EXPECT_NEAR((tb[i].y - big.region.y) / 16.0, ta[i].y - small.region.y, 0.6) << ta[i].utf8;
      EXPECT_NEAR((big.region.x - tb[i].x) / font_ratio, small.region.x - ta[i].x, 0.15 * (small.region.x - ta[i].x))
          << ta[i].utf8;
    }
    EXPECT_GE(tb[i].size_px, 80.0f);
    EXPECT_GE(ta[i].size_px, 9.0f);
    // Everything starts inside the canvas.
    EXPECT_GE(tb[i].x, 0.0f);
    EXPECT_LE(tb[i].x, static_cast<float>(big.width));
    EXPECT_LE(tb[i].y, static_cast<float>(big.height));
  }
}

}  // namespace
}  // namespace helio
