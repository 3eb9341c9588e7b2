#include "sim_side/geometry/region.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace helio {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

std::string pair_text(double a, double b) {
  std::ostringstream s;
  s.precision(12);
  s << "[" << a << ", " << b << "]";
  return s.str();
}

}  // namespace

Box domain_box(const MetricGeometry& g) {
  Box b;
  for (int i = 0; i < g.dim; ++i) {
    b.lo[i] = g.lo[i];
    b.hi[i] = g.hi[i];
  }
  return b;
}

Box world_box(const MetricGeometry& g, const CellBox& c, int dim) {
  Box b;
  for (int a = 0; a < std::min(dim, 3); ++a) {
    b.lo[a] = physical_from_code(g, a, static_cast<double>(c.lo[a]));
    b.hi[a] = physical_from_code(g, a, static_cast<double>(c.lo[a] + c.n[a]));
  }
  return b;
}

RegionResult resolve_region(const ExtentConfig& extent, const Box& domain, int dim) {
  RegionResult out;
  out.box = domain;
  for (int i = 0; i < 3; ++i) {
    const auto& axis = extent.axis[i];
    if (!axis) continue;
    const std::string key = "render.extent.x" + std::to_string(i + 1);
    if (i >= dim) {
      out.warnings.push_back(make_diagnostic(Severity::warning, key,
                                       "ignored: the grid is " + std::to_string(dim) + "D"));
      continue;
    }
    const double lo = (*axis)[0], hi = (*axis)[1];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      out.error = make_diagnostic(Severity::error, key, pair_text(lo, hi) + " must be finite");
      return out;
    }
    const double clo = std::max(lo, domain.lo[i]), chi = std::min(hi, domain.hi[i]);
    if (!(chi > clo)) {
      out.error = make_diagnostic(Severity::error, key,
                            pair_text(lo, hi) + " has no width left after clamping to the domain " +
                                pair_text(domain.lo[i], domain.hi[i]));
      return out;
    }
    out.box.lo[i] = clo;
    out.box.hi[i] = chi;
  }
  return out;
}

PanResult moving_view_offset(const MovingViewConfig& view, int dim, double t) {
  PanResult out;
  if (view.velocity.empty()) return out;
  const int n = static_cast<int>(view.velocity.size());
  if (n != dim || (n != 2 && n != 3)) {
    out.error = make_diagnostic(Severity::error, "render.moving_view.velocity",
                          "has " + std::to_string(n) + " components for a " + std::to_string(dim) +
                              "D run; give exactly " + std::to_string(dim));
    return out;
  }
  const double elapsed = std::max(0.0, t - view.start_time);
  for (int i = 0; i < n; ++i) out.offset[i] = view.velocity[i] * elapsed;
  return out;
}

Window wedge_bounding_box(double r_lo, double r_hi, double th_lo, double th_hi, bool mirror) {
  const double s_lo = std::sin(th_lo), s_hi = std::sin(th_hi);
  const double c_lo = std::cos(th_lo), c_hi = std::cos(th_hi);
  const double s_max = (th_lo <= kHalfPi && kHalfPi <= th_hi) ? 1.0 : std::max(s_lo, s_hi);
  const double s_min = std::min(s_lo, s_hi);
  Window w;
  w.hi[0] = r_hi * s_max;
  w.lo[0] = mirror ? -w.hi[0] : r_lo * s_min;
  // cos falls monotonically on [0, pi]: Z is largest at th_lo and smallest at th_hi.
  w.hi[1] = c_lo >= 0.0 ? r_hi * c_lo : r_lo * c_lo;
  w.lo[1] = c_hi <= 0.0 ? r_hi * c_hi : r_lo * c_hi;
  return w;
}

Window widen_to_aspect(const Window& w, int width, int height) {
  const double sx = w.hi[0] - w.lo[0], sy = w.hi[1] - w.lo[1];
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  Window out = w;
  if (sx < sy * aspect) {  // too narrow: widen x
    const double c = 0.5 * (w.lo[0] + w.hi[0]), half = 0.5 * sy * aspect;
    out.lo[0] = c - half;
    out.hi[0] = c + half;
  } else if (sx > sy * aspect) {  // too wide: widen y
    const double c = 0.5 * (w.lo[1] + w.hi[1]), half = 0.5 * sx / aspect;
    out.lo[1] = c - half;
    out.hi[1] = c + half;
  }
  return out;
}

Window data_window(RenderMode mode, const Box& region, bool mirror) {
  if (mode == RenderMode::meridional_slice)
    return wedge_bounding_box(region.lo[0], region.hi[0], region.lo[1], region.hi[1], mirror);
  Window w;
  w.lo = {region.lo[0], region.lo[1]};
  w.hi = {region.hi[0], region.hi[1]};
  return w;
}

std::array<int, 2> fit_frame_to(const Window& w, int width, int height) {
  const double sx = w.hi[0] - w.lo[0], sy = w.hi[1] - w.lo[1];
  std::array<int, 2> out{std::max(width, 1), std::max(height, 1)};
  if (!(sx > 0.0 && sy > 0.0) || !std::isfinite(sx / sy)) return out;
  const double aspect = sx / sy;
  if (aspect * out[1] < out[0]) out[0] = static_cast<int>(std::clamp(std::lround(aspect * out[1]), 1L, long{out[0]}));
  else out[1] = static_cast<int>(std::clamp(std::lround(out[0] / aspect), 1L, long{out[1]}));
  return out;
}

Window slice_window(RenderMode mode, const Box& region, bool mirror, const Vec3& pan, int width, int height) {
  Window w = data_window(mode, region, mirror);
  for (int i = 0; i < 2; ++i) {
    w.lo[i] += pan[i];
    w.hi[i] += pan[i];
  }
  return widen_to_aspect(w, width, height);
}

}  // namespace helio
