#include "compositor/overlay_raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace helio {
namespace {

void blend(float* px, const proto::Rgba& c, float coverage) {
  const float a = c.a * coverage;
  px[0] = c.r * a + px[0] * (1.0f - a);
  px[1] = c.g * a + px[1] * (1.0f - a);
  px[2] = c.b * a + px[2] * (1.0f - a);
}

// Per-pixel coverage of one primitive over the frame, stored in lazily allocated tiles so a
// polyline or text spanning a 4096^2 frame costs memory only where it has ink. Coverage is
// combined by maximum, then blended once.
class CoverageMask {
 public:
  static constexpr int kTile = 64;
  CoverageMask(int width, int height)
      : width_(width), height_(height), tiles_x_((width + kTile - 1) / kTile),
        tiles_((static_cast<std::size_t>(tiles_x_) * ((height + kTile - 1) / kTile))) {}

  void raise(int x, int y, float c) {  // caller keeps (x, y) inside the frame
    const std::size_t t = static_cast<std::size_t>(y / kTile) * tiles_x_ + x / kTile;
    if (!tiles_[t]) {
      tiles_[t] = std::make_unique<Tile>();
      tiles_[t]->fill(0.0f);
      touched_.push_back(t);
    }
    float& v = (*tiles_[t])[(y % kTile) * kTile + x % kTile];
    v = std::max(v, c);
  }

  void blend_into(RgbImage& frame, const proto::Rgba& color) const {
    for (const std::size_t t : touched_) {
      const int tx = static_cast<int>(t % tiles_x_) * kTile, ty = static_cast<int>(t / tiles_x_) * kTile;
      const Tile& tile = *tiles_[t];
      const int x1 = std::min(tx + kTile, width_), y1 = std::min(ty + kTile, height_);
      for (int y = ty; y < y1; ++y)
        for (int x = tx; x < x1; ++x)
          if (const float c = tile[(y - ty) * kTile + (x - tx)]; c > 0.0f) blend(frame.pixel(x, y), color, c);
    }
  }

 private:
  using Tile = std::array<float, kTile * kTile>;
  int width_, height_, tiles_x_;
  std::vector<std::unique_ptr<Tile>> tiles_;
  std::vector<std::size_t> touched_;
};

// Integer pixel range [lo, hi) covering [a, b] clipped to [0, n).
struct Span {
  int lo, hi;
};
Span clip_span(double a, double b, int n) {
  const double lo = std::max(0.0, std::floor(a)), hi = std::min<double>(n, std::ceil(b));
  return hi > lo ? Span{static_cast<int>(lo), static_cast<int>(hi)} : Span{0, 0};
}

// Length of [p - 0.5, p + 0.5] inside [lo, hi].
double overlap(double p, double lo, double hi) {
  return std::clamp(std::min(p + 0.5, hi) - std::max(p - 0.5, lo), 0.0, 1.0);
}

struct Segment {
  double x0, y0, x1, y1;
  bool butt_start, butt_end;  // open polyline ends; joins and closed outlines are round
};

// Box-filtered coverage of a line of width w at distance d from its centre.
double across(double d, double w) { return std::clamp((w + 1.0) / 2.0 - d, 0.0, std::min(w, 1.0)); }

double segment_coverage(const Segment& s, double w, double px, double py) {
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const double len = std::hypot(dx, dy);
  if (len < 1e-9) return across(std::hypot(px - s.x0, py - s.y0), w);
  const double ux = dx / len, uy = dy / len;
  const double along = (px - s.x0) * ux + (py - s.y0) * uy;
  const double perp = std::fabs(-(px - s.x0) * uy + (py - s.y0) * ux);
  double d = perp;
  if (along < 0 && !s.butt_start) d = std::hypot(px - s.x0, py - s.y0);
  if (along > len && !s.butt_end) d = std::hypot(px - s.x1, py - s.y1);
  const double lo = s.butt_start ? 0.0 : -1e300, hi = s.butt_end ? len : 1e300;
  return across(d, w) * overlap(along, lo, hi);
}

// Visits the pixels that may be within `reach` of the segment, row by row: for each row the
// part of the segment whose y is within reach, widened by reach. Work ~ length * width.
void raise_segment(CoverageMask& mask, const Segment& s, double w, int width, int height) {
  const double reach = (w + 1.0) / 2.0 + 0.5;
  const Span rows = clip_span(std::min(s.y0, s.y1) - reach, std::max(s.y0, s.y1) + reach, height);
  const double dy = s.y1 - s.y0;
  for (int j = rows.lo; j < rows.hi; ++j) {
    const double yc = j + 0.5;
    double xa, xb;
    if (std::fabs(dy) < 1e-12) {
      xa = std::min(s.x0, s.x1);
      xb = std::max(s.x0, s.x1);
    } else {
      double ta = std::clamp((yc - reach - s.y0) / dy, 0.0, 1.0);
      double tb = std::clamp((yc + reach - s.y0) / dy, 0.0, 1.0);
      const double xta = s.x0 + ta * (s.x1 - s.x0), xtb = s.x0 + tb * (s.x1 - s.x0);
      xa = std::min(xta, xtb);
      xb = std::max(xta, xtb);
    }
    const Span cols = clip_span(xa - reach, xb + reach, width);
    for (int i = cols.lo; i < cols.hi; ++i) {
      const double c = segment_coverage(s, w, i + 0.5, yc);
      if (c > 0) mask.raise(i, j, static_cast<float>(c));
    }
  }
}

// Pixel rows and columns a rectangle touches, with each pixel's covered area.
template <class F>
void for_each_rect_pixel(const RgbImage& frame, double x0, double y0, double x1, double y1, F&& f) {
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  const Span cols = clip_span(x0, x1, frame.width), rows = clip_span(y0, y1, frame.height);
  for (int j = rows.lo; j < rows.hi; ++j) {
    const double cy = overlap(j + 0.5, y0, y1);
    if (cy <= 0) continue;
    for (int i = cols.lo; i < cols.hi; ++i) {
      const double c = cy * overlap(i + 0.5, x0, x1);
      if (c > 0) f(i, j, static_cast<float>(c));
    }
  }
}

}  // namespace

