#include "sim_side/overlay/canvas_layout.hpp"

#include <algorithm>
#include <cmath>

namespace helio {
namespace {

// Widths in tick-font em, left to right (see the header).
constexpr double kGapBefore = 1.0, kBar = 1.1, kLabelRoom = 3.6, kTitleGap = 0.5, kAfter = 0.8;
// The rotated title's thickness: its ink height, at most ascent + descent of DejaVu
// (0.93 + 0.24 em of the title font, which is 1.2 tick em).
constexpr double kTitle = 1.2 * 1.17;

double block_width_em() { return kBar + kLabelRoom + kTitleGap + kTitle; }

}  // namespace

CanvasLayout layout_canvas(int region_width, int region_height, const CanvasOptions& options) {
  CanvasLayout out;
  const int w = std::max(region_width, 1), h = std::max(region_height, 1);
  out.style = annotation_style(h, options.background);
  out.colorbar = options.colorbar;
  out.colorbar_outside = options.colorbar && options.colorbar_outside;
  const AnnotationStyle& s = out.style;
  const double em = s.tick_font_px;
  // Ticks and the gap before the labels are part of the style, not of the em budget.
  const double parts = s.tick_px + s.gap_px;
  const int margin = out.colorbar_outside
                         ? static_cast<int>(std::ceil((kGapBefore + block_width_em() + kAfter) * em + parts))
                         : 0;
  const int ml = std::max(options.margin_left, 0), mr = std::max(options.margin_right, 0);
  const int mt = std::max(options.margin_top, 0), mb = std::max(options.margin_bottom, 0);
  out.region = {ml, mt, w, h};
  out.width = ml + w + mr + margin;
  out.height = mt + h + mb;

  ColorbarPlacement& c = out.colorbar_place;
  const double block = block_width_em() * em + parts;
  // Outside: the bar starts a gap to the right of the region (and of any axis margin);
  // inside: the block ends a gap before the region's right edge.
  const double bar_x0 = out.colorbar_outside ? ml + w + mr + kGapBefore * em
                                             : out.region.right() - kAfter * em - block;
  c.bar.x0 = static_cast<float>(std::round(bar_x0));
  c.bar.x1 = c.bar.x0 + static_cast<float>(std::max(1.0, std::round(kBar * em)));
  c.bar.y0 = static_cast<float>(mt + std::round(0.1 * h));
  c.bar.y1 = static_cast<float>(mt + std::round(0.9 * h));
  c.tick_label_x = c.bar.x1 + s.tick_px + s.gap_px;
  c.tick_label_room = static_cast<float>(kLabelRoom * em);
  c.title_x = c.tick_label_x + c.tick_label_room + static_cast<float>(kTitleGap * em);
  c.title_room = c.bar.y1 - c.bar.y0;
  const float pad = static_cast<float>(0.5 * em);
  c.block = {c.bar.x0 - pad, c.bar.y0 - pad, c.title_x + static_cast<float>(kTitle * em) + pad,
             c.bar.y1 + pad};
  return out;
}

}  // namespace helio
