#pragma once
// Field-line tracing, pure double-precision code shared by every mode: bidirectional RK4 on
// the unit direction of a vector field, with stopping rules that keep every line bounded.
//
// A line starts at a seed and is traced backward, then forward, each direction by RK4 steps
// of length h(p) along F / |F|. A direction ends at the first of:
//   steps     max_steps steps taken;
//   length    max_length of arc length covered;
//   boundary  the step would leave the domain: the line ends on the boundary (the crossing
//             of the straight step is found by bisection), so it never runs outside;
//   null      |F| <= null_level (or not finite) at the point or any RK4 stage: a null;
//   turn      the direction turns by more than 90 degrees within one step: a null, a
//             reversal or a cusp the step cannot resolve, so the line stops rather than zigzag;
//   loop      the forward direction comes back to the seed (within half a step, after having
//             been at least two steps away): the loop is closed at the seed after one turn and
//             the backward direction is not traced.
// So a line holds at most 2 max_steps + 1 points and no point outside the domain.
//
// Seeding (trace_lines): seeds on a lattice are taken in order; a seed whose lattice cell a
// line already traced passes through is skipped (lines would otherwise pile up on one
// another), and tracing stops once the lines hold `max_points` points in all.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "sim_side/geometry/vec3.hpp"

namespace helio {

// The field a line follows, in the frame its points live in (world coordinates).
class LineField {
 public:
  virtual ~LineField() = default;
  virtual bool inside(const Vec3& p) const = 0;  // in the traced domain
  virtual Vec3 value(const Vec3& p) const = 0;   // the field at p (p inside)
  virtual double step(const Vec3& p) const = 0;  // RK4 step length at p, > 0
};

struct TraceLimits {
  int max_steps = 4000;        // per direction
  double max_length = 1e300;   // per direction, world units
  double null_level = 0.0;     // |F| at or below this is a null
};

enum class LineStop { steps, length, boundary, null, turn, loop, none };
const char* line_stop_name(LineStop s);

struct FieldLine {
  std::vector<Vec3> points;     // backward end first; consecutive points form the segments
  std::vector<float> strength;  // |F| at each point
  bool closed = false;          // last point == first point (a closed loop)
  LineStop stop_backward = LineStop::none, stop_forward = LineStop::none;
  double length = 0.0;          // total arc length
};

// Traces the line through `seed`. A seed outside the domain or at a null gives a line of at
// most one point.
FieldLine trace_line(const LineField& field, const Vec3& seed, const TraceLimits& limits);

// A regular lattice of seeds: n[a] points per axis at origin + (i + 1/2) spacing[a].
struct SeedLattice {
  Vec3 origin{0.0, 0.0, 0.0};
  Vec3 spacing{1.0, 1.0, 1.0};
  std::array<int, 3> n{0, 0, 0};  // 1 on unused axes
  bool capped = false;            // the spacing was widened to stay within seed_max
  double requested_spacing = 0.0;
  std::int64_t requested_count = 0;  // the seeds at the requested spacing (above seed_max when capped)
  std::int64_t count() const { return static_cast<std::int64_t>(n[0]) * n[1] * n[2]; }
  Vec3 seed(int i, int j, int k) const {
    return {origin[0] + (i + 0.5) * spacing[0], origin[1] + (j + 0.5) * spacing[1], origin[2] + (k + 0.5) * spacing[2]};
  }
};

// A lattice over [lo, hi] on the first `dim` axes with points about `spacing` apart (each
// axis gets round(size / spacing) points, at least 1, spread evenly), widened until it holds
// at most seed_max points. A spacing that is not finite or <= 0 gives an empty lattice.
SeedLattice make_seed_lattice(const Vec3& lo, const Vec3& hi, int dim, double spacing, int seed_max);

struct LineSet {
  std::vector<FieldLine> lines;  // lines of two points or more
  std::int64_t seeds = 0;           // lattice points considered
  std::int64_t seeds_skipped = 0;   // already covered by a line, outside the domain or null
  std::int64_t points = 0;          // over all lines
  bool point_budget_hit = false;
  float strength_min = 0.0f, strength_max = 0.0f;  // over every point of every line
};

// Traces from every lattice seed (x fastest) that no earlier line covers; `accept` (may be
// empty) can reject seeds (e.g. outside a crop). Deterministic: the same input gives the same
// lines on every rank.
LineSet trace_lines(const LineField& field, const SeedLattice& lattice, const TraceLimits& limits,
                    std::int64_t max_points, const std::function<bool(const Vec3&)>& accept = {});

}  // namespace helio
