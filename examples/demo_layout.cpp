#include "examples/demo_layout.hpp"

#include <mpi.h>

#include "sim_side/field/decomposition.hpp"

namespace helio::demo {
namespace {

std::string list_text(const std::array<int, 3>& parts, int dim) {
  std::string s = "[";
  for (int a = 0; a < dim; ++a) s += (a ? ", " : "") + std::to_string(parts[a]);
  return s + "]";
}

}  // namespace

Layout choose_layout(const GridConfig& grid, const DemoOptions& options, int ranks) {
  Layout out;
  const int dim = grid.dim();
  const auto fail = [&](int line, const std::string& why) {
    out.error = Diagnostic{Severity::error, "demo.decomposition", line, why};
    return out;
  };
  if (dim < 1 || dim > 3) return fail(0, "the grid has no axes to split");
  if (!options.decomposition.empty()) {
    if (static_cast<int>(options.decomposition.size()) != dim)
      return fail(options.decomposition_line, "has " + std::to_string(options.decomposition.size()) +
                                                  " entries for a " + std::to_string(dim) + "D grid");
    std::int64_t product = 1;
    for (int a = 0; a < dim; ++a) {
      out.parts[a] = static_cast<int>(options.decomposition[static_cast<std::size_t>(a)]);
      product *= options.decomposition[static_cast<std::size_t>(a)];
    }
    if (product != ranks)
      return fail(options.decomposition_line, list_text(out.parts, dim) + " makes " + std::to_string(product) +
                                                  " blocks but the run has " + std::to_string(ranks) +
                                                  " ranks; their product must equal the number of ranks");
  } else {
    int dims[3] = {0, 0, 0};
    MPI_Dims_create(ranks, dim, dims);
    for (int a = 0; a < dim; ++a) out.parts[a] = dims[a];
  }
  for (int a = 0; a < dim; ++a)
    if (out.parts[a] > grid.resolution[static_cast<std::size_t>(a)])
      return fail(options.decomposition_line,
                  list_text(out.parts, dim) + " puts " + std::to_string(out.parts[a]) + " ranks along axis " +
                      std::to_string(a + 1) + ", which has only " + std::to_string(grid.resolution[static_cast<std::size_t>(a)]) +
                      " cells" + (options.decomposition.empty() ? " (set [demo] decomposition)" : ""));
  CellBox global;
  for (int a = 0; a < dim; ++a) global.n[a] = grid.resolution[static_cast<std::size_t>(a)];
  out.boxes = split_even(global, out.parts);
  return out;
}

}  // namespace helio::demo
