#include "sim_side/overlay/axes_polar.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "sim_side/overlay/nice_ticks.hpp"
#include "sim_side/overlay/text_width.hpp"
#include "sim_side/overlay/tick_format.hpp"

namespace helio {
namespace {

constexpr double kRLabelRoom = 3.6;    // em: widest R label on the half disk
constexpr double kThetaLabelRoom = 2.8;  // em: "3π/4" is about 2.2 em wide
constexpr double kLabelHeight = 1.4;   // em: a tick label plus a little air
constexpr double kNameThickness = 1.2 * 1.17;
// Points farther out than this are left out: display lists only hold coordinates up to 1e6.
constexpr double kFar = 5.0e5;

struct Mapper {
  const PixelRect& r;
  const Window& w;
  double sx, sy;
  Mapper(const PixelRect& rect, const Window& win)
      : r(rect), w(win), sx(rect.width / (win.hi[0] - win.lo[0])), sy(rect.height / (win.hi[1] - win.lo[1])) {}
  proto::Point operator()(double X, double Z) const {
    return {static_cast<float>(r.x + (X - w.lo[0]) * sx), static_cast<float>(r.y + (w.hi[1] - Z) * sy)};
  }
};

bool near_canvas(const proto::Point& p) { return std::fabs(p.x) < kFar && std::fabs(p.y) < kFar; }

void add_line(proto::DisplayList& out, std::vector<proto::Point> pts, const AnnotationStyle& s, bool closed = false) {
  if (pts.size() < 2 || !std::all_of(pts.begin(), pts.end(), near_canvas)) return;
  out.items.push_back(proto::Polyline{std::move(pts), s.line_px, s.ink, closed});
}

// The arc r over [a0, a1] on the side `sign` (+1: X >= 0, -1: mirrored), as a polyline with
// segments of about 3 pixels.
std::vector<proto::Point> arc(const Mapper& m, const PolarFrame& f, double r, double a0, double a1, double sign) {
  const double len_px = r * (a1 - a0) * m.sx;
  const int n = std::clamp(static_cast<int>(std::ceil(len_px / 3.0)), 8, 4096);
  std::vector<proto::Point> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    pts.push_back(m(f.centre[0] + sign * r * std::sin(a), f.centre[1] + r * std::cos(a)));
  }
  return pts;
}

}  // namespace

std::string pi_fraction_label(int k, int d) {
  if (k == 0) return "0";
  const int g = std::gcd(k, d);
  k /= g;
  d /= g;
  const std::string pi = "\xcf\x80";  // U+03C0
  const std::string num = (k == 1 ? "" : std::to_string(k)) + pi;
  return d == 1 ? num : num + "/" + std::to_string(d);
}

AxesMargins polar_axes_margins(const AnnotationStyle& s, bool mirror) {
  const double em = s.tick_font_px, reach = s.line_px + s.tick_px + s.gap_px;
  AxesMargins m;
  m.right = static_cast<int>(std::ceil(reach + kThetaLabelRoom * em));
  m.left = mirror ? m.right : static_cast<int>(std::ceil(reach + (kRLabelRoom + 0.4 + kNameThickness + 0.4) * em));
  m.top = m.bottom = static_cast<int>(std::ceil(reach + kLabelHeight * em));
  // The mirrored disk's R ruler runs below it, under the bottom theta label: its line, ticks,
  // labels and name.
  if (mirror) m.bottom += static_cast<int>(std::ceil(s.gap_px + reach + (kLabelHeight + kNameThickness) * em));
  return m;
}

