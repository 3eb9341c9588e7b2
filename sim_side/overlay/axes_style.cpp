#include "sim_side/overlay/axes_style.hpp"

#include <algorithm>
#include <cmath>

#include "sim_side/overlay/nice_ticks.hpp"
#include "sim_side/overlay/text_width.hpp"
#include "sim_side/overlay/tick_format.hpp"

namespace helio {

float crisp_coordinate(float v, float width) {
  return static_cast<int>(std::lround(width)) % 2 == 0 ? std::round(v) : std::floor(v) + 0.5f;
}

double widest_em(const std::vector<std::string>& labels) {
  double w = 0;
  for (const std::string& s : labels) w = std::max(w, text_width_em(s));
  return w;
}

Ticks thinned(double lo, double hi, int target, double px_per_unit, double clearance, bool along_is_width,
              double size_px) {
  Ticks t;
  for (int n = std::max(target, 1); n >= 1; --n) {
    const NiceTicks nt = nice_ticks(lo, hi, n);
    t.values = nt.values;
    t.labels = format_ticks(t.values);
    const double extent = along_is_width ? widest_em(t.labels) * size_px : size_px;
    if (nt.step * px_per_unit >= extent + clearance) break;
  }
  return t;
}

proto::Anchor anchor_away_from(double dx, double dy) {
  const double len = std::hypot(dx, dy);
  if (!(len > 0)) return proto::Anchor::center;
  dx /= len;
  dy /= len;
  // Beyond about 22.5 degrees off an axis the label moves to the corner (sin 22.5 = 0.38).
  const int col = dx > 0.38 ? 0 : dx < -0.38 ? 2 : 1;  // left, middle, right of the box
  const int row = dy > 0.38 ? 0 : dy < -0.38 ? 2 : 1;  // top, middle, bottom
  return static_cast<proto::Anchor>(row * 3 + col);
}

}  // namespace helio
