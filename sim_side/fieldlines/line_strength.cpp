#include "sim_side/fieldlines/line_strength.hpp"

#include <cmath>

namespace helio {

bool prepare_line_strength(VectorField field, FieldSource& source, const HaloExchange& halo, int dim,
                           std::vector<ScalarBlock>& out, std::string* error) {
  const auto& boxes = halo.boxes();
  out.clear();
  for (int idx : halo.local_indices()) out.emplace_back(boxes[idx], dim);
  bool ok = true;
  for (ScalarBlock& blk : out) {
    ScalarBlock part(blk.box, dim);
    for (int c = 1; c <= dim && ok; ++c) {
      ok = source.vector_component(field, c, part.active());
      for (std::size_t i = 0; i < blk.data.size(); ++i) blk.data[i] += part.data[i] * part.data[i];
    }
    for (float& v : blk.data) v = std::sqrt(v);
  }
  if (!halo.all(ok)) {
    if (error) *error = ok ? "another rank's field source cannot provide the field-line components"
                           : "the field source cannot provide the field-line components";
    return false;
  }
  halo.fill(out);
  return true;
}

}  // namespace helio
