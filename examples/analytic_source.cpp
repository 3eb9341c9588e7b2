#include "examples/analytic_source.hpp"

#include "examples/fluid_moments.hpp"
#include "examples/staging.hpp"

namespace helio::demo {

AnalyticSource::AnalyticSource(const Problem& problem, const MetricGeometry& grid, Engine engine,
                               std::vector<SpeciesParams> species)
    : problem_(problem), grid_(grid), engine_(engine), species_(std::move(species)) {}

void AnalyticSource::set_time(double t) {
  if (t == time_ && !blocks_.empty()) return;
  time_ = t;
  for (auto& [key, fields] : blocks_) fields->release();
  blocks_.clear();
}

BlockFields& AnalyticSource::fields_on(const CellBox& box) {
  const std::array<std::int64_t, 6> key{box.lo[0], box.lo[1], box.lo[2], box.n[0], box.n[1], box.n[2]};
  auto& slot = blocks_[key];
  if (!slot) {
    slot = problem_.on(cell_centres(grid_, box), time_);
    slot->use_spare(&spare_);
  }
  return *slot;
}

void AnalyticSource::compute_state(const CellBox& box) {
  BlockFields& f = fields_on(box);
  for (int s = 0; s < static_cast<int>(species_.size()); ++s) {
    f.density(s);
    for (int c = 1; c <= 3; ++c) f.velocity(s, c);
  }
  for (VectorField v : {VectorField::E, VectorField::B, VectorField::J})
    for (int c = 1; c <= 3; ++c) f.field(v, c);
}

bool AnalyticSource::moment(const FieldRequest& request, const BlockView& out) {
  Array values;
  if (!fluid_moment(request, fields_on(out.box), species_, engine_, values)) return false;
  store(values, out);
  return true;
}

bool AnalyticSource::vector_component(VectorField field, int component, const BlockView& out) {
  if (component < 1 || component > 3) return false;
  const Array* values = fields_on(out.box).field(field, component);
  if (!values) return false;
  store(*values, out);
  return true;
}

}  // namespace helio::demo
