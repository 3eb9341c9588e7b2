#pragma once
// What every analytic demo problem provides: on one block of cells at one time, the species'
// fluids (density, velocity, temperature) and the physical-basis E (GR: D), B and J. Values sit
// at cell centres in physical coordinates ((x, y, z) or (r, theta, phi)); vector components
// are in the orthonormal physical basis of those coordinates. Each array is computed when
// first asked for and kept while the block and time stay the same, so a scene that needs B
// three times (Bmag) or E after B (E = -V x B) evaluates B once.
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "examples/demo_options.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/metric.hpp"

namespace helio::demo {

using Array = std::vector<double>;  // one value per cell of a block, x1 fastest

// Cell-centre physical coordinates of a block, per axis (every grid here maps each axis on
// its own). Axes beyond the grid's dimension hold one coordinate, 0.
struct Cells {
  CellBox box;
  std::array<std::vector<double>, 3> x;
  std::size_t size() const { return x[0].size() * x[1].size() * x[2].size(); }
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    return i + x[0].size() * (j + x[1].size() * k);
  }
};
Cells cell_centres(const MetricGeometry& g, const CellBox& box);

class BlockFields {
 public:
  BlockFields(Cells cells, double time) : cells_(std::move(cells)), time_(time) {}
  virtual ~BlockFields() = default;
  BlockFields(const BlockFields&) = delete;
  BlockFields& operator=(const BlockFields&) = delete;

  const Cells& cells() const { return cells_; }
  double time() const { return time_; }

  // Lab-frame number density of species s (0-based).
  virtual const Array& density(int s) = 0;
  // Component c (1..3) of the three-velocity of species s, in units of c (|v| < 1).
  virtual const Array& velocity(int s, int c) = 0;
  // kT / (m c^2) of species s.
  virtual double temperature(int s) const = 0;
  // Component c (1..3) of a vector field; nullptr when the problem does not define it.
  virtual const Array* field(VectorField f, int c) = 0;
  // The lapse alpha of the normal observers (GR problems); nullptr means 1.
  virtual const Array* lapse() { return nullptr; }

  // Recycling: kept() takes arrays from `spare` before allocating, and release() moves every
  // kept array there. Fresh pages are costly (a block's array is megabytes), so a source that
  // replaces its blocks every step hands the old arrays on.
  void use_spare(std::vector<Array>* spare) { spare_ = spare; }
  void release();

 protected:
  // Calls f(n, x1, x2, x3) for every cell, n its index into the block's arrays.
  template <class F>
  void each_cell(F&& f) const {
    for (std::size_t k = 0; k < cells_.x[2].size(); ++k)
      for (std::size_t j = 0; j < cells_.x[1].size(); ++j)
        for (std::size_t i = 0; i < cells_.x[0].size(); ++i)
          f(cells_.index(i, j, k), cells_.x[0][i], cells_.x[1][j], cells_.x[2][k]);
  }

  // "name<index>", the key of a per-species array.
  static std::string key(const char* name, int index) {
    std::string k(name);
    k += std::to_string(index);
    return k;
  }
  // The `n` arrays kept under `key`, made by `fill` (given n arrays of size()) on first use.
  const std::vector<Array>& kept(const std::string& key, std::size_t n,
                                 const std::function<void(std::vector<Array>&)>& fill);

 private:
  Cells cells_;
  double time_;
  std::map<std::string, std::vector<Array>> kept_;
  std::vector<Array>* spare_ = nullptr;
};

class Problem {
 public:
  virtual ~Problem() = default;
  virtual std::unique_ptr<BlockFields> on(Cells cells, double time) const = 0;
};

struct ProblemSetup {
  MetricGeometry grid;
  std::vector<SpeciesParams> species;
  std::uint64_t seed = 1;
  double front_speed = 0.0;
};

std::unique_ptr<Problem> make_problem(ProblemKind kind, const ProblemSetup& setup);

// Helpers on three-component arrays (index 0..2 = component 1..3).
// out = scale * (a x b) at every cell.
void cross_into(const std::vector<Array>& a, const std::vector<Array>& b, double scale, std::vector<Array>& out);
// Scales velocities faster than vmax down to vmax (a guard; the problems stay below it).
void cap_speed(std::vector<Array>& v, double vmax);

}  // namespace helio::demo
