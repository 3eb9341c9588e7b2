#include "sim_side/overlay/canvas_layout.hpp"

#include <string>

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

// The colorbar's placement for the layout's style (see the header); bar from 10% to 90% of
// the region's height.
void place_colorbar(CanvasLayout& out, int w, int h, int ml, int mr, int mt) {
  const AnnotationStyle& s = out.style;
  const double em = s.tick_font_px;
  const double parts = s.tick_px + s.gap_px;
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
}

// A dome master's colorbar in the region's bottom-right corner, outside the inscribed disk:
// the fonts go down (to 9 px) until the bar, pushed below the disk's edge, holds five labels.
// The time band then ends above where the disk's edge meets the time label's left end (its
// width taken as that of "T = 10.00" and its backing). False when the bar is shorter than
// 5.5 em (six labels, as thinned log ticks may have, then keep a gap).
bool place_in_corner(CanvasLayout& out, int w, int h, int ml, int mr, int mt, const std::array<double, 3>& background) {
  ColorbarPlacement& c = out.colorbar_place;
  const double cx = ml + 0.5 * w, cy = mt + 0.5 * h, radius = 0.5 * std::min(w, h);
  for (double k = 1.0; k >= 0.3; k -= 0.05) {
    out.style = annotation_style(static_cast<int>(std::lround(h * k)), background);
    place_colorbar(out, w, h, ml, mr, mt);
    const double e = out.style.tick_font_px;
    const double dx = std::max(0.0, c.block.x0 - cx);
    const double edge = dx < radius ? cy + std::sqrt(radius * radius - dx * dx) : mt;
    c.bar.y0 = static_cast<float>(std::round(c.bar.y0 + std::max(0.0, edge + 0.3 * e - c.block.y0)));
    c.bar.y1 = static_cast<float>(std::round(out.region.bottom() - (kAfter + 0.5) * e));  // the right edge's gap
    c.block.y0 = c.bar.y0 - static_cast<float>(0.5 * e);
    c.block.y1 = c.bar.y1 + static_cast<float>(0.5 * e);
    c.title_room = c.bar.y1 - c.bar.y0;
    if (c.bar.y1 - c.bar.y0 >= 6.0 * e || out.style.tick_font_px <= 9.0f) break;
  }
  if (c.bar.y1 - c.bar.y0 < 5.5 * out.style.tick_font_px) return false;
  const double left = out.region.right() - 0.8 * out.style.tick_font_px - 5.2 * out.style.label_font_px;
  const double dx = std::max(0.0, left - cx);
  out.time_band_y1 = static_cast<float>(dx < radius ? cy - std::sqrt(radius * radius - dx * dx) : cy);
  return true;
}

}  // namespace

std::string dropped_colorbar_note(const CanvasLayout& layout) {
  if (!layout.colorbar_dropped) return "";
  return "render.colorbar: a " + std::to_string(layout.region.width) + " x " + std::to_string(layout.region.height) +
         " dome master has no room outside its disk for a readable colorbar, and one inside would cover the data: "
         "none is drawn (the corners hold one from about 490 pixels)";
}

ColorbarPlacement mirrored_corner(const CanvasLayout& layout) {
  ColorbarPlacement c = layout.colorbar_place;
  // Shift the whole block (bar, labels, title keep their order) so its span mirrors about the
  // region's vertical centre line.
  const float dx = static_cast<float>(layout.region.x + layout.region.right()) - c.block.x1 - c.block.x0;
  c.bar.x0 += dx;
  c.bar.x1 += dx;
  c.tick_label_x += dx;
  c.title_x += dx;
  c.block.x0 += dx;
  c.block.x1 += dx;
  return c;
}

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
  place_colorbar(out, w, h, ml, mr, mt);
  out.time_band_y1 = c.bar.y0;
  out.colorbar_in_corner = out.colorbar && !out.colorbar_outside && options.colorbar_in_corner &&
                           place_in_corner(out, w, h, ml, mr, mt, options.background);
  if (out.colorbar && !out.colorbar_outside && options.colorbar_in_corner && !out.colorbar_in_corner) {
    // Too small a frame (below about 490 px) for a readable bar in the corner: none, since
    // anywhere else it would cover the disk's data.
    out.style = annotation_style(h, options.background);
    place_colorbar(out, w, h, ml, mr, mt);
    out.colorbar = false;
    out.colorbar_dropped = true;
  }
  return out;
}

}  // namespace helio
