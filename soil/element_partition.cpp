#include "element_partition.h"

#include <metis.h>

#include <stdexcept>

namespace soil {

std::vector<int> partition_elements(const HemisphereMesh& mesh, int parts) {
  idx_t elements = static_cast<idx_t>(mesh.elements.size());
  std::vector<int> owner(mesh.elements.size(), 0);
  if (parts <= 1) return owner;
  if (parts > elements) throw std::invalid_argument("partition: more processes than elements");
  std::vector<idx_t> start(elements + 1), nodes;
  for (idx_t e = 0; e < elements; ++e) {
    start[e] = static_cast<idx_t>(nodes.size());
    for (int v : mesh.elements[e]) nodes.push_back(v);
  }
  start[elements] = static_cast<idx_t>(nodes.size());
  idx_t node_count = static_cast<idx_t>(mesh.nodes.size()), common = 4, n_parts = parts, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  std::vector<idx_t> element_part(elements), node_part(node_count);
  if (METIS_PartMeshDual(&elements, &node_count, start.data(), nodes.data(), nullptr, nullptr,
                         &common, &n_parts, nullptr, options, &cut, element_part.data(),
                         node_part.data()) != METIS_OK)
    throw std::runtime_error("partition: METIS failed");
  for (idx_t e = 0; e < elements; ++e) owner[e] = static_cast<int>(element_part[e]);
  return owner;
}

}  // namespace soil
