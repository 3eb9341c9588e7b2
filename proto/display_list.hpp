#pragma once
// The overlay display list: 2D primitives in canvas pixels that the simulation side resolves
// (colorbar, ticks, labels, time label) and the compositor only rasterizes. Coordinates have
// the origin at the canvas's top-left corner, y down; pixel (i, j) covers [i, i+1) x [j, j+1).
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace helio::proto {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;  // straight (not premultiplied), each in [0, 1]
  bool operator==(const Rgba&) const = default;
};

struct Point {
  float x = 0, y = 0;
  bool operator==(const Point&) const = default;
};

// Where a text's reference point sits on its (unrotated) ink box.
enum class Anchor : std::uint8_t {
  top_left, top, top_right, left, center, right, bottom_left, bottom, bottom_right
};

// An anti-aliased polyline of the given width; two points make a line segment.
struct Polyline {
  std::vector<Point> points;
  float width = 1;
  Rgba color;
  bool closed = false;
  bool operator==(const Polyline&) const = default;
};

struct FilledRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Rgba color;
  bool operator==(const FilledRect&) const = default;
};

// A rectangle filled with evenly spaced colours: colors.front() at the bottom (vertical)
// or the left (horizontal) edge, colors.back() at the opposite one.
struct Gradient {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool vertical = true;
  std::vector<Rgba> colors;
  bool operator==(const Gradient&) const = default;
};

// UTF-8 text at (x, y) with `size_px` as the font's pixel size (em height), rotated
// counter-clockwise on screen by angle_deg about its anchor point.
struct Text {
  std::string utf8;
  float x = 0, y = 0;
  float size_px = 12;
  float angle_deg = 0;
  Anchor anchor = Anchor::top_left;
  Rgba color;
  bool operator==(const Text&) const = default;
};

using Primitive = std::variant<Polyline, FilledRect, Gradient, Text>;

struct DisplayList {
  std::vector<Primitive> items;  // drawn in order, later items on top
  bool operator==(const DisplayList&) const = default;
};

}  // namespace helio::proto

namespace helio::proto {
// Empty when every primitive is drawable (finite coordinates, sizes in range, colours in [0, 1]);
// otherwise names the first offending item. The compositor runs this on every decoded list.
std::string validate(const DisplayList& list);
}  // namespace helio::proto
