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

}  // namespace helio
