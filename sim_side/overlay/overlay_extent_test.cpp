// overlay_extent: lines widened by half their width, rectangles as given, and texts boxed by
// their width estimate about their anchor, turned as drawn (90 degrees reads upwards).
#include "sim_side/overlay/overlay_extent.hpp"

#include <gtest/gtest.h>

#include "sim_side/overlay/text_width.hpp"

namespace helio {
namespace {

TEST(OverlayExtent, BoxesEveryKindOfItem) {
  proto::DisplayList l;
  EXPECT_GT(overlay_extent(l).x0, overlay_extent(l).x1);  // empty
  l.items.push_back(proto::Polyline{{{10, 20}, {30, 40}}, 2.0f, {}, false});
  BoxF b = overlay_extent(l);
  EXPECT_FLOAT_EQ(b.x0, 9);
  EXPECT_FLOAT_EQ(b.y1, 41);
  const float w = static_cast<float>(text_width_em("12")) * 10.0f;
  l.items.push_back(proto::Text{"12", 100, 50, 10, 0, proto::Anchor::right, {}});
  b = overlay_extent(l);
  EXPECT_FLOAT_EQ(b.x1, 100);  // anchored at its right-middle: x 100 - w .. 100, y 45 .. 55
  EXPECT_FLOAT_EQ(b.y1, 55);
  EXPECT_LT(b.x0, 100 - w + 1e-3f);
  l.items.push_back(proto::Text{"12", 0, 200, 10, 90, proto::Anchor::top, {}});
  b = overlay_extent(l);
  // Turned to read upwards about its top-centre: it spans y 200 -+ w / 2 and x 0..10.
  EXPECT_NEAR(b.y1, 200 + w / 2, 1e-4);
  EXPECT_NEAR(b.x0, 0, 1e-4);
  EXPECT_FLOAT_EQ(b.x1, 100);
}

}  // namespace
}  // namespace helio
