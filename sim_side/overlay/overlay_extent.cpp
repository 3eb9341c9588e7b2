#include "sim_side/overlay/overlay_extent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim_side/overlay/text_width.hpp"

namespace helio {
namespace {

void grow(BoxF& b, float x, float y) {
  b.x0 = std::min(b.x0, x);
  b.y0 = std::min(b.y0, y);
  b.x1 = std::max(b.x1, x);
  b.y1 = std::max(b.y1, y);
}

// The anchor's place on a w x h box, as fractions from its top-left corner.
std::pair<float, float> anchor_fraction(proto::Anchor a) {
  const int i = static_cast<int>(a);
  return {0.5f * static_cast<float>(i % 3), 0.5f * static_cast<float>(i / 3)};
}

}  // namespace

BoxF overlay_extent(const proto::DisplayList& list) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  BoxF b{inf, inf, -inf, -inf};
  for (const proto::Primitive& item : list.items) {
    if (const auto* l = std::get_if<proto::Polyline>(&item)) {
      const float h = 0.5f * l->width;
      for (const proto::Point& p : l->points) {
        grow(b, p.x - h, p.y - h);
        grow(b, p.x + h, p.y + h);
      }
    } else if (const auto* r = std::get_if<proto::FilledRect>(&item)) {
      grow(b, r->x0, r->y0);
      grow(b, r->x1, r->y1);
    } else if (const auto* g = std::get_if<proto::Gradient>(&item)) {
      grow(b, g->x0, g->y0);
      grow(b, g->x1, g->y1);
    } else if (const auto* t = std::get_if<proto::Text>(&item)) {
      const float w = static_cast<float>(text_width_em(t->utf8)) * t->size_px, h = t->size_px;
      const auto [fx, fy] = anchor_fraction(t->anchor);
      const double a = -t->angle_deg * std::numbers::pi / 180.0;  // counter-clockwise on a y-down screen
      const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
      for (const float u : {-fx * w, (1.0f - fx) * w})
        for (const float v : {-fy * h, (1.0f - fy) * h}) grow(b, t->x + c * u - s * v, t->y + s * u + c * v);
    }
  }
  return b;
}

}  // namespace helio
