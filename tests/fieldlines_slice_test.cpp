// Field lines over 2D frames, through the kernels:
//  - flux contours of the Fadeev island chain lie on the analytic psi levels (within a pixel)
//    and every analytic contour is drawn;
//  - meridional dipole streamlines lie on r = L sin^2(theta), mirrored into the X < 0 half;
//  - the kernel's drawing equals the double-precision reference within 1 LSB;
//  - rendered over 1, 4 and 8 blocks the frames are equal within 1 LSB (lines alone and
//    over a heatmap).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/fieldlines_support.hpp"

namespace helio::test {
namespace {


struct Fadeev {
  double k = 1.0, eps = 0.5;
  double psi(double x, double y) const { return std::log(std::cosh(k * y) + eps * std::cos(k * x)); }
  Vec3 b(double x, double y) const {
    const double d = std::cosh(k * y) + eps * std::cos(k * x);
    return {k * std::sinh(k * y) / d, k * eps * std::sin(k * x) / d, 0.0};
  }
};

LineSliceCase fadeev_case(int bin) {
  LineSliceCase c;
  c.grid.resolution = {128, 64};
  c.grid.extent = {{0.0, 4 * std::numbers::pi}, {-std::numbers::pi, std::numbers::pi}};
  c.render.width = 256;
  c.render.height = 128;
  c.render.fieldlines.bin = bin;
  c.render.fieldlines.levels = 16;
  c.render.fieldlines.tube_px = 1.5;
  c.render.fieldlines.color = std::array<double, 3>{1.0, 1.0, 1.0};
  const Fadeev f;
  c.field = [f](const Vec3& p) { return f.b(p[0], p[1]); };
  return c;
}

struct ContourFigures {
  double max_offset = 0.0;      // px beyond the half width, over drawn pixels
  double mean_offset = 0.0;
  std::int64_t drawn = 0, excluded = 0;
  std::int64_t on_contour = 0, missed = 0;  // analytic contour pixels, and those not drawn
  double p95_distance = 0.0;    // px from a drawn pixel to the analytic contour, 95th percentile
};

ContourFigures contour_figures(const LineSliceFrame& f, const LineSliceCase& c) {
  const Fadeev fa;
  const FluxFunction& psi = *f.lines.flux;
  const MetricGeometry& g = f.geometry;
  // The constant psi is free up to: the mean offset over the nodes.
  double shift = 0.0;
  for (std::int64_t j = 0; j < psi.grid.n[1]; ++j)
    for (std::int64_t i = 0; i < psi.grid.n[0]; ++i)
      shift += psi.at(i, j) - fa.psi(physical_from_code(g, 0, psi.grid.node(0, i)), physical_from_code(g, 1, psi.grid.node(1, j)));
  shift /= static_cast<double>(psi.psi.size());
  const double pw = (f.view.window.hi[0] - f.view.window.lo[0]) / f.view.width;
  double bmax = 0.0;
  for (int y = 0; y < f.view.height; ++y)
    for (int x = 0; x < f.view.width; ++x) {
      const auto s = reference::slice_point(f.view, g, x + 0.5, y + 0.5);
      if (s.inside) bmax = std::max(bmax, norm(fa.b(s.x, s.y)));
    }
  ContourFigures out;
  const double hw = c.render.fieldlines.tube_px / 2;
  double sum = 0.0;
  std::vector<double> distances;
  for (int y = 0; y < f.view.height; ++y)
    for (int x = 0; x < f.view.width; ++x) {
      const auto s = reference::slice_point(f.view, g, x + 0.5, y + 0.5);
      if (!s.inside) continue;
      const double gb = norm(fa.b(s.x, s.y));
      const double pa = fa.psi(s.x, s.y) + shift;
      const double k = std::clamp(std::floor((pa - psi.min) / psi.spacing()), 0.0, psi.levels - 1.0);
      const double da = std::abs(pa - psi.level(static_cast<int>(k))) / (gb * pw);  // px to the analytic contour
      const int cover = f.frame.pixels[3 * (static_cast<std::size_t>(y) * f.view.width + x)];
      // Near the X- and O-points |grad psi| vanishes and a distance in pixels means little.
      if (gb < 0.1 * bmax) {
        out.excluded += cover >= 128;
        continue;
      }
      if (cover >= 128) {  // drawn: its own distance to the drawn contour is <= half width
        ++out.drawn;
        distances.push_back(da);
        const double off = std::max(0.0, da - hw);
        out.max_offset = std::max(out.max_offset, off);
        sum += off;
      }
      if (da <= 0.25) {
        ++out.on_contour;
        out.missed += cover < 128;
      }
    }
  out.mean_offset = out.drawn ? sum / out.drawn : 0.0;
  if (!distances.empty()) {
    std::sort(distances.begin(), distances.end());
    out.p95_distance = distances[static_cast<std::size_t>(0.95 * static_cast<double>(distances.size() - 1))];
  }
  return out;
}

TEST(FieldLinesSlice, FadeevContoursLieOnTheAnalyticLevels) {
  std::printf("[fieldlines contours] Fadeev eps 0.5, 128x64 grid, 256x128 frame, 16 levels, 1.5 px lines\n");
  for (int bin : {1, 2, 4}) {
    const LineSliceCase c = fadeev_case(bin);
    const LineSliceFrame f = render_line_slice(c, {whole(c.grid)});
    const ContourFigures m = contour_figures(f, c);
    std::printf("  bin %d: %lld px drawn, 95%% within %.2f px of the analytic contour, offset beyond the half width: "
                "max %.2f px, mean %.3f px; analytic contour pixels drawn %lld / %lld (%lld px near the X/O points not "
                "judged)\n",
                bin, static_cast<long long>(m.drawn), m.p95_distance, m.max_offset, m.mean_offset,
                static_cast<long long>(m.on_contour - m.missed), static_cast<long long>(m.on_contour),
                static_cast<long long>(m.excluded));
    EXPECT_GT(m.drawn, 2000);
    EXPECT_GT(m.on_contour, 1000);
    if (bin == 1) {
      EXPECT_LE(m.max_offset, 0.25);
      EXPECT_EQ(m.missed, 0);
    } else if (bin == 2) {
      EXPECT_LE(m.max_offset, 1.0);
      EXPECT_LE(m.missed, m.on_contour / 100);
    } else {
      // bin 4 averages each island over 16 x 16 coarse cells: the smoothing moves the
      // contours where |B| is weak (next to the O-points) by a few pixels; the mean stays
      // small. With the bicubic psi 95% of the drawn pixels lie within a pixel of the exact
      // level and more than 95% of the exact contour is drawn (bilinear: 93%, max 3.4 px).
      EXPECT_LE(m.max_offset, 3.0);
      EXPECT_LE(m.mean_offset, 0.05);
      EXPECT_LE(m.p95_distance, 1.0);
      EXPECT_LE(m.missed, m.on_contour / 20);
    }
    if (bin == 2) save_artifact(f.frame, "fieldlines_fadeev_contours");
  }
}

TEST(FieldLinesSlice, ContoursMatchTheReference) {
  LineSliceCase c = fadeev_case(2);
  c.render.fieldlines.color.reset();  // by |B|, automatic range
  c.render.fieldlines.colormap = "inferno";
  c.background = {0.1f, 0.15f, 0.3f};
  const LineSliceFrame f = render_line_slice(c, {whole(c.grid)});
  const reference::LineImage ref = reference_lines(f, c);
  Rgb8Image r{ref.image.width, ref.image.height, ref.image.rgb};
  const ImageDiff d = compare(f.frame, r);
  std::printf("[fieldlines contours] kernel vs reference: %s\n", d.summary().c_str());
  EXPECT_LE(d.max_lsb, 1);
  EXPECT_GT(std::count(ref.image.drawn.begin(), ref.image.drawn.end(), 1), 2000);
}

LineSliceCase dipole_case(Metric metric, bool mirror) {
  LineSliceCase c;
  c.grid.metric = metric;
  c.grid.resolution = {128, 64};
  c.grid.extent = {{1.0, 8.0}, {0.0, std::numbers::pi}};
  if (metric == Metric::qspherical) c.grid.qsph_h = 0.3;
  c.render.width = mirror ? 256 : 128;
  c.render.height = 256;
  c.render.mirror = mirror;
  c.render.fieldlines.bin = 2;
  c.render.fieldlines.seed_px = 24;
  c.render.fieldlines.tube_px = 1.5;
  c.render.fieldlines.color = std::array<double, 3>{1.0, 1.0, 1.0};
  c.field = [](const Vec3& p) {
    const double r = p[0], th = p[1];
    return Vec3{2.0 * std::cos(th) / (r * r * r), std::sin(th) / (r * r * r), 0.0};
  };
  return c;
}

TEST(FieldLinesSlice, MeridionalDipoleLinesLieOnTheAnalyticOnes) {
  for (Metric m : {Metric::spherical, Metric::qspherical}) {
    const LineSliceCase c = dipole_case(m, true);
    const LineSliceFrame f = render_line_slice(c, {whole(c.grid)});
    // The analytic line through each traced line's seed, L = r / sin^2(theta) there.
    std::vector<double> L;
    for (const FieldLine& l : f.lines.lines.set.lines) {
      double best = 0.0, r_best = 0.0;
      for (const Vec3& p : l.points) {
        const double r = std::hypot(p[0], p[1]);
        if (r > r_best) r_best = r, best = r / std::pow(p[0] / r, 2);  // the apex is well inside
      }
      L.push_back(best);
    }
    ASSERT_GE(L.size(), 4u);
    const double pw = slice_pixel_world(f.view);
    double worst = 0.0;
    std::int64_t drawn = 0, left = 0, right = 0, near_axis = 0;
    for (int y = 0; y < f.view.height; ++y)
      for (int x = 0; x < f.view.width; ++x) {
        if (f.frame.pixels[3 * (static_cast<std::size_t>(y) * f.view.width + x)] < 128) continue;
        ++drawn;
        (x < f.view.width / 2 ? left : right) += 1;
        const auto s = reference::slice_point(f.view, f.geometry, x + 0.5, y + 0.5);
        const double X = std::abs(s.x), Z = s.y, r = std::hypot(X, Z), st = X / r, ct = Z / r;
        double d = 1e300;
        for (double l : L) {
          // First-order distance to r = l sin^2(theta): |F| / |grad F|, F = r - l sin^2(theta).
          const double F = r - l * st * st, gt = -2.0 * l * st * ct / r;
          d = std::min(d, std::abs(F) / std::hypot(1.0, gt));
        }
        // Within a coarse cell of the axis the coarse field is held at its first node's value
        // (B_theta does not vanish there), so lines that graze the axis are not judged.
        if (X < 3.0 * pw) {
          ++near_axis;
          continue;
        }
        worst = std::max(worst, d / pw);
      }
    std::printf("[fieldlines meridional] dipole %s, %zu lines, %lld px drawn (%lld left, %lld right of the axis): "
                "farthest drawn pixel %.2f px from the analytic line (half width %.2f; %lld px within 3 px of the axis "
                "not judged)\n",
                metric_name(m), L.size(), static_cast<long long>(drawn), static_cast<long long>(left),
                static_cast<long long>(right), worst, c.render.fieldlines.tube_px / 2, static_cast<long long>(near_axis));
    EXPECT_LE(worst, c.render.fieldlines.tube_px / 2 + 1.0);
    EXPECT_GT(drawn, 1000);
    // Mirrored: the X < 0 half holds the same lines.
    EXPECT_NEAR(static_cast<double>(left), static_cast<double>(right), 0.02 * drawn);
    if (m == Metric::spherical) save_artifact(f.frame, "fieldlines_dipole_meridional");
  }
}

TEST(FieldLinesSlice, MeridionalLinesMatchTheReference) {
  for (bool mirror : {true, false}) {
    LineSliceCase c = dipole_case(Metric::qspherical, mirror);
    c.render.fieldlines.color.reset();
    c.render.fieldlines.log = true;  // |B_pol| spans decades
    c.background = {0.2f, 0.2f, 0.2f};
    const LineSliceFrame f = render_line_slice(c, {whole(c.grid)});
    const reference::LineImage ref = reference_lines(f, c);
    Rgb8Image r{ref.image.width, ref.image.height, ref.image.rgb};
    const ImageDiff d = compare(f.frame, r);
    std::printf("[fieldlines meridional] kernel vs reference (mirror %d): %s\n", mirror, d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1);
    EXPECT_GT(std::count(ref.image.drawn.begin(), ref.image.drawn.end(), 1), 1000);
  }
}

void expect_seamless(const LineSliceCase& c, const std::string& name) {
  const auto splits = seamless_splits(whole(c.grid));
  const LineSliceFrame one = render_line_slice(c, splits[0]);
  for (std::size_t s = 1; s < splits.size(); ++s) {
    const LineSliceFrame many = render_line_slice(c, splits[s]);
    const ImageDiff d = compare(one.frame, many.frame);
    std::printf("[fieldlines seamless] %-34s %zu blocks vs 1: %s\n", name.c_str(), splits[s].size(), d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << name;
  }
}

TEST(FieldLinesSlice, SeamlessOverBlocks) {
  LineSliceCase contours = fadeev_case(4);
  contours.render.fieldlines.color.reset();
  expect_seamless(contours, "Fadeev contours (by |B|)");
  contours.heatmap = [](const Vec3& p) { return 0.5 + 0.4 * std::sin(p[0]) * std::cos(p[1]); };
  expect_seamless(contours, "Fadeev contours over a heatmap");
  LineSliceCase dipole = dipole_case(Metric::qspherical, true);
  dipole.render.fieldlines.bin = 4;
  dipole.render.fieldlines.color.reset();
  dipole.render.fieldlines.log = true;
  expect_seamless(dipole, "qspherical dipole streamlines");
  dipole.heatmap = [](const Vec3& p) { return 0.5 + 0.5 * std::cos(p[1]); };
  expect_seamless(dipole, "dipole streamlines over a heatmap");
}

TEST(FieldLinesSlice, LinesAreDrawnOverTheHeatmap) {
  LineSliceCase c = fadeev_case(4);
  c.heatmap = [](const Vec3&) { return 0.0; };  // viridis' dark end everywhere
  const LineSliceFrame f = render_line_slice(c, {whole(c.grid)});
  std::int64_t white = 0, heat = 0;
  for (std::size_t i = 0; i < f.frame.pixels.size(); i += 3) {
    white += f.frame.pixels[i] == 255 && f.frame.pixels[i + 1] == 255;
    heat += f.frame.pixels[i] < 100;
  }
  EXPECT_GT(white, 1000);  // the lines, opaque white at their centre
  EXPECT_GT(heat, white);  // the heatmap around them
}

}  // namespace
}  // namespace helio::test
