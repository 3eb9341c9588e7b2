#include "sim_side/config/alpha_peaks.hpp"

#include <algorithm>
#include <cmath>

namespace helio {
namespace {

// One piecewise-linear function on [0, 1], as points with non-decreasing positions; constant
// beyond its ends. Two points at one position make a step (the later one holds from there on).
using Pieces = std::vector<AlphaPoint>;

// The value just left (right = false) or right of x.
double limit(const Pieces& f, double x, bool right) {
  if (f.empty()) return 0.0;
  if (x < f.front().position || (x == f.front().position && !right)) return f.front().alpha;
  if (x > f.back().position || (x == f.back().position && right)) return f.back().alpha;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i].position == x) {
      if (!right) return f[i].alpha;  // the first point at x
      std::size_t j = i;
      while (j + 1 < f.size() && f[j + 1].position == x) ++j;
      return f[j].alpha;  // the last point at x
    }
    if (i + 1 < f.size() && f[i].position < x && x < f[i + 1].position) {
      const double u = (x - f[i].position) / (f[i + 1].position - f[i].position);
      return f[i].alpha + u * (f[i + 1].alpha - f[i].alpha);
    }
  }
  return f.back().alpha;
}

Pieces tent(const AlphaPeak& p) {
  const double o = std::clamp(p.opacity, 0.0, 1.0);
  Pieces t;
  // Cut at [0, 1] where the tent reaches past them, keeping its slopes.
  const double lo = p.position - p.width, hi = p.position + p.width;
  if (lo > 0.0) t.push_back({0.0, 0.0});
  t.push_back({std::max(lo, 0.0), lo >= 0.0 ? 0.0 : o * (1.0 - (p.position - 0.0) / p.width)});
  if (p.position > 0.0 && p.position < 1.0) t.push_back({p.position, o});
  t.push_back({std::min(hi, 1.0), hi <= 1.0 ? 0.0 : o * (1.0 - (1.0 - p.position) / p.width)});
  if (hi < 1.0) t.push_back({1.0, 0.0});
  for (AlphaPoint& a : t) a.alpha = std::max(a.alpha, 0.0);
  return t;
}

}  // namespace

std::vector<AlphaPoint> alpha_envelope(std::span<const AlphaPoint> ramp, std::span<const AlphaPeak> peaks) {
  std::vector<Pieces> fs;
  if (!ramp.empty()) fs.emplace_back(ramp.begin(), ramp.end());
  for (const AlphaPeak& p : peaks) fs.push_back(tent(p));
  if (fs.empty()) return {{0.0, 0.0}};
  std::vector<double> xs{0.0, 1.0};
  for (const Pieces& f : fs)
    for (const AlphaPoint& a : f) xs.push_back(std::clamp(a.position, 0.0, 1.0));
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  // Between two breakpoints every function is linear: add where any two cross.
  std::vector<double> cuts = xs;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double a = xs[k], b = xs[k + 1];
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j) {
        const double di = limit(fs[i], a, true) - limit(fs[j], a, true);
        const double dj = limit(fs[i], b, false) - limit(fs[j], b, false);
        if ((di < 0.0 && dj > 0.0) || (di > 0.0 && dj < 0.0)) cuts.push_back(a + (b - a) * di / (di - dj));
      }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  auto highest = [&](double x, bool right) {
    double v = 0.0;
    for (const Pieces& f : fs) v = std::max(v, limit(f, x, right));
    return v;
  };
  std::vector<AlphaPoint> out;
  for (double x : cuts) {
    const double l = highest(x, false), r = highest(x, true);
    out.push_back({x, l});
    if (r != l) out.push_back({x, r});
  }
  // Drop points on the straight line between their neighbours: the same function, fewer points.
  std::vector<AlphaPoint> lean;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!lean.empty() && i + 1 < out.size()) {
      const AlphaPoint &p = lean.back(), &q = out[i], &n = out[i + 1];
      if (p.position < q.position && q.position < n.position) {
        const double on = p.alpha + (n.alpha - p.alpha) * (q.position - p.position) / (n.position - p.position);
        if (std::abs(on - q.alpha) <= 1e-12) continue;
      }
    }
    lean.push_back(out[i]);
  }
  return lean;
}

}  // namespace helio
