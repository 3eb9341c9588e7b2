#pragma once
// Where the rendered region sits on the PNG canvas and where the colorbar goes. With an
// outside colorbar the canvas grows a right-hand margin whose width scales with the region's
// height (through AnnotationStyle), so it stays legible from 256^2 to 4096^2; with an inside
// one the colorbar sits over the region's right edge and the canvas is the region.
//
// Across the colorbar, left to right (em = the tick font size): 1 em gap from the region
// edge, the bar (1.1 em), ticks, a gap, tick labels (room for 3.6 em), 0.5 em, the title
// rotated to read upwards, and 0.8 em before the canvas edge. The bar spans 10%..90% of the
// region's height (but see colorbar_in_corner); the time label sits in the band above it.
#include <array>
#include <string>

#include "sim_side/overlay/annotation_style.hpp"

namespace helio {

struct CanvasOptions {
  bool colorbar = true;
  bool colorbar_outside = true;
  // A dome master's inside colorbar: in the region's bottom-right corner, outside the disk
  // inscribed in it (whose corners carry no data), its fonts scaled down as far as 9 px so
  // that the bar holds five labels; the time label in the top-right corner, also outside it.
  // Frames too small for that (below about 490 px) keep the usual inside colorbar. The
  // scaled fonts are the whole overlay's (a dome has no axes: the time label shrinks too);
  // with no colorbar the time label keeps its band (the top 10%, outside the disk too).
  bool colorbar_in_corner = false;
  std::array<double, 3> background{0.0, 0.0, 0.0};
  // Room reserved around the region (pixels), for the axes; zero until they need it.
  int margin_left = 0, margin_right = 0, margin_top = 0, margin_bottom = 0;
};

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  int right() const { return x + width; }
  int bottom() const { return y + height; }
};

struct BoxF {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct ColorbarPlacement {
  BoxF bar;                    // the gradient, on whole pixels
  float tick_label_x = 0;      // left edge of the tick labels
  float tick_label_room = 0;   // width they may take
  float title_x = 0;           // left edge of the rotated title
  float title_room = 0;        // length it may take (along the bar)
  BoxF block;                  // everything above with a little padding (the backing box inside)
};

struct CanvasLayout {
  int width = 0, height = 0;  // the PNG
  PixelRect region;           // where the rendered image goes
  AnnotationStyle style;
  bool colorbar = false;
  bool colorbar_outside = false;
  bool colorbar_in_corner = false;  // a dome master's bottom-right corner, outside the disk
  // A dome master too small for a readable bar outside its disk: none is drawn (rather than
  // one over the data), and the caller says so.
  bool colorbar_dropped = false;
  // Computed even without a colorbar.
  ColorbarPlacement colorbar_place;
  float time_band_y1 = 0;  // the time label centres in [region.y, time_band_y1] (bar.y0 but in a corner)
};

// region_width, region_height: the rendered image in pixels (values below 1 count as 1).
CanvasLayout layout_canvas(int region_width, int region_height, const CanvasOptions& options);

// What to tell the user when layout.colorbar_dropped: the frame and why; "" otherwise.
std::string dropped_colorbar_note(const CanvasLayout& layout);

// A corner placement mirrored into the bottom-left corner (the disk is symmetric, so it clears
// it alike): for a second colorbar on a dome master.
ColorbarPlacement mirrored_corner(const CanvasLayout& layout);

}  // namespace helio
