#pragma once
// Test-only: where a display-list text's ink should land, derived from the anchor rule in
// proto/display_list.hpp (the anchor is a point of the unrotated ink box; the text turns
// about it) and the font's own measurement. Only 0 and 90 degrees are needed here.
#include <cmath>

#include "compositor/font.hpp"
#include "proto/display_list.hpp"

namespace helio::testing {

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(double X0, double Y0, double X1, double Y1) const {
    return x0 >= X0 && y0 >= Y0 && x1 <= X1 && y1 <= Y1;
  }
};

inline void anchor_fractions(proto::Anchor a, double& fx, double& fy) {
  const int i = static_cast<int>(a);
  fx = (i % 3) / 2.0;  // left, middle, right
  fy = (i / 3) / 2.0;  // top, middle, bottom
}

inline Box expected_ink_box(Font& font, const proto::Text& t) {
  const TextMetrics m = font.measure(t.utf8, t.size_px);
  const double w = m.ink.width(), h = m.ink.height();
  double fx, fy;
  anchor_fractions(t.anchor, fx, fy);
  if (std::fabs(t.angle_deg - 90) < 1e-6) {
    // Counter-clockwise by 90 on screen: unrotated right becomes up, unrotated down becomes right.
    return {t.x - fy * h, t.y - (1 - fx) * w, t.x + (1 - fy) * h, t.y + fx * w};
  }
  return {t.x - fx * w, t.y - fy * h, t.x + (1 - fx) * w, t.y + (1 - fy) * h};
}

}  // namespace helio::testing
