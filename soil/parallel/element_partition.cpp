#include "parallel/element_partition.h"

#include <metis.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace soil {

std::vector<int> partition_elements(const HexMesh& mesh, int parts, int batch_width) {
  const int elements = static_cast<int>(mesh.elements.size());
  std::vector<int> owner(mesh.elements.size(), 0);
  if (parts <= 1) return owner;
  // The unit is a batch of the kernel's lanes (consecutive elements, neighbours in the
  // O-grid): every element then sits in the same lane of the same batch as on one process,
  // so its arithmetic, contracted into fused multiply-adds lane by lane, is the same.
  const int batches = (elements + batch_width - 1) / batch_width;
  if (parts > batches) throw std::invalid_argument("partition: fewer than 8 elements per process");
  // Batches are neighbours when their elements share vertices (weighted by how many).
  std::vector<std::vector<int>> at_vertex(mesh.nodes.size());
  for (int e = 0; e < elements; ++e)
    for (int v : mesh.elements[e])
      if (at_vertex[v].empty() || at_vertex[v].back() != e / batch_width)
        at_vertex[v].push_back(e / batch_width);
  std::vector<std::map<int, int>> shared(batches);
  for (const auto& list : at_vertex)
    for (int a : list)
      for (int b : list)
        if (a != b) ++shared[a][b];
  std::vector<idx_t> start{0}, neighbours, weights, sizes;
  for (int b = 0; b < batches; ++b) {
    for (const auto& [other, count] : shared[b])
      neighbours.push_back(other), weights.push_back(count);
    start.push_back(static_cast<idx_t>(neighbours.size()));
    sizes.push_back(std::min(batch_width, elements - b * batch_width));
  }
  idx_t vertices = batches, constraints = 1, n_parts = parts, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  std::vector<idx_t> part(batches);
  if (METIS_PartGraphKway(&vertices, &constraints, start.data(), neighbours.data(), sizes.data(),
                          nullptr, weights.data(), &n_parts, nullptr, nullptr, options, &cut,
                          part.data()) != METIS_OK)
    throw std::runtime_error("partition: METIS failed");
  for (int e = 0; e < elements; ++e) owner[e] = static_cast<int>(part[e / batch_width]);
  return owner;
}

}  // namespace soil
