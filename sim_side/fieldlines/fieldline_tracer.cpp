#include "sim_side/fieldlines/fieldline_tracer.hpp"

#include <algorithm>
#include <cmath>

namespace helio {
namespace {

enum class Probe { ok, outside, null };

struct Direction {
  Probe probe = Probe::null;
  Vec3 d{0.0, 0.0, 0.0};  // unit, times the tracing sign
  double magnitude = 0.0;
};

Direction direction(const LineField& f, const Vec3& p, double sign, double null_level) {
  Direction out;
  if (!f.inside(p)) {
    out.probe = Probe::outside;
    return out;
  }
  const Vec3 v = f.value(p);
  const double m = norm(v);
  out.magnitude = m;
  if (!std::isfinite(m) || !(m > null_level) || m == 0.0) return out;
  out.probe = Probe::ok;
  out.d = (sign / m) * v;
  return out;
}

// One RK4 step of length h from p (k1 = the direction at p). probe: ok, outside (a stage or
// the end point left the domain) or null (a stage met a null).
struct Rk4 {
  Probe probe = Probe::ok;
  Vec3 q{0.0, 0.0, 0.0};
  bool turns = false;  // a stage points more than 90 degrees away from k1
};

Rk4 rk4_step(const LineField& f, const Vec3& p, const Vec3& k1, double h, double sign, double null_level) {
  Rk4 out;
  const Direction k2 = direction(f, p + (0.5 * h) * k1, sign, null_level);
  const Direction k3 = k2.probe == Probe::ok ? direction(f, p + (0.5 * h) * k2.d, sign, null_level) : k2;
  const Direction k4 = k3.probe == Probe::ok ? direction(f, p + h * k3.d, sign, null_level) : k3;
  if (k4.probe != Probe::ok) {
    out.probe = k4.probe;
    return out;
  }
  out.turns = dot(k1, k2.d) < 0.0 || dot(k1, k3.d) < 0.0 || dot(k1, k4.d) < 0.0;
  out.q = p + (h / 6.0) * (k1 + 2.0 * k2.d + 2.0 * k3.d + k4.d);
  if (!f.inside(out.q)) out.probe = Probe::outside;
  return out;
}

// The step that ends on the boundary: the longest h' <= h whose RK4 step stays inside, by
// bisection on h' (so the last point lies on the traced curve, within ~1e-12 h of the boundary).
// Returns p itself when no step fits.
Vec3 step_to_boundary(const LineField& f, const Vec3& p, const Vec3& k1, double h, double sign, double null_level) {
  double lo = 0.0, hi = h;
  Vec3 best = p;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Rk4 s = rk4_step(f, p, k1, mid, sign, null_level);
    if (s.probe == Probe::ok) {
      lo = mid;
      best = s.q;
    } else {
      hi = mid;
    }
  }
  return best;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

struct Half {
  std::vector<Vec3> points;  // after the seed, in tracing order
  std::vector<float> strength;
  LineStop stop = LineStop::none;
  bool closed = false;
  double length = 0.0;
};

Half trace_half(const LineField& f, const Vec3& seed, const Direction& at_seed, double sign, const TraceLimits& lim,
                bool detect_loop) {
  Half h;
  Vec3 p = seed;
  Direction k1 = at_seed;
  k1.d = sign * at_seed.d;
  double far = 0.0;
  for (int step = 0;; ++step) {
    if (step >= lim.max_steps) {
      h.stop = LineStop::steps;
      break;
    }
    if (h.length >= lim.max_length) {
      h.stop = LineStop::length;
      break;
    }
    const double hs = std::min(f.step(p), lim.max_length - h.length);
    if (!(hs > 0.0) || !std::isfinite(hs)) {
      h.stop = LineStop::length;
      break;
    }
    const Rk4 s = rk4_step(f, p, k1.d, hs, sign, lim.null_level);
    if (s.probe == Probe::null) {
      h.stop = LineStop::null;
      break;
    }
    if (s.probe == Probe::ok && s.turns) {
      h.stop = LineStop::turn;
      break;
    }
    const bool leaves = s.probe == Probe::outside;
    const Vec3 q = leaves ? step_to_boundary(f, p, k1.d, hs, sign, lim.null_level) : s.q;
    if (detect_loop && far > 2.0 * hs && point_segment_distance(seed, p, q) <= 0.5 * hs) {
      h.length += norm(seed - p);
      h.points.push_back(seed);
      h.strength.push_back(static_cast<float>(at_seed.magnitude));
      h.closed = true;
      h.stop = LineStop::loop;
      break;
    }
    const Direction next = direction(f, q, sign, lim.null_level);
    // Arc length is the RK4 parameter (the field is followed at unit speed); a step cut short
    // by the boundary counts its straight part.
    const double moved = leaves ? norm(q - p) : hs;
    if (moved > 0.0) {
      h.length += moved;
      h.points.push_back(q);
      h.strength.push_back(static_cast<float>(next.magnitude));
    }
    far = std::max(far, norm(q - seed));
    if (leaves) {
      h.stop = LineStop::boundary;
      break;
    }
    if (next.probe != Probe::ok) {
      h.stop = next.probe == Probe::outside ? LineStop::boundary : LineStop::null;
      break;
    }
    p = q;
    k1 = next;
  }
  return h;
}

// Cells of the seed lattice that lines have passed through.
struct Occupancy {
  const SeedLattice& lattice;
  std::vector<std::uint8_t> cell;
  explicit Occupancy(const SeedLattice& l) : lattice(l), cell(static_cast<std::size_t>(l.count()), 0) {}
  std::int64_t index(const Vec3& p) const {
    std::int64_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double x = (p[a] - lattice.origin[a]) / lattice.spacing[a];
      if (!(x >= 0.0) || x >= lattice.n[a]) return -1;
      c[a] = static_cast<std::int64_t>(x);
    }
    return c[0] + lattice.n[0] * (c[1] + static_cast<std::int64_t>(lattice.n[1]) * c[2]);
  }
  void mark(const FieldLine& line) {
    const double fine = 0.5 * std::min({lattice.spacing[0], lattice.spacing[1], lattice.spacing[2]});
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
      const Vec3 &a = line.points[i], &b = line.points[i + 1];
      const int m = 1 + static_cast<int>(std::min(1e6, std::ceil(norm(b - a) / fine)));
      for (int s = 0; s <= m; ++s) {
        const std::int64_t c = index(a + (static_cast<double>(s) / m) * (b - a));
        if (c >= 0) cell[static_cast<std::size_t>(c)] = 1;
      }
    }
  }
};

}  // namespace

