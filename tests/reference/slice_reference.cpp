#include "tests/reference/slice_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace helio::reference {
namespace {


double projection(DomeProjection p, double psi) {
  switch (p) {
    case DomeProjection::equidistant: return psi;
    case DomeProjection::gnomonic: return std::tan(psi);
    case DomeProjection::stereographic: return std::tan(psi / 2.0);
    case DomeProjection::orthographic: return std::sin(psi);
  }
  return psi;
}

std::uint8_t to8(double v) {
  if (!(v > 0.0)) return 0;
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
}

SlicePoint code_point(const MetricGeometry& g, double x, double y) {
  SlicePoint s;
  s.x = x;
  s.y = y;
  s.c0 = code_from_physical(g, 0, x);
  s.c1 = code_from_physical(g, 1, y);
  s.inside = s.c0 >= 0.0 && s.c0 <= g.cells[0] && s.c1 >= 0.0 && s.c1 <= g.cells[1];
  return s;
}

SlicePoint meridional_point(const MetricGeometry& g, double X, double Z, bool mirror) {
  SlicePoint s;
  if (mirror || X >= 0.0) s = code_point(g, std::sqrt(X * X + Z * Z), std::atan2(std::abs(X), Z));
  s.x = X;
  s.y = Z;
  return s;
}

}  // namespace

SlicePoint slice_point(const SliceView& v, const MetricGeometry& g, double px, double py) {
  const Window& w = v.window;
  // Offsets from the frame centre, in pixels.
  const double ox = px - 0.5 * v.width, oy = py - 0.5 * v.height;
  switch (v.kind) {
    case SliceKind::flat:
    case SliceKind::meridional: {
      const double x = 0.5 * (w.lo[0] + w.hi[0]) + ox * (w.hi[0] - w.lo[0]) / v.width;
      const double y = 0.5 * (w.lo[1] + w.hi[1]) - oy * (w.hi[1] - w.lo[1]) / v.height;
      return v.kind == SliceKind::flat ? code_point(g, x, y) : meridional_point(g, x, y, v.mirror);
    }
    case SliceKind::flat_dome:
    case SliceKind::meridional_dome: break;
  }
  const double u = 2.0 * ox / v.width;
  const double q_v = -2.0 * oy / v.height;
  const double q = std::hypot(u, q_v);
  if (q > 1.0) return {};
  if (v.kind == SliceKind::meridional_dome) return meridional_point(g, v.rim_radius * u, v.rim_radius * q_v, true);
  const double half = v.dome_fov / 2.0 * std::numbers::pi / 180.0;
  double x = v.dome_center[0], y = v.dome_center[1];
  if (q > 0.0) {
    const double rho = v.dome_radius * projection(v.projection, q * half) / projection(v.projection, half);
    x += rho * u / q;
    y += rho * q_v / q;
  }
  return code_point(g, x, y);
}

double bilinear(const MetricGeometry& g, std::span<const float> values, double c0, double c1) {
  const auto n0 = static_cast<long>(g.cells[0]), n1 = static_cast<long>(g.cells[1]);
  const double p0 = c0 - 0.5, p1 = c1 - 0.5;
  const double b0 = std::floor(p0), b1 = std::floor(p1);
  const double f0 = p0 - b0, f1 = p1 - b1;
  auto cell = [&](long i, long j) {
    i = std::clamp(i, 0L, n0 - 1);
    j = std::clamp(j, 0L, n1 - 1);
    return static_cast<double>(values[static_cast<std::size_t>(j * n0 + i)]);
  };
  const long i = static_cast<long>(b0), j = static_cast<long>(b1);
  return (1.0 - f1) * ((1.0 - f0) * cell(i, j) + f0 * cell(i + 1, j)) +
         f1 * ((1.0 - f0) * cell(i, j + 1) + f0 * cell(i + 1, j + 1));
}

SliceImage render_slice(const SliceView& view, const MetricGeometry& grid, std::span<const float> values,
                        const Colormap& map, const ValueNormalization& norm, const std::array<double, 3>& background) {
  SliceImage img;
  img.width = view.width;
  img.height = view.height;
  const std::size_t n = static_cast<std::size_t>(view.width) * static_cast<std::size_t>(view.height);
  img.rgb.resize(3 * n);
  img.drawn.assign(n, 0);
  const std::array<std::uint8_t, 3> bg{to8(background[0]), to8(background[1]), to8(background[2])};
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * view.width + x;
      std::uint8_t* out = img.rgb.data() + 3 * at;
      std::copy(bg.begin(), bg.end(), out);
      const SlicePoint p = slice_point(view, grid, x + 0.5, y + 0.5);
      if (!p.inside) continue;
      const double v = bilinear(grid, values, p.c0, p.c1);
      if (!std::isfinite(v)) {
        ++img.non_finite;
        continue;
      }
      const Rgb c = evaluate(map, normalize(norm, v));
      out[0] = to8(c.r);
      out[1] = to8(c.g);
      out[2] = to8(c.b);
      img.drawn[at] = 1;
    }
  }
  return img;
}

}  // namespace helio::reference
