#include "tests/reference/fieldline_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helio::reference {
namespace {

std::uint8_t to8(double v) {
  if (!(v > 0.0)) return 0;
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
}

double psi_at(const SliceView& v, const MetricGeometry& g, const FluxFunction& f, double px, double py) {
  const SlicePoint s = slice_point(v, g, px, py);
  // Outside the grid the kernel clamps too; the clamp is in FluxFunction::sample.
  if (!std::isfinite(s.c0) || !std::isfinite(s.c1)) return std::numeric_limits<double>::quiet_NaN();
  return f.sample(s.c0, s.c1);
}

double contour_distance(const SliceView& v, const MetricGeometry& g, const FluxFunction& f, double px, double py) {
  if (f.levels < 1 || !(f.spacing() > 0.0)) return std::numeric_limits<double>::infinity();
  const double c = psi_at(v, g, f, px, py);
  const double gx = psi_at(v, g, f, px + 0.5, py) - psi_at(v, g, f, px - 0.5, py);
  const double gy = psi_at(v, g, f, px, py + 0.5) - psi_at(v, g, f, px, py - 0.5);
  const double grad = std::hypot(gx, gy);
  if (!(grad > 0.0) || !std::isfinite(c)) return std::numeric_limits<double>::infinity();
  const double k = std::clamp(std::floor((c - f.min) / f.spacing()), 0.0, f.levels - 1.0);
  return std::abs(c - f.level(static_cast<int>(k))) / grad;
}

double segment_distance(double x, double y, const LineSegment& s) {
  const double ax = s.b[0] - s.a[0], ay = s.b[1] - s.a[1];
  const double len2 = ax * ax + ay * ay;
  const double t = len2 > 0.0 ? std::clamp(((x - s.a[0]) * ax + (y - s.a[1]) * ay) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - s.a[0] - t * ax, y - s.a[1] - t * ay);
}

}  // namespace

LineImage render_slice_lines(const SliceView& view, const MetricGeometry& grid, std::span<const float> strength,
                             const SliceLineOverlay& lines, const Colormap* map, const ValueNormalization& norm,
                             const std::array<double, 3>& bg) {
  LineImage out;
  SliceImage& im = out.image;
  im.width = view.width;
  im.height = view.height;
  im.rgb.resize(static_cast<std::size_t>(3 * view.width * view.height));
  im.drawn.assign(static_cast<std::size_t>(view.width * view.height), 0);
  out.coverage.assign(static_cast<std::size_t>(view.width * view.height), 0.0f);
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * view.width + x;
      double rgb[3] = {bg[0], bg[1], bg[2]};
      const SlicePoint s = slice_point(view, grid, x + 0.5, y + 0.5);
      if (s.inside) {
        double d = std::numeric_limits<double>::infinity();
        if (lines.kind == SliceLineKind::contours) {
          d = contour_distance(view, grid, *lines.flux, x + 0.5, y + 0.5);
        } else {
          const double reach = lines.style.half_width + 0.5;  // beyond it a segment cannot cover
          for (const LineSegment& seg : lines.segments) {
            if (x + 0.5 < std::min(seg.a[0], seg.b[0]) - reach || x + 0.5 > std::max(seg.a[0], seg.b[0]) + reach ||
                y + 0.5 < std::min(seg.a[1], seg.b[1]) - reach || y + 0.5 > std::max(seg.a[1], seg.b[1]) + reach)
              continue;
            d = std::min(d, segment_distance(x + 0.5, y + 0.5, seg));
          }
        }
        const double cover = std::clamp(lines.style.half_width + 0.5 - d, 0.0, 1.0);
        if (cover > 0.0) {
          double col[3];
          if (map) {
            const Rgb c = evaluate(*map, normalize(norm, bilinear(grid, strength, s.c0, s.c1)));
            col[0] = c.r, col[1] = c.g, col[2] = c.b;
          } else {
            for (int ch = 0; ch < 3; ++ch) col[ch] = (*lines.style.mono)[ch];
          }
          for (int ch = 0; ch < 3; ++ch) rgb[ch] = cover * col[ch] + (1.0 - cover) * rgb[ch];
          im.drawn[at] = 1;
          out.coverage[at] = static_cast<float>(cover);
        }
      }
      for (int ch = 0; ch < 3; ++ch) im.rgb[3 * at + ch] = to8(rgb[ch]);
    }
  return out;
}

}  // namespace helio::reference
