#include "proto/display_list.hpp"

#include <cmath>

namespace helio::proto {
namespace {

bool finite(float v) { return std::isfinite(v); }
bool unit(float v) { return v >= 0.0f && v <= 1.0f; }
bool color_ok(const Rgba& c) { return unit(c.r) && unit(c.g) && unit(c.b) && unit(c.a); }
// Bigger than any canvas we allow; keeps rasterizer loops bounded on hostile input.
constexpr float kMaxCoord = 1.0e6f;
bool coord_ok(float v) { return finite(v) && std::fabs(v) <= kMaxCoord; }

std::string check(const Polyline& p) {
  if (p.points.empty()) return "polyline without points";
  for (const Point& q : p.points)
    if (!coord_ok(q.x) || !coord_ok(q.y)) return "polyline point out of range";
  if (!finite(p.width) || p.width <= 0 || p.width > 1000) return "polyline width out of range";
  return color_ok(p.color) ? "" : "polyline colour outside [0, 1]";
}
std::string check(const FilledRect& r) {
  if (!coord_ok(r.x0) || !coord_ok(r.y0) || !coord_ok(r.x1) || !coord_ok(r.y1)) return "rectangle out of range";
  return color_ok(r.color) ? "" : "rectangle colour outside [0, 1]";
}
std::string check(const Gradient& g) {
  if (!coord_ok(g.x0) || !coord_ok(g.y0) || !coord_ok(g.x1) || !coord_ok(g.y1)) return "gradient out of range";
  if (g.colors.empty()) return "gradient without colours";
  for (const Rgba& c : g.colors)
    if (!color_ok(c)) return "gradient colour outside [0, 1]";
  return "";
}
std::string check(const Text& t) {
  if (!coord_ok(t.x) || !coord_ok(t.y)) return "text position out of range";
  if (!finite(t.size_px) || t.size_px <= 0 || t.size_px > 2000) return "text size out of range";
  if (!finite(t.angle_deg)) return "text angle not finite";
  if (static_cast<unsigned>(t.anchor) > static_cast<unsigned>(Anchor::bottom_right)) return "unknown text anchor";
  return color_ok(t.color) ? "" : "text colour outside [0, 1]";
}

}  // namespace

std::string validate(const DisplayList& list) {
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    std::string err = std::visit([](const auto& item) { return check(item); }, list.items[i]);
    if (!err.empty()) return "display list item " + std::to_string(i) + ": " + err;
  }
  return "";
}

}  // namespace helio::proto
