#include "sim_side/field/decomposition.hpp"

namespace helio {

std::vector<CellBox> split_at(const CellBox& global, const std::array<std::vector<std::int64_t>, 3>& cuts) {
  std::array<std::vector<std::int64_t>, 3> edges;
  for (int a = 0; a < 3; ++a) {
    edges[a].push_back(global.lo[a]);
    for (auto c : cuts[a]) edges[a].push_back(c);
    edges[a].push_back(global.lo[a] + global.n[a]);
  }
  std::vector<CellBox> boxes;
  for (std::size_t k = 0; k + 1 < edges[2].size(); ++k)
    for (std::size_t j = 0; j + 1 < edges[1].size(); ++j)
      for (std::size_t i = 0; i + 1 < edges[0].size(); ++i) {
        CellBox b;
        b.lo = {edges[0][i], edges[1][j], edges[2][k]};
        b.n = {edges[0][i + 1] - edges[0][i], edges[1][j + 1] - edges[1][j], edges[2][k + 1] - edges[2][k]};
        boxes.push_back(b);
      }
  return boxes;
}

std::vector<CellBox> split_even(const CellBox& global, const std::array<int, 3>& parts) {
  std::array<std::vector<std::int64_t>, 3> cuts;
  for (int a = 0; a < 3; ++a)
    for (int p = 1; p < parts[a]; ++p) cuts[a].push_back(global.lo[a] + global.n[a] * p / parts[a]);
  return split_at(global, cuts);
}

std::string decomposition_error(const std::vector<CellBox>& boxes, const CellBox& global) {
  std::int64_t cells = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const CellBox& x = boxes[b];
    for (int a = 0; a < 3; ++a) {
      const auto u = static_cast<std::size_t>(a);
      if (x.n[u] < 1 || x.lo[u] < global.lo[u] || x.lo[u] + x.n[u] > global.lo[u] + global.n[u])
        return "block " + std::to_string(b) + " axis " + std::to_string(a + 1) + ": cells " + std::to_string(x.lo[u]) +
               ".." + std::to_string(x.lo[u] + x.n[u] - 1) + " are not inside the grid's " +
               std::to_string(global.lo[u]) + ".." + std::to_string(global.lo[u] + global.n[u] - 1);
    }
    cells += x.cells();
  }
  if (cells != global.cells())
    return "the " + std::to_string(boxes.size()) + " blocks hold " + std::to_string(cells) + " cells, the grid " +
           std::to_string(global.cells()) + " (blocks overlap or leave a gap)";
  return "";
}

}  // namespace helio
