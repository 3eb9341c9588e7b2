#include "sim_side/overlay/axes_polar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace helio {
namespace {

const std::string kPiSign = "\xcf\x80";

CanvasLayout layout_for(int w, int h, bool mirror) {
  CanvasOptions o;
  o.colorbar = false;
  const AxesMargins m = polar_axes_margins(annotation_style(h, o.background), mirror);
  o.margin_left = m.left;
  o.margin_right = m.right;
  o.margin_top = m.top;
  o.margin_bottom = m.bottom;
  return layout_canvas(w, h, o);
}

std::vector<proto::Text> texts_named(const proto::DisplayList& l, const std::string& s) {
  std::vector<proto::Text> out;
  for (const auto& item : l.items)
    if (const auto* t = std::get_if<proto::Text>(&item); t && t->utf8 == s) out.push_back(*t);
  return out;
}

TEST(PolarAxes, PiFractionLabels) {
  EXPECT_EQ(pi_fraction_label(0, 4), "0");
  EXPECT_EQ(pi_fraction_label(1, 4), kPiSign + "/4");
  EXPECT_EQ(pi_fraction_label(2, 4), kPiSign + "/2");
  EXPECT_EQ(pi_fraction_label(3, 4), "3" + kPiSign + "/4");
  EXPECT_EQ(pi_fraction_label(4, 4), kPiSign);
  EXPECT_EQ(pi_fraction_label(6, 4), "3" + kPiSign + "/2");
  EXPECT_EQ(pi_fraction_label(3, 8), "3" + kPiSign + "/8");
}

TEST(PolarAxes, MirroredDiskTicksAndLabels) {
  // r in [1, 10], the full theta range, mirrored; window [-10, 10]^2 on 200 x 200: 10 px per
  // unit, the centre at region + (100, 100).
  const CanvasLayout l = layout_for(200, 200, true);
  PolarFrame f;
  f.window = {{-10, -10}, {10, 10}};
  f.r_lo = 1;
  f.r_hi = 10;
  f.theta_lo = 0;
  f.theta_hi = std::numbers::pi;
  proto::DisplayList list;
  append_polar_axes(list, l, f, AxesSpec{});
  const float cx = l.region.x + 100.0f, cy = l.region.y + 100.0f;
  const AnnotationStyle& s = l.style;
  const float out = s.line_px + s.tick_px + s.gap_px;

  // Theta: pi/4 steps; 0 straight up, pi/2 to the right (and mirrored to the left), pi down.
  const auto zero = texts_named(list, "0"), half = texts_named(list, kPiSign + "/2"), pi = texts_named(list, kPiSign);
  ASSERT_EQ(pi.size(), 1u);
  EXPECT_NEAR(pi[0].x, cx, 0.01);
  EXPECT_NEAR(pi[0].y, cy + 100 + out, 0.01);
  EXPECT_EQ(pi[0].anchor, proto::Anchor::top);
  ASSERT_EQ(half.size(), 2u);  // right and mirrored left
  for (const auto& t : half) {
    EXPECT_NEAR(t.y, cy, 0.01);
    const bool right = t.x > cx;
    EXPECT_NEAR(t.x, right ? cx + 100 + out : cx - 100 - out, 0.01);
    EXPECT_EQ(t.anchor, right ? proto::Anchor::left : proto::Anchor::right);
  }
  const auto q3 = texts_named(list, "3" + kPiSign + "/4");
  ASSERT_EQ(q3.size(), 2u);
  for (const auto& t : q3) {
    // Below the centre at 45 degrees: (+-sin, -cos) * (100 + out) on screen.
    EXPECT_NEAR(std::fabs(t.x - cx), (100 + out) * std::sqrt(0.5), 0.01);
    EXPECT_NEAR(t.y - cy, (100 + out) * std::sqrt(0.5), 0.01);
  }
  // R on a ruler below the disk, under the pi label: 0 at the centre's column, 2, ..., 10 at
  // X = +-R (one of the "0" texts is the theta label at the top).
  ASSERT_EQ(zero.size(), 2u);
  const float ruler_labels = zero[0].y > zero[1].y ? zero[0].y : zero[1].y;
  EXPECT_GT(ruler_labels, pi[0].y + 1.0f * s.tick_font_px) << "below the pi label";
  for (int v : {2, 4, 6, 8, 10}) {
    const auto ts = texts_named(list, std::to_string(v));
    ASSERT_EQ(ts.size(), 2u) << v;
    for (const auto& t : ts) {
      EXPECT_NEAR(std::fabs(t.x - cx), 10.0f * v, 0.5f) << v;
      EXPECT_FLOAT_EQ(t.y, ruler_labels) << v;
      EXPECT_EQ(t.anchor, proto::Anchor::top);
    }
  }
  EXPECT_EQ(texts_named(list, "r").size(), 1u);
  EXPECT_EQ(texts_named(list, "\xce\xb8").size(), 1u);  // theta's name
  // Nothing over the data: no backing boxes, every label outside the outer arc, and no line
  // along the symmetry axis (the data runs across it).
  for (const auto& item : list.items) {
    EXPECT_FALSE(std::holds_alternative<proto::FilledRect>(item));
    if (const auto* t = std::get_if<proto::Text>(&item)) {
      EXPECT_GT(std::hypot(t->x - cx, t->y - cy), 100.0f) << t->utf8;
    }
    if (const auto* p = std::get_if<proto::Polyline>(&item)) {
      bool vertical_through_centre = p->points.size() == 2 && std::fabs(p->points[0].x - cx) < 1.0f &&
                                     std::fabs(p->points[1].x - cx) < 1.0f &&
                                     std::fabs(p->points[0].y - p->points[1].y) > 20.0f;
      EXPECT_FALSE(vertical_through_centre) << "a line on the symmetry axis";
    }
  }
  // The bottom margin holds the ruler: every text inside the canvas.
  for (const auto& item : list.items)
    if (const auto* t = std::get_if<proto::Text>(&item)) {
      EXPECT_LT(t->y + s.tick_font_px, l.height) << t->utf8;
    }
}

// A mirrored wedge narrower than its disk: the ruler keeps to the region's width and to the
// bottom margin, below the data (the slice draws the whole domain), its labels thinned so that
// they keep apart at many ticks; fine theta ticks leave no room for theta's name.
TEST(PolarAxes, MirroredWedgeRulerStaysInTheMarginAndApart) {
  const CanvasLayout l = layout_for(300, 200, true);
  PolarFrame f;
  f.r_lo = 1;
  f.r_hi = 10;
  f.theta_lo = 0;
  f.theta_hi = std::numbers::pi / 4;
  f.window = {{-7.5, 0.0}, {7.5, 10.0}};  // X = +-r_hi sin(pi/4) or so, Z = 0..r_hi
  AxesSpec spec;
  spec.target_ticks = 10;
  proto::DisplayList list;
  append_polar_axes(list, l, f, spec);
  std::vector<proto::Text> ruler;
  for (const auto& item : list.items)
    if (const auto* t = std::get_if<proto::Text>(&item); t && t->anchor == proto::Anchor::top && t->y > l.region.bottom())
      ruler.push_back(*t);
  ASSERT_GE(ruler.size(), 3u);
  std::sort(ruler.begin(), ruler.end(), [](const proto::Text& a, const proto::Text& b) { return a.x < b.x; });
  const float em = l.style.tick_font_px;
  for (std::size_t i = 0; i < ruler.size(); ++i) {
    EXPECT_GE(ruler[i].x, l.region.x - 0.5f) << ruler[i].utf8;
    EXPECT_LE(ruler[i].x, l.region.right() + 0.5f) << ruler[i].utf8;
    EXPECT_LT(ruler[i].y + em, l.height) << ruler[i].utf8;
    if (i > 0) {
      // Label centres at least their half widths and 0.5 em apart (4 em covers "10" twice).
      EXPECT_GE(ruler[i].x - ruler[i - 1].x, 1.6f * em) << ruler[i - 1].utf8 << " " << ruler[i].utf8;
    }
  }
  // Every polyline of the ruler (its line and ticks) below the region.
  int below = 0;
  for (const auto& item : list.items)
    if (const auto* p = std::get_if<proto::Polyline>(&item))
      if (p->points.size() == 2 && p->points[0].y > l.region.bottom() && p->points[1].y > l.region.bottom()) ++below;
  EXPECT_GE(below, 4);
  EXPECT_TRUE(texts_named(list, "\xce\xb8").empty());
}

TEST(PolarAxes, HalfDiskPutsTheRAxisOnTheLeftEdge) {
  // Without mirror: X in [0, 10], Z in [-10, 10] on 100 x 200: the axis is the left edge.
  const CanvasLayout l = layout_for(100, 200, false);
  PolarFrame f;
  f.window = {{0, -10}, {10, 10}};
  f.r_lo = 2;
  f.r_hi = 10;
  f.theta_lo = 0;
  f.theta_hi = std::numbers::pi;
  f.mirror = false;
  proto::DisplayList list;
  append_polar_axes(list, l, f, AxesSpec{});
  for (int v : {4, 10}) {
    const auto ts = texts_named(list, std::to_string(v));
    ASSERT_EQ(ts.size(), 2u);
    for (const auto& t : ts) {
      EXPECT_LT(t.x, static_cast<float>(l.region.x) - l.style.tick_px);  // in the margin
      EXPECT_GT(t.x, 0.0f);
    }
  }
  EXPECT_EQ(texts_named(list, kPiSign + "/2").size(), 1u);  // no mirrored copy
  const auto name = texts_named(list, "r");
  ASSERT_EQ(name.size(), 1u);
  EXPECT_EQ(name[0].angle_deg, 90.0f);
  EXPECT_GT(name[0].x, 0.0f);
  for (const auto& item : list.items) EXPECT_FALSE(std::holds_alternative<proto::FilledRect>(item));
}

TEST(PolarAxes, TickDensityAndCroppedRange) {
  const CanvasLayout l = layout_for(200, 200, true);
  PolarFrame f;
  f.window = {{-10, -10}, {10, 10}};
  f.r_hi = 10;
  f.theta_hi = std::numbers::pi;
  AxesSpec spec;
  spec.target_ticks = 8;  // pi / 8 steps
  proto::DisplayList dense;
  append_polar_axes(dense, l, f, spec);
  EXPECT_EQ(texts_named(dense, "3" + kPiSign + "/8").size(), 2u);
  spec.target_ticks = 2;  // pi / 2 steps
  proto::DisplayList sparse;
  append_polar_axes(sparse, l, f, spec);
  EXPECT_TRUE(texts_named(sparse, kPiSign + "/4").empty());
  EXPECT_EQ(texts_named(sparse, kPiSign + "/2").size(), 2u);
  // A cropped wedge marks only its own range.
  f.theta_lo = std::numbers::pi / 4;
  f.theta_hi = std::numbers::pi / 2;
  proto::DisplayList wedge;
  append_polar_axes(wedge, l, f, AxesSpec{});
  EXPECT_TRUE(texts_named(wedge, "3" + kPiSign + "/4").empty());
  EXPECT_FALSE(texts_named(wedge, kPiSign + "/4").empty());
}

}  // namespace
}  // namespace helio
