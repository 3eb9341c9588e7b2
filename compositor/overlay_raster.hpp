#pragma once
// Rasterizes an overlay display list (proto/display_list.hpp) over a float RGB frame. Every
// primitive is anti-aliased and clipped to the frame, and the work per primitive is bounded by
// its visible area, whatever its coordinates. Colours are straight alpha and blend as
//   out = c * a * coverage + out * (1 - a * coverage).
//
// Coverage rules:
//  - Polyline: a pixel's coverage is the box-filtered width profile at its centre's distance
//    d from the line, clamp((w + 1) / 2 - d, 0, min(w, 1)), so a column across a straight line
//    of width w sums to w. Open ends are butt caps (the line stops at its end points), joins
//    are round, and the coverage of a pixel is the maximum over all segments of the polyline,
//    blended once, so joints are neither darker nor brighter than the segments.
//  - FilledRect and Gradient: the exact area of the pixel inside the rectangle.
//  - Gradient with n colours: the rectangle is cut into n equal bands along its axis and a
//    pixel takes the colour of the band holding its centre. Vertical: band k counts from the
//    bottom, k = floor((y1 - yc) / (y1 - y0) * n); horizontal: from the left,
//    k = floor((xc - x0) / (x1 - x0) * n) (yc, xc pixel centres, k clamped to [0, n - 1]).
//  - Text: the anchor picks a point on the unrotated ink box; that point lands on (x, y) and
//    the text turns about it. Glyph coverage is combined by maximum and blended once.
#include <string>

#include "compositor/font.hpp"
#include "compositor/image.hpp"
#include "proto/display_list.hpp"

namespace helio {

void draw(RgbImage& frame, const proto::Polyline& line);
void draw(RgbImage& frame, const proto::FilledRect& rect);
void draw(RgbImage& frame, const proto::Gradient& gradient);
void draw(RgbImage& frame, const proto::Text& text, Font& font);

// Where (x, y) of `text` must put the pen origin so that the anchor lands on (x, y).
struct PenOrigin {
  float x = 0, y = 0;
};
PenOrigin pen_origin(const proto::Text& text, const TextMetrics& metrics);

// Validates the list (proto::validate) and draws its items in order. Returns "" or the
// validation message; an invalid list draws nothing.
std::string draw_display_list(RgbImage& frame, const proto::DisplayList& list, Font& font);

}  // namespace helio
