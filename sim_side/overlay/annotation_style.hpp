#pragma once
// Sizes and colours shared by the colorbar, the time label and (later) the axes. Everything
// scales with the render region's height, so annotations read the same at 256^2 and at a
// 4096^2 dome master; fonts never go below a legible minimum.
#include <array>

#include "proto/display_list.hpp"

namespace helio {

struct AnnotationStyle {
  float tick_font_px = 0;   // tick labels
  float label_font_px = 0;  // colorbar title, time label
  float line_px = 0;        // frame and tick strokes (whole pixels, so they stay crisp)
  float tick_px = 0;        // tick length
  float gap_px = 0;         // between a tick and its label, between parts
  proto::Rgba ink;          // white on dark backgrounds, black on light ones
  proto::Rgba backing;      // translucent box behind annotations drawn over the data
};

AnnotationStyle annotation_style(int region_height, const std::array<double, 3>& background);

// WCAG 2 relative luminance of an sRGB colour (channels in [0, 1]).
double relative_luminance(const std::array<double, 3>& rgb);

// White or black, whichever has the higher WCAG contrast ratio against `background`.
proto::Rgba contrasting_ink(const std::array<double, 3>& background);

}  // namespace helio