void append_polar_axes(proto::DisplayList& out, const CanvasLayout& layout, const PolarFrame& f,
                       const AxesSpec& spec) {
  const AnnotationStyle& s = layout.style;
  const PixelRect& r = layout.region;
  if (!(f.window.hi[0] > f.window.lo[0]) || !(f.window.hi[1] > f.window.lo[1]) || !(f.r_hi > f.r_lo)) return;
  const Mapper m(r, f.window);
  const float lw = s.line_px, em = s.tick_font_px;
  const double th0 = std::clamp(f.theta_lo, 0.0, std::numbers::pi), th1 = std::clamp(f.theta_hi, 0.0, std::numbers::pi);

  // Spine.
  for (double sign : f.mirror ? std::vector<double>{1.0, -1.0} : std::vector<double>{1.0}) {
    add_line(out, arc(m, f, f.r_hi, th0, th1, sign), s);
    if (f.r_lo > 0) add_line(out, arc(m, f, f.r_lo, th0, th1, sign), s);
    for (double a : {th0, th1}) {
      // An edge on the symmetry axis bounds the mirrored disk nowhere (the data runs across
      // it): no line there, over the polar data.
      const bool on_axis = a == 0.0 || a == std::numbers::pi;
      if (f.mirror && on_axis) continue;
      proto::Point p0 = m(f.centre[0] + sign * f.r_lo * std::sin(a), f.centre[1] + f.r_lo * std::cos(a)),
                   p1 = m(f.centre[0] + sign * f.r_hi * std::sin(a), f.centre[1] + f.r_hi * std::cos(a));
      // The half disk's edge on the axis is the data's left edge: the line goes just left of
      // it, beside the first column of data rather than over it.
      if (on_axis) p0.x = p1.x = crisp_coordinate(p0.x - 0.5f * lw, lw);
      add_line(out, {p0, p1}, s);
    }
  }

  // R. The half disk has no data left of its symmetry axis: the axis is the data's left edge,
  // ticks point left and labels sit in the margin. The mirrored disk has data on both sides
  // of it, so R gets a ruler of its own below the disk (X = +-R from the centre, the radius
  // along the equator), where it covers nothing.
  const proto::Point axis_top = m(f.centre[0], f.centre[1] + f.r_hi);
  if (!f.mirror && axis_top.x >= r.x - 0.5f && axis_top.x <= r.right() + 0.5f) {
    const NiceTicks nt = nice_ticks(0.0, f.r_hi, spec.target_ticks);
    const std::vector<std::string> labels = format_ticks(nt.values);
    const double widest = widest_em(labels);
    const float x = crisp_coordinate(axis_top.x - 0.5f * lw, lw);  // on the spine, beside the data
    const float room = static_cast<float>(kRLabelRoom * em);
    const float size = widest * em > room ? static_cast<float>(room / widest) : em;
    const float tick0 = x - lw - s.tick_px, tick1 = x;
    const float label_right = tick0 - s.gap_px;
    for (std::size_t i = 0; i < nt.values.size(); ++i) {
      for (double side : {1.0, -1.0}) {
        if (nt.values[i] == 0.0 && side < 0) continue;
        const float yv = m(f.centre[0], f.centre[1] + side * nt.values[i]).y;
        if (yv < r.y - 0.5f || yv > r.bottom() + 0.5f) continue;
        const float y = crisp_coordinate(yv, lw);
        out.items.push_back(proto::Polyline{{{tick0, y}, {tick1, y}}, lw, s.ink, false});
        out.items.push_back(proto::Text{labels[i], label_right, y, size, 0, proto::Anchor::right, s.ink});
      }
    }
    // Reads upwards beside the upper half of the axis, bottom edge facing the labels.
    const float nx = label_right - static_cast<float>(widest * size + 0.4 * em);
    const float ny = (axis_top.y + m(f.centre[0], f.centre[1]).y) / 2;
    out.items.push_back(proto::Text{"r", nx, ny, s.label_font_px, 90, proto::Anchor::bottom, s.ink});
  } else if (f.mirror) {
    // In the bottom margin, below the region and the theta label that may sit just below it
    // (the slice draws the whole domain, so inside the region the ruler could cover data even
    // where the framed wedge does not reach), across the part of X = +-r_hi the region shows.
    const float reach = lw + s.tick_px + s.gap_px;
    const float y = crisp_coordinate(static_cast<float>(r.bottom()) + reach + static_cast<float>(kLabelHeight) * em + s.gap_px, lw);
    const float x0 = std::max(m(f.centre[0] - f.r_hi, 0).x, static_cast<float>(r.x));
    const float x1 = std::min(m(f.centre[0] + f.r_hi, 0).x, static_cast<float>(r.right()));
    if (x1 > x0 && near_canvas({x0, y}) && near_canvas({x1, y})) {
      out.items.push_back(proto::Polyline{{{x0, y}, {x1, y}}, lw, s.ink, false});
      const float label_y = y + lw + s.tick_px + s.gap_px;
      // Horizontal labels: fewer ticks where neighbours would come within 0.6 em, as on a
      // Cartesian x axis.
      const Ticks rt = thinned(0.0, f.r_hi, spec.target_ticks, m.sx, 0.6 * em, true, em);
      float labels_end = x1;
      for (std::size_t i = 0; i < rt.values.size(); ++i)
        for (double side : {1.0, -1.0}) {
          if (rt.values[i] == 0.0 && side < 0) continue;
          const float xv = m(f.centre[0] + side * rt.values[i], 0).x;
          if (xv < x0 - 0.5f || xv > x1 + 0.5f) continue;
          const float x = crisp_coordinate(xv, lw);
          out.items.push_back(proto::Polyline{{{x, y}, {x, y + lw + s.tick_px}}, lw, s.ink, false});
          out.items.push_back(proto::Text{rt.labels[i], x, label_y, em, 0, proto::Anchor::top, s.ink});
          labels_end = std::max(labels_end, x + static_cast<float>(0.5 * text_width_em(rt.labels[i])) * em);
        }
      // The name right of the ruler and its last label, on the labels' line.
      out.items.push_back(proto::Text{"r", labels_end + 0.5f * em, label_y, s.label_font_px, 0, proto::Anchor::top_left, s.ink});
    }
  }

  // Theta along the outer arc: multiples of pi / d, d the finest power of two within the target.
  int d = 1;
  while (d < 64 && (th1 - th0) * (2 * d) / std::numbers::pi <= spec.target_ticks + 1e-9) d *= 2;
  for (int k = static_cast<int>(std::ceil(th0 * d / std::numbers::pi - 1e-9)); k <= static_cast<int>(std::floor(th1 * d / std::numbers::pi + 1e-9));
       ++k) {
    const double a = k * std::numbers::pi / d;
    const std::string label = pi_fraction_label(k, d);
    for (double sign : {1.0, -1.0}) {
      if (sign < 0 && (!f.mirror || k == 0 || k == d)) continue;
      const double nx = sign * std::sin(a), ny = -std::cos(a);  // outwards, on screen (y down)
      const proto::Point p = m(f.centre[0] + sign * f.r_hi * std::sin(a), f.centre[1] + f.r_hi * std::cos(a));
      if (!near_canvas(p)) continue;
      const float reach = lw + s.tick_px;
      out.items.push_back(proto::Polyline{
          {p, {p.x + static_cast<float>(nx) * reach, p.y + static_cast<float>(ny) * reach}}, lw, s.ink, false});
      const float at = reach + s.gap_px;
      out.items.push_back(proto::Text{label, p.x + static_cast<float>(nx) * at, p.y + static_cast<float>(ny) * at, em,
                                      0, anchor_away_from(nx, ny), s.ink});
    }
  }
  // The name between the first two ticks on the right, where no label sits, when the arc
  // between them holds it beside their labels (fine ticks leave no room: the labels, pi
  // fractions, say what they are).
  const int k0 = static_cast<int>(std::ceil(th0 * d / std::numbers::pi - 1e-9));
  const double gap_px = f.r_hi * (std::numbers::pi / d) * m.sx;
  const double needs_px = (0.5 * (text_width_em(pi_fraction_label(k0, d)) + text_width_em(pi_fraction_label(k0 + 1, d))) +
                           1.2 * text_width_em("\xce\xb8") + 1.0) * em;
  if ((k0 + 1) * std::numbers::pi / d <= th1 + 1e-9 && gap_px >= needs_px) {
    const double a = (k0 + 0.5) * std::numbers::pi / d;
    const double nx = std::sin(a), ny = -std::cos(a);
    const proto::Point p = m(f.centre[0] + f.r_hi * std::sin(a), f.centre[1] + f.r_hi * std::cos(a));
    const float at = lw + s.gap_px;
    if (near_canvas(p))
      out.items.push_back(proto::Text{"\xce\xb8", p.x + static_cast<float>(nx) * at, p.y + static_cast<float>(ny) * at,
                                      s.label_font_px, 0, anchor_away_from(nx, ny), s.ink});  // U+03B8
  }
}

}  // namespace helio
