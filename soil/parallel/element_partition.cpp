#include "parallel/element_partition.h"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace soil {

namespace {

// Each batch's vertex in the graph: its own, or the one vertex of the batches held together
// (`group`, at the first of them: vertices stay in the batches' order; -1 for none).
std::vector<int> batch_vertices(const std::vector<char>& together, int elements, int batch_width,
                                int& vertices, int& group) {
  const int batches = (elements + batch_width - 1) / batch_width;
  std::vector<char> joined(batches, 0);
  for (int e = 0; e < static_cast<int>(together.size()); ++e)
    if (together[e]) joined[e / batch_width] = 1;
  std::vector<int> vertex(batches);
  group = -1;
  vertices = 0;
  for (int b = 0; b < batches; ++b)
    if (!joined[b])
      vertex[b] = vertices++;
    else
      vertex[b] = group >= 0 ? group : (group = vertices++);
  return vertex;
}

}  // namespace

std::vector<int> partition_elements(const HexMesh& mesh, int parts, int batch_width,
                                    const std::vector<char>& together, double together_weight,
                                    double plain_weight) {
  const int elements = static_cast<int>(mesh.elements.size());
  std::vector<int> owner(mesh.elements.size(), 0);
  if (parts <= 1) return owner;
  // The unit is a batch of the kernel's lanes (consecutive elements, neighbours in the
  // O-grid): every element then sits in the same lane of the same batch as on one process,
  // so its arithmetic, contracted into fused multiply-adds lane by lane, is the same.
  const int batches = (elements + batch_width - 1) / batch_width;
  if (parts > batches) throw std::invalid_argument("partition: fewer than 8 elements per process");
  int count = 0, group = -1;
  const std::vector<int> vertex = batch_vertices(together, elements, batch_width, count, group);
  // Vertices are neighbours when their elements share vertices of the mesh (weighted by how
  // many).
  std::vector<std::vector<int>> at_vertex(mesh.nodes.size());
  for (int e = 0; e < elements; ++e)
    for (int v : mesh.elements[e])
      if (at_vertex[v].empty() || at_vertex[v].back() != vertex[e / batch_width])
        at_vertex[v].push_back(vertex[e / batch_width]);
  std::vector<std::map<int, int>> shared(count);
  std::vector<idx_t> sizes(count, 0);
  for (const auto& list : at_vertex)
    for (int a : list)
      for (int b : list)
        if (a != b) ++shared[a][b];
  for (int b = 0; b < batches; ++b)
    sizes[vertex[b]] += std::min(batch_width, elements - b * batch_width);
  std::vector<idx_t> start{0}, neighbours, weights, vertex_weights;
  for (int v = 0; v < count; ++v) {
    for (const auto& [other, n] : shared[v]) neighbours.push_back(other), weights.push_back(n);
    start.push_back(static_cast<idx_t>(neighbours.size()));
    vertex_weights.push_back(sizes[v]);
  }
  // The group's process takes at least its share of the weight: alone, if it is heavier.
  std::vector<real_t> shares;
  bool alone = false;
  if (group >= 0) {
    vertex_weights[group] += static_cast<idx_t>(std::lround(std::max(0.0, together_weight)));
    double total = 0;
    for (idx_t w : vertex_weights) total += static_cast<double>(w);
    const double first = std::max(1.0 / parts, vertex_weights[group] / total);
    shares.assign(parts, static_cast<real_t>((1 - first) / (parts - 1)));
    shares[0] = static_cast<real_t>(first);
    alone = parts == 2 && first > 0.5;  // (METIS then left the other part empty)
  }
  // Too few vertices to share (nearly every batch in the group): the plain partition.
  if (count < parts) return partition_elements(mesh, parts, batch_width);
  std::vector<idx_t> part(count, 1);
  if (alone) {
    part[group] = 0;
  } else {
    idx_t vertices = count, constraints = 1, n_parts = parts, cut = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;
    if (METIS_PartGraphKway(&vertices, &constraints, start.data(), neighbours.data(),
                            vertex_weights.data(), nullptr, weights.data(), &n_parts,
                            shares.empty() ? nullptr : shares.data(), nullptr, options, &cut,
                            part.data()) != METIS_OK)
      throw std::runtime_error("partition: METIS failed");
  }
  std::vector<int> held(parts, 0);
  for (int e = 0; e < elements; ++e)
    ++held[owner[e] = static_cast<int>(part[vertex[e / batch_width]])];
  if (group < 0) return owner;
  // The plain partition instead, every process solving the system, if it is not 10 % slower (the
  // group nearly all the mesh) or a process was left without elements (METIS, a group too
  // heavy for its share).
  std::vector<double> load(parts, 0.0);
  for (int v = 0; v < count; ++v) load[part[v]] += static_cast<double>(vertex_weights[v]);
  // (The margin: the estimate's own spread, measured on the house's slab and the barrier.)
  const double plain =
      double(elements) / parts + std::max(0.0, plain_weight < 0 ? together_weight : plain_weight);
  if (std::count(held.begin(), held.end(), 0) > 0 ||
      *std::max_element(load.begin(), load.end()) >= 0.9 * plain)
    return partition_elements(mesh, parts, batch_width);
  return owner;
}

}  // namespace soil
