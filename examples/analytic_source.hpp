#pragma once
// The demo's FieldSource for the analytic problems: answers heliograph's requests block by
// block from a Problem at the time of the current render step, computing only what is asked
// (and keeping each block's arrays for the rest of that step, so the scenes of one step share
// them).
#include <map>
#include <memory>
#include <vector>

#include "examples/problem.hpp"
#include "sim_side/field/field_source.hpp"

namespace helio::demo {

class AnalyticSource final : public FieldSource {
 public:
  AnalyticSource(const Problem& problem, const MetricGeometry& grid, Engine engine, std::vector<SpeciesParams> species);

  // The time the next requests are for; forgets the arrays kept for the previous time.
  void set_time(double t);
  // Computes the whole state on `box` at the current time (every species' density and
  // velocity, each vector field the problem defines) and keeps it for the requests.
  void compute_state(const CellBox& box);

  bool moment(const FieldRequest& request, const BlockView& out) override;
  bool vector_component(VectorField field, int component, const BlockView& out) override;

 private:
  BlockFields& fields_on(const CellBox& box);

  const Problem& problem_;
  MetricGeometry grid_;
  Engine engine_;
  std::vector<SpeciesParams> species_;
  double time_ = 0.0;
  std::map<std::array<std::int64_t, 6>, std::unique_ptr<BlockFields>> blocks_;
  std::vector<Array> spare_;  // the previous step's arrays, reused
};

}  // namespace helio::demo
