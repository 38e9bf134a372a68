#include "mesh/hex_mesh.h"

#include <algorithm>

namespace soil {

void move_cells_last(HexMesh& mesh, const std::function<bool(const Eigen::Vector3d&)>& beyond) {
  auto outer = [&](const std::array<int, 8>& cell) {
    return std::any_of(cell.begin(), cell.end(), [&](int v) { return beyond(mesh.nodes[v]); });
  };
  std::vector<int> order(mesh.elements.size());
  for (std::size_t e = 0; e < order.size(); ++e) order[e] = static_cast<int>(e);
  std::stable_partition(order.begin(), order.end(),
                        [&](int e) { return !outer(mesh.elements[e]); });
  std::vector<std::array<int, 8>> elements;
  std::vector<int> levels;
  for (int e : order) {
    elements.push_back(mesh.elements[e]);
    if (!mesh.levels.empty()) levels.push_back(mesh.levels[e]);
  }
  mesh.elements = std::move(elements), mesh.levels = std::move(levels);
}

}  // namespace soil