const char* line_stop_name(LineStop s) {
  switch (s) {
    case LineStop::steps: return "steps";
    case LineStop::length: return "length";
    case LineStop::boundary: return "boundary";
    case LineStop::null: return "null";
    case LineStop::turn: return "turn";
    case LineStop::loop: return "loop";
    case LineStop::none: return "none";
  }
  return "none";
}

FieldLine trace_line(const LineField& field, const Vec3& seed, const TraceLimits& limits) {
  FieldLine line;
  for (double c : seed)
    if (!std::isfinite(c)) return line;
  const Direction d0 = direction(field, seed, 1.0, limits.null_level);
  if (d0.probe == Probe::outside) return line;
  line.points.push_back(seed);
  line.strength.push_back(static_cast<float>(d0.magnitude));
  if (d0.probe != Probe::ok) {
    line.stop_backward = line.stop_forward = LineStop::null;
    return line;
  }
  const Half fwd = trace_half(field, seed, d0, 1.0, limits, true);
  line.stop_forward = fwd.stop;
  line.closed = fwd.closed;
  Half bwd;
  if (!fwd.closed) bwd = trace_half(field, seed, d0, -1.0, limits, false);
  line.stop_backward = fwd.closed ? LineStop::loop : bwd.stop;
  line.points.clear();
  line.strength.clear();
  line.points.reserve(bwd.points.size() + 1 + fwd.points.size());
  for (std::size_t i = bwd.points.size(); i-- > 0;) {
    line.points.push_back(bwd.points[i]);
    line.strength.push_back(bwd.strength[i]);
  }
  line.points.push_back(seed);
  line.strength.push_back(static_cast<float>(d0.magnitude));
  line.points.insert(line.points.end(), fwd.points.begin(), fwd.points.end());
  line.strength.insert(line.strength.end(), fwd.strength.begin(), fwd.strength.end());
  line.length = fwd.length + bwd.length;
  return line;
}

SeedLattice make_seed_lattice(const Vec3& lo, const Vec3& hi, int dim, double spacing, int seed_max) {
  SeedLattice l;
  l.origin = lo;
  l.requested_spacing = spacing;
  if (!(spacing > 0.0) || !std::isfinite(spacing) || seed_max < 1) return l;
  double s = spacing;
  for (int it = 0; it < 200; ++it) {
    double count = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double size = a < dim ? hi[a] - lo[a] : 0.0;
      const double k = size > 0.0 ? std::clamp(std::round(size / s), 1.0, 1e6) : 1.0;
      l.n[a] = static_cast<int>(k);
      l.spacing[a] = size > 0.0 ? size / k : 1.0;
      count *= k;
    }
    if (it == 0) l.requested_count = static_cast<std::int64_t>(count);
    if (count <= seed_max) break;
    l.capped = true;
    s *= std::pow(count / seed_max, 1.0 / std::max(1, dim)) * 1.001;
  }
  return l;
}

LineSet trace_lines(const LineField& field, const SeedLattice& lattice, const TraceLimits& limits,
                    std::int64_t max_points, const std::function<bool(const Vec3&)>& accept) {
  LineSet set;
  Occupancy occupied(lattice);
  bool any = false;
  for (int k = 0; k < lattice.n[2] && !set.point_budget_hit; ++k)
    for (int j = 0; j < lattice.n[1] && !set.point_budget_hit; ++j)
      for (int i = 0; i < lattice.n[0]; ++i) {
        if (set.points >= max_points) {
          set.point_budget_hit = true;
          break;
        }
        ++set.seeds;
        const Vec3 seed = lattice.seed(i, j, k);
        const std::int64_t c = occupied.index(seed);
        if ((c >= 0 && occupied.cell[static_cast<std::size_t>(c)]) || (accept && !accept(seed))) {
          ++set.seeds_skipped;
          continue;
        }
        FieldLine line = trace_line(field, seed, limits);
        if (line.points.size() < 2) {
          ++set.seeds_skipped;
          continue;
        }
        occupied.mark(line);
        for (float s : line.strength) {
          if (!std::isfinite(s)) continue;
          set.strength_min = any ? std::min(set.strength_min, s) : s;
          set.strength_max = any ? std::max(set.strength_max, s) : s;
          any = true;
        }
        set.points += static_cast<std::int64_t>(line.points.size());
        set.lines.push_back(std::move(line));
      }
  return set;
}

}  // namespace helio
