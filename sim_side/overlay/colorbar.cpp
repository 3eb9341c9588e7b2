#include "sim_side/overlay/colorbar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "sim_side/overlay/colorbar_ticks.hpp"
#include "sim_side/overlay/text_width.hpp"

namespace helio {
namespace {

// A stroke of whole-pixel width w is crisp when its centre sits on a pixel edge (even w) or
// a pixel centre (odd w).
float crisp(float v, float w) {
  return static_cast<int>(std::lround(w)) % 2 == 0 ? std::round(v) : std::floor(v) + 0.5f;
}

}  // namespace

std::string append_colorbar(proto::DisplayList& out, const CanvasLayout& layout, const ColorbarSpec& spec) {
  if (!layout.colorbar) return "";
  const ColorbarPlacement& c = layout.colorbar_place;
  const AnnotationStyle& s = layout.style;
  std::string warning;

  if (!layout.colorbar_outside) {
    // In place: see time_label.cpp.
    out.items.emplace_back(std::in_place_type<proto::FilledRect>, c.block.x0, c.block.y0, c.block.x1, c.block.y1,
                           s.backing);
  }
  if (spec.lut.empty()) {
    warning = "colorbar: the colormap has no colours";
  } else {
    proto::Gradient g{c.bar.x0, c.bar.y0, c.bar.x1, c.bar.y1, true, spec.lut};
    for (proto::Rgba& col : g.colors) col.a = 1;
    out.items.push_back(std::move(g));
  }
  // The frame hugs the bar from outside, so it never hides gradient pixels.
  const float lw = s.line_px, h = lw / 2;
  out.items.push_back(proto::Polyline{{{c.bar.x0 - h, c.bar.y0 - h},
                                       {c.bar.x1 + h, c.bar.y0 - h},
                                       {c.bar.x1 + h, c.bar.y1 + h},
                                       {c.bar.x0 - h, c.bar.y1 + h}},
                                      lw, s.ink, true});

  const std::vector<ColorbarTick> ticks = colorbar_ticks(spec.min, spec.max, spec.log, spec.ticks, spec.nice_ticks);
  if (ticks.empty() && warning.empty()) {
    char range[128];
    std::snprintf(range, sizeof range, "[%g, %g]%s", spec.min, spec.max, spec.log ? " on a log scale" : "");
    warning = std::string("colorbar: no ticks for the range ") + range;
  }
  // One size for all tick labels: the tick font, smaller if the longest label needs it.
  double widest = 0;
  for (const ColorbarTick& t : ticks) widest = std::max(widest, text_width_em(t.label));
  const float tick_size = widest * s.tick_font_px > c.tick_label_room
                              ? static_cast<float>(c.tick_label_room / widest)
                              : s.tick_font_px;
  for (const ColorbarTick& t : ticks) {
    const float y = crisp(c.bar.y1 - static_cast<float>(t.position) * (c.bar.y1 - c.bar.y0), lw);
    out.items.push_back(proto::Polyline{{{c.bar.x1, y}, {c.bar.x1 + s.tick_px, y}}, lw, s.ink, false});
    out.items.push_back(proto::Text{t.label, c.tick_label_x, y, tick_size, 0, proto::Anchor::left, s.ink});
  }

  if (!spec.label.empty()) {
    const double w = text_width_em(spec.label);
    const float size = w * s.label_font_px > c.title_room ? static_cast<float>(c.title_room / w) : s.label_font_px;
    // Anchored at the middle of its top edge and turned 90 degrees counter-clockwise, the
    // title's top faces the tick labels and it reads bottom to top.
    // Beside the widest tick label rather than at the far end of the room reserved for them.
    const float title_x = std::min(c.title_x, c.title_x - c.tick_label_room + static_cast<float>(widest) * tick_size);
    out.items.push_back(proto::Text{spec.label, title_x, (c.bar.y0 + c.bar.y1) / 2, size, 90,
                                    proto::Anchor::top, s.ink});
  }
  return warning;
}

}  // namespace helio
