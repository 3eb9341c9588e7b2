#pragma once
// The demo's own settings: the [demo] table of the simulation TOML (which problem to run, how
// many steps, the time step, the seed, the rank layout, a .npy replay) and the mass and
// charge of each [[particles.species]]. Loading never throws for user mistakes; diagnostics
// name the key and its line, as sim_side/config/config.hpp does for [render].
#include <cstdint>
#include <string>
#include <vector>

#include "sim_side/config/config.hpp"

namespace helio::demo {

enum class ProblemKind { turbulence, islands, magnetosphere, accretion };

const char* problem_name(ProblemKind p);
// Why `p` cannot run on `grid`; empty when it can.
std::string problem_mismatch(ProblemKind p, const GridConfig& grid);

struct SpeciesParams {
  double mass = 1.0;
  double charge = -1.0;  // species 1, 3, ... default to electrons, 2, 4, ... to positrons
};

struct DemoOptions {
  ProblemKind problem = ProblemKind::turbulence;  // default: the one that fits the grid
  std::int64_t steps = 20;  // time steps after the initial state (step 0)
  bool steps_given = false; // steps came from the file or the command line
  double dt = 1.0;
  std::int64_t seed = 1;
  std::vector<std::int64_t> decomposition;  // ranks per axis; empty = MPI_Dims_create
  int decomposition_line = 0;
  double front_speed = 0.0;  // > 0: a compressive density front sweeps along x1 (turbulence)
  std::string replay;                      // a .npy path or a glob (one file per step)
  std::vector<std::string> replay_vector;  // empty, or the B1, B2, B3 paths or globs
  std::vector<SpeciesParams> species;      // one per [[particles.species]]
  // Analytic problems: compute the whole state (every species' density and velocity, E or
  // D, B and J) on every step, as a simulation advancing its fields would, so the cost of
  // rendering can be set against steps that cost something (bench/suite_throughput.sh).
  // Off: a step costs nothing and fields are computed only when a frame is due.
  bool compute_every_step = false;
};

struct DemoLoad {
  DemoOptions options;
  std::vector<Diagnostic> diagnostics;  // sorted by line
  bool ok() const;
};

// Reads [demo] and the species' mass / charge from the TOML text; `sim` is the simulation
// part of the already loaded Config (its grid picks the default problem and must suit the
// chosen one). A TOML syntax error is reported once, without a key.
DemoLoad load_demo_string(const std::string& toml_text, const std::string& source_name, const SimulationConfig& sim);
DemoLoad load_demo_file(const std::string& path, const SimulationConfig& sim);

}  // namespace helio::demo
