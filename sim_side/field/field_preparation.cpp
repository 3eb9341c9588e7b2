#include "sim_side/field/field_preparation.hpp"

#include <algorithm>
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

// Over the active cells of `acc` (its ghosts come from the halo): acc = acc^2 + c^2 (the
// second component) or sqrt(acc + c^2) (the last), cell by cell, and c back to zero as it is
// read (the source writes only active cells, so c is then all zeros again: the next
// component starts on zeros, and a spare goes back as it came). Cloned for AVX2 and built
// without errno (CMakeLists.txt) so that sqrt vectorizes; the bits are the scalar loop's
// (no FMA in either clone, sqrt correctly rounded in both).
__attribute__((target_clones("avx2", "default"))) void combine_magnitude(ScalarBlock& acc, ScalarBlock& c, bool last) {
  const auto e = acc.extent();
  const std::int64_t g[3] = {acc.ghost(0), acc.ghost(1), acc.ghost(2)};
  for (std::int64_t k = g[2]; k < e[2] - g[2]; ++k)
    for (std::int64_t j = g[1]; j < e[1] - g[1]; ++j) {
      const std::size_t row = static_cast<std::size_t>(e[0] * (j + e[1] * k));
      float* __restrict a = acc.data.data() + row;
      float* __restrict b = c.data.data() + row;
      if (last)
        for (std::int64_t i = g[0]; i < e[0] - g[0]; ++i) {
          a[i] = std::sqrt(a[i] + b[i] * b[i]);
          b[i] = 0.0f;
        }
      else
        for (std::int64_t i = g[0]; i < e[0] - g[0]; ++i) {
          a[i] = a[i] * a[i] + b[i] * b[i];
          b[i] = 0.0f;
        }
    }
}

}  // namespace

bool prepare_scalar(const FieldRequest& request, FieldSource& source, const HaloExchange& halo, int dim,
                    std::vector<ScalarBlock>& out, std::string* error, std::vector<std::vector<float>>* spare,
                    HaloExchange::Received* ghosts_later) {
  const auto& boxes = halo.boxes();
  // Spares are all zeros (the caller's promise), as a new block is: a source may add into its
  // buffer (a moment summed over species) or leave cells it has no value for.
  const auto take = [&](const CellBox& box) {
    if (!spare || spare->empty()) return ScalarBlock(box, dim);
    std::vector<float> storage = std::move(spare->back());
    spare->pop_back();
    return ScalarBlock(box, dim, std::move(storage));
  };
  out.clear();
  for (int idx : halo.local_indices()) out.push_back(take(boxes[idx]));
  const bool magnitude = request.quantity == Quantity::Vmag || (request.is_vector() && request.magnitude);
  bool ok = true;
  for (ScalarBlock& blk : out) {
    if (!magnitude) {
      ok = ok && fetch(request, request.index[0], source, blk);
      continue;
    }
    // |v| over the active cells, the components summed as they come: c1 into the block,
    // c2 and c3 through one scratch block, the root taken with the last.
    ok = ok && fetch(request, 1, source, blk);
    if (!ok) continue;
    ScalarBlock part = take(blk.box);
    ok = fetch(request, 2, source, part);
    if (ok) combine_magnitude(blk, part, false);
    ok = ok && fetch(request, 3, source, part);
    if (ok) combine_magnitude(blk, part, true);
    if (!ok) std::fill(part.data.begin(), part.data.end(), 0.0f);  // a source that failed may have written
    if (spare) spare->push_back(std::move(part.data));
  }
  if (!halo.all(ok)) {
    if (error)
      *error = (ok ? "another rank's field source cannot provide " : "the field source cannot provide ") +
               to_string(request);
    return false;
  }
  if (!ghosts_later) {
    halo.fill(out);
    return true;
  }
  *ghosts_later = halo.exchange(out);
  return true;
}

}  // namespace helio
