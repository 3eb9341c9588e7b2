#include "sim_side/overlay/axes_cartesian.hpp"

#include <algorithm>
#include <cmath>


namespace helio {
namespace {

// Margin parts in tick-font em (see the header).
constexpr double kYLabelRoom = 3.6;  // widest y tick label
constexpr double kXLabelHeight = 0.95;  // digits are 0.76 em tall, minus signs and descent room
constexpr double kNameGap = 0.4;
constexpr double kNameThickness = 1.2 * 1.17;  // the name's ink height at the label font (1.2 em)
constexpr double kPad = 0.4;

}  // namespace

AxesMargins cartesian_axes_margins(const AnnotationStyle& s) {
  const double em = s.tick_font_px, reach = s.line_px + s.tick_px + s.gap_px;
  AxesMargins m;
  m.left = static_cast<int>(std::ceil(reach + (kYLabelRoom + kNameGap + kNameThickness + kPad) * em));
  m.bottom = static_cast<int>(std::ceil(reach + (kXLabelHeight + kNameGap + kNameThickness + kPad) * em));
  m.top = static_cast<int>(std::ceil(0.6 * em));    // half of the top y label
  m.right = static_cast<int>(std::ceil(1.6 * em));  // half of the last x label
  return m;
}

void append_cartesian_axes(proto::DisplayList& out, const CanvasLayout& layout, const Window& window,
                           const AxesSpec& spec) {
  const AnnotationStyle& s = layout.style;
  const PixelRect& r = layout.region;
  const float lw = s.line_px, h = lw / 2, em = s.tick_font_px;
  const double wx = window.hi[0] - window.lo[0], wy = window.hi[1] - window.lo[1];
  if (!(wx > 0) || !(wy > 0)) return;

  const float x0 = static_cast<float>(r.x), y0 = static_cast<float>(r.y);
  const float x1 = static_cast<float>(r.right()), y1 = static_cast<float>(r.bottom());
  out.items.push_back(proto::Polyline{{{x0 - h, y0 - h}, {x1 + h, y0 - h}, {x1 + h, y1 + h}, {x0 - h, y1 + h}},
                                      lw, s.ink, true});

  // x: below the region.
  const double xscale = r.width / wx;
  const Ticks xt = thinned(window.lo[0], window.hi[0], spec.target_ticks, xscale, 0.8 * em, true, em);
  const float label_top = y1 + lw + s.tick_px + s.gap_px;
  for (std::size_t i = 0; i < xt.values.size(); ++i) {
    const double xv = r.x + (xt.values[i] - window.lo[0]) * xscale;
    if (xv < r.x - 0.5 || xv > r.right() + 0.5) continue;
    // A tick on the region's edge joins the frame line, which hugs the region from outside.
    float x = crisp_coordinate(static_cast<float>(xv), lw);
    if (std::fabs(xv - x0) < lw) x = x0 - h;
    if (std::fabs(xv - x1) < lw) x = x1 + h;
    out.items.push_back(proto::Polyline{{{x, y1}, {x, y1 + lw + s.tick_px}}, lw, s.ink, false});
    out.items.push_back(proto::Text{xt.labels[i], x, label_top, em, 0, proto::Anchor::top, s.ink});
  }
  if (!spec.names[0].empty()) {
    const float y = label_top + static_cast<float>((kXLabelHeight + kNameGap) * em);
    out.items.push_back(proto::Text{spec.names[0], (x0 + x1) / 2, y, s.label_font_px, 0, proto::Anchor::top, s.ink});
  }

  // y: left of the region.
  const double yscale = r.height / wy;
  const Ticks yt = thinned(window.lo[1], window.hi[1], spec.target_ticks, yscale, 0.6 * em, false, em);
  const double widest = widest_em(yt.labels);
  const float room = static_cast<float>(kYLabelRoom * em);
  const float ysize = widest * em > room ? static_cast<float>(room / widest) : em;
  const float label_right = x0 - lw - s.tick_px - s.gap_px;
  for (std::size_t i = 0; i < yt.values.size(); ++i) {
    const double yv = r.y + (window.hi[1] - yt.values[i]) * yscale;
    if (yv < r.y - 0.5 || yv > r.bottom() + 0.5) continue;
    float y = crisp_coordinate(static_cast<float>(yv), lw);
    if (std::fabs(yv - y0) < lw) y = y0 - h;
    if (std::fabs(yv - y1) < lw) y = y1 + h;
    out.items.push_back(proto::Polyline{{{x0 - lw - s.tick_px, y}, {x0, y}}, lw, s.ink, false});
    out.items.push_back(proto::Text{yt.labels[i], label_right, y, ysize, 0, proto::Anchor::right, s.ink});
  }
  if (!spec.names[1].empty()) {
    // Turned to read upwards; its bottom edge faces the tick labels.
    const float x = label_right - static_cast<float>(widest * ysize + kNameGap * em);
    out.items.push_back(
        proto::Text{spec.names[1], x, (y0 + y1) / 2, s.label_font_px, 90, proto::Anchor::bottom, s.ink});
  }
}

}  // namespace helio