void draw(RgbImage& frame, const proto::Polyline& line) {
  if (frame.width <= 0 || frame.height <= 0 || line.points.empty() || !(line.width > 0)) return;
  // Repeated points would make zero-length segments whose round ends break butt caps.
  std::vector<proto::Point> pts;
  for (const proto::Point& p : line.points)
    if (pts.empty() || p.x != pts.back().x || p.y != pts.back().y) pts.push_back(p);
  if (line.closed && pts.size() > 2 && pts.front().x == pts.back().x && pts.front().y == pts.back().y)
    pts.pop_back();
  CoverageMask mask(frame.width, frame.height);
  const double w = line.width;
  if (pts.size() == 1) {
    raise_segment(mask, {pts[0].x, pts[0].y, pts[0].x, pts[0].y, false, false}, w, frame.width, frame.height);
  } else {
    const std::size_t n = pts.size();
    const std::size_t segments = line.closed && n > 2 ? n : n - 1;
    for (std::size_t k = 0; k < segments; ++k) {
      const proto::Point& a = pts[k];
      const proto::Point& b = pts[(k + 1) % n];
      const bool open = !(line.closed && n > 2);
      raise_segment(mask, {a.x, a.y, b.x, b.y, open && k == 0, open && k + 1 == segments}, w,
                    frame.width, frame.height);
    }
  }
  mask.blend_into(frame, line.color);
}

void draw(RgbImage& frame, const proto::FilledRect& rect) {
  for_each_rect_pixel(frame, rect.x0, rect.y0, rect.x1, rect.y1,
                      [&](int i, int j, float c) { blend(frame.pixel(i, j), rect.color, c); });
}

void draw(RgbImage& frame, const proto::Gradient& g) {
  if (g.colors.empty()) return;
  const double x0 = std::min(g.x0, g.x1), x1 = std::max(g.x0, g.x1);
  const double y0 = std::min(g.y0, g.y1), y1 = std::max(g.y0, g.y1);
  const double extent = g.vertical ? y1 - y0 : x1 - x0;
  if (!(extent > 0)) return;
  const auto n = static_cast<long>(g.colors.size());
  for_each_rect_pixel(frame, x0, y0, x1, y1, [&](int i, int j, float c) {
    const double f = g.vertical ? (y1 - (j + 0.5)) / extent : ((i + 0.5) - x0) / extent;
    const long k = std::clamp(static_cast<long>(std::floor(f * n)), 0L, n - 1);
    blend(frame.pixel(i, j), g.colors[static_cast<std::size_t>(k)], c);
  });
}

PenOrigin pen_origin(const proto::Text& t, const TextMetrics& m) {
  const TextBox& b = m.ink;
  const float xm = (b.x0 + b.x1) / 2, ym = (b.y0 + b.y1) / 2;
  float ax = b.x0, ay = b.y0;
  switch (t.anchor) {
    case proto::Anchor::top_left: ax = b.x0, ay = b.y0; break;
    case proto::Anchor::top: ax = xm, ay = b.y0; break;
    case proto::Anchor::top_right: ax = b.x1, ay = b.y0; break;
    case proto::Anchor::left: ax = b.x0, ay = ym; break;
    case proto::Anchor::center: ax = xm, ay = ym; break;
    case proto::Anchor::right: ax = b.x1, ay = ym; break;
    case proto::Anchor::bottom_left: ax = b.x0, ay = b.y1; break;
    case proto::Anchor::bottom: ax = xm, ay = b.y1; break;
    case proto::Anchor::bottom_right: ax = b.x1, ay = b.y1; break;
  }
  // The pen origin sits at -anchor from the anchor point; turn that offset with the text
  // (counter-clockwise on a y-down screen).
  const double a = static_cast<double>(t.angle_deg) * (std::numbers::pi / 180.0);
  const double c = std::cos(a), s = std::sin(a);
  return {static_cast<float>(t.x + (-ax) * c + (-ay) * s), static_cast<float>(t.y - (-ax) * s + (-ay) * c)};
}

void draw(RgbImage& frame, const proto::Text& text, Font& font) {
  if (frame.width <= 0 || frame.height <= 0 || text.utf8.empty() || !font.ok()) return;
  const TextMetrics m = font.measure(text.utf8, text.size_px);
  if (m.ink.empty()) return;
  const PenOrigin o = pen_origin(text, m);
  CoverageMask mask(frame.width, frame.height);
  font.rasterize(text.utf8, text.size_px, o.x, o.y, text.angle_deg,
                 PixelBox{0, 0, frame.width, frame.height}, [&](const GlyphCoverage& g) {
                   for (int j = 0; j < g.height; ++j)
                     for (int i = 0; i < g.width; ++i)
                       if (const std::uint8_t c = g.coverage[j * g.width + i])
                         mask.raise(g.x0 + i, g.y0 + j, c / 255.0f);
                 });
  mask.blend_into(frame, text.color);
}

std::string draw_display_list(RgbImage& frame, const proto::DisplayList& list, Font& font) {
  if (std::string err = proto::validate(list); !err.empty()) return err;
  for (const proto::Primitive& item : list.items) {
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, proto::Text>) {
            draw(frame, p, font);
          } else {
            draw(frame, p);
          }
        },
        item);
  }
  return "";
}

}  // namespace helio
