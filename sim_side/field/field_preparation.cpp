#include "sim_side/field/field_preparation.hpp"

#include <cmath>

namespace helio {
namespace {

bool fetch(const FieldRequest& r, int component, FieldSource& src, ScalarBlock& blk) {
  if (r.is_vector()) {
    const VectorField f = r.quantity == Quantity::E ? VectorField::E : r.quantity == Quantity::B ? VectorField::B : VectorField::J;
    return src.vector_component(f, component, blk.active());
  }
  FieldRequest one = r;
  if (r.quantity == Quantity::Vmag) {
    one.quantity = Quantity::V;
    one.index = {component, -1};
  }
  return src.moment(one, blk.active());
}

// Adds the square of every active cell of `c` into `acc`.
void accumulate_square(const ScalarBlock& c, ScalarBlock& acc) {
  for (std::size_t i = 0; i < acc.data.size(); ++i) acc.data[i] += c.data[i] * c.data[i];
}

}  // namespace

bool prepare_scalar(const FieldRequest& request, FieldSource& source, const HaloExchange& halo, int dim,
                    std::vector<ScalarBlock>& out, std::string* error) {
  const auto& boxes = halo.boxes();
  out.clear();
  for (int idx : halo.local_indices()) out.emplace_back(boxes[idx], dim);
  const bool magnitude = request.quantity == Quantity::Vmag || (request.is_vector() && request.magnitude);
  bool ok = true;
  for (ScalarBlock& blk : out) {
    if (!magnitude) {
      ok = ok && fetch(request, request.index[0], source, blk);
      continue;
    }
    ScalarBlock part(blk.box, dim);
    for (int c = 1; c <= 3 && ok; ++c) {
      ok = fetch(request, c, source, part);
      accumulate_square(part, blk);
    }
    for (float& v : blk.data) v = std::sqrt(v);
  }
  if (!halo.all(ok)) {
    if (error)
      *error = (ok ? "another rank's field source cannot provide " : "the field source cannot provide ") +
               to_string(request);
    return false;
  }
  halo.fill(out);
  return true;
}

}  // namespace helio
