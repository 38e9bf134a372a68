#pragma once
// How the elements' force shares become nodal sums. Each element writes its forces into a
// buffer of its own, and every node sums its elements' shares in the order of the elements'
// global numbers, so results are bit-identical for any number of threads and of processes.
// Shared among processes (parallel/element_partition.h), each holds its own elements and
// computes the nodes they touch; shares on nodes that other processes touch too are exchanged
// (the other processes' elements' shares in, its own out), so every process has the whole sum
// there. A hanging node's shares go to its masters, weighted (mesh/hanging_nodes.h).
#include <vector>

#include "mesh/nodal_mesh.h"
#include "parallel/parallel.h"

namespace soil {

class SharePlan {
 public:
  SharePlan() = default;
  // `elements`: this process's (ascending, by `owner` and `rank`), `element_nodes` their
  // nodes, nodes_per_element each. An owner of -2 - r: the element is not in the operator, but
  // process r keeps its nodes (the operator's sums there, from the others' shares).
  SharePlan(const NodalMesh& mesh, const std::vector<int>& owner, int rank,
            const std::vector<int>& elements, const std::vector<int>& element_nodes);

  // This process's elements' shares, 3 values per (element, point): the kernel writes here.
  double* own_shares() const { return shares_.data(); }
  void exchange() const;  // the neighbours' shares in, this process's out
  // Sums every node's shares into y (3 per node, `stride` apart): this process's nodes only.
  void gather(double* y, long stride) const;
  const std::vector<int>& nodes() const { return nodes_; }  // this process's, ascending
  bool shared() const { return !neighbours_.empty(); }      // with other processes

 private:
  std::vector<int> nodes_;  // touched by this process's elements
  // Node by node (of nodes_), where its elements' shares lie in shares_ (3 values each), in
  // the order of the elements' global numbers.
  std::vector<int> gather_start_, gather_points_;
  std::vector<double> gather_weights_;  // per entry of gather_points_ (with hanging nodes)
  // Shares: this process's elements' ((element, point) x 3), then those received.
  mutable std::vector<double> shares_;
  struct Neighbour {
    int rank;
    std::vector<int> send;  // offsets of this process's shares it needs
    int receive_at;         // where its shares go in shares_
  };
  std::vector<Neighbour> neighbours_;
  mutable std::vector<Exchange> buffers_;
};

}  // namespace soil
