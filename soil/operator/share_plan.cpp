#include "operator/share_plan.h"

#include <algorithm>
#include <map>

namespace soil {
namespace {

// Where an element point's share of the forces goes: its node, or a hanging node's masters
// with their weights.
class ShareTargets {
 public:
  explicit ShareTargets(const NodalMesh& m) : m_(m), hanging_of_(m.nodes.size(), -1) {
    for (std::size_t h = 0; h < m.hanging.size(); ++h) hanging_of_[m.hanging[h].node] = int(h);
  }
  template <class Visit>
  void visit(int node, Visit visit) const {
    if (const int h = hanging_of_[node]; h < 0)
      visit(node, 1.0);
    else
      for (std::size_t i = 0; i < m_.hanging[h].masters.size(); ++i)
        visit(m_.hanging[h].masters[i], m_.hanging[h].weights[i]);
  }

 private:
  const NodalMesh& m_;
  std::vector<int> hanging_of_;
};

// A node's share of one element point: (global element, offset in shares_, weight).
struct Share {
  int element, offset;
  double weight;
  bool operator<(const Share& o) const {
    return element != o.element ? element < o.element : offset < o.offset;
  }
};

// Node by node, its shares in the elements' order (the same on every process): where each
// lies in the shares buffer and, with hanging nodes, its weight.
struct GatherOrder {
  std::vector<int> start{0}, points;
  std::vector<double> weights;
};
GatherOrder order_gather(std::vector<std::vector<Share>>& shares, bool weighted) {
  GatherOrder order;
  for (auto& node : shares) {
    std::sort(node.begin(), node.end());
    for (const Share& share : node) {
      order.points.push_back(share.offset);
      if (weighted) order.weights.push_back(share.weight);
    }
    order.start.push_back(static_cast<int>(order.points.size()));
  }
  return order;
}

}  // namespace

SharePlan::SharePlan(const NodalMesh& m, const std::vector<int>& owner, int rank,
                     const std::vector<int>& elements, const std::vector<int>& element_nodes) {
  const int all = m.elements(), node_count = static_cast<int>(m.nodes.size());
  const int q = m.nodes_per_element(), own = static_cast<int>(elements.size());
  auto owner_of = [&](int e) { return owner.empty() ? 0 : owner[e]; };
  auto node_of = [&](int e, int p) { return m.element_nodes[std::size_t(e) * q + p]; };
  const ShareTargets targets(m);
  // Which processes' shares reach each node; this one's nodes (those, and the hanging nodes
  // its elements read).
  std::vector<std::vector<int>> touching(node_count);
  std::vector<char> reads(node_count, 0);
  // An element outside the operator (owner -2 - r: process r's) adds no shares, but its
  // process still keeps the nodes it touches, with the operator's sums there.
  auto process_of = [&](int e) { return owner_of(e) >= 0 ? owner_of(e) : -2 - owner_of(e); };
  for (int e = 0; e < all; ++e)
    for (int p = 0; p < q; ++p) {
      if (process_of(e) == rank) reads[node_of(e, p)] = 1;
      targets.visit(node_of(e, p), [&](int t, double) {
        auto& who = touching[t];
        if (std::find(who.begin(), who.end(), process_of(e)) == who.end())
          who.push_back(process_of(e));
      });
    }
  std::vector<int> local(node_count, -1);
  for (int i = 0; i < node_count; ++i)
    if (reads[i] || std::find(touching[i].begin(), touching[i].end(), rank) != touching[i].end())
      local[i] = static_cast<int>(nodes_.size()), nodes_.push_back(i);
  // What goes out: this process's shares that reach nodes a neighbour's shares reach too, its
  // elements ascending and their points ascending.
  std::map<int, Neighbour> neighbours;
  for (int le = 0; le < own; ++le)
    for (int p = 0; p < q; ++p) {
      std::vector<int> to;
      targets.visit(element_nodes[std::size_t(le) * q + p], [&](int t, double) {
        for (int other : touching[t])
          if (other != rank && std::find(to.begin(), to.end(), other) == to.end())
            to.push_back(other);
      });
      for (int other : to)
        neighbours.emplace(other, Neighbour{other, {}, 0})
            .first->second.send.push_back(3 * (le * q + p));
    }
  // What comes in: a block per neighbour after this process's own shares, in the order it
  // sends them.
  auto reaches_here = [&](int e, int p) {
    bool here = false;
    targets.visit(node_of(e, p), [&](int t, double) { here = here || local[t] >= 0; });
    return here;
  };
  int received = 3 * own * q;
  std::map<int, int> receive_count, cursor;
  for (int e = 0; e < all; ++e)
    if (owner_of(e) != rank && owner_of(e) >= 0)
      for (int p = 0; p < q; ++p)
        if (reaches_here(e, p)) ++receive_count[owner_of(e)];
  // A process may hear from one it sends nothing to (its nodes there touched only by elements
  // outside the operator): an empty message each way keeps the exchange paired.
  for (const auto& [r, count] : receive_count)
    if (count > 0) neighbours.emplace(r, Neighbour{r, {}, 0});
  for (auto& [r, n] : neighbours) {
    n.receive_at = cursor[r] = received;
    received += 3 * receive_count[r];
    neighbours_.push_back(n);
    buffers_.push_back(
        {r, std::vector<double>(3 * n.send.size()), std::vector<double>(3 * receive_count[r])});
  }
  // Every node's shares, summed in the elements' order.
  std::vector<std::vector<Share>> shares(nodes_.size());
  for (int le = 0; le < own; ++le)
    for (int p = 0; p < q; ++p)
      targets.visit(element_nodes[std::size_t(le) * q + p], [&](int t, double w) {
        shares[local[t]].push_back({elements[le], 3 * (le * q + p), w});
      });
  for (int e = 0; e < all; ++e)
    if (owner_of(e) != rank && owner_of(e) >= 0)
      for (int p = 0; p < q; ++p)
        if (reaches_here(e, p)) {
          targets.visit(node_of(e, p), [&](int t, double w) {
            if (local[t] >= 0) shares[local[t]].push_back({e, cursor[owner_of(e)], w});
          });
          cursor[owner_of(e)] += 3;
        }
  GatherOrder order = order_gather(shares, !m.hanging.empty());
  gather_start_ = std::move(order.start), gather_points_ = std::move(order.points);
  gather_weights_ = std::move(order.weights);
  shares_.assign(received, 0.0);
}

void SharePlan::exchange() const {
  if (neighbours_.empty()) return;
  for (std::size_t i = 0; i < neighbours_.size(); ++i) {
    const auto& send = neighbours_[i].send;
    double* out = buffers_[i].send.data();
    for (std::size_t s = 0; s < send.size(); ++s)
      for (int c = 0; c < 3; ++c) out[3 * s + c] = shares_[send[s] + c];
  }
  soil::exchange(buffers_);
  for (std::size_t i = 0; i < neighbours_.size(); ++i)
    std::copy(buffers_[i].receive.begin(), buffers_[i].receive.end(),
              shares_.begin() + neighbours_[i].receive_at);
}

void SharePlan::gather(double* y, long stride) const {
  const int count = static_cast<int>(nodes_.size());
  const double* weight = gather_weights_.empty() ? nullptr : gather_weights_.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < count; ++i) {
    double sum[3] = {0, 0, 0};
    for (int s = gather_start_[i]; s < gather_start_[i + 1]; ++s) {
      const double* share = &shares_[gather_points_[s]];
      const double w = weight ? weight[s] : 1.0;  // a hanging node's share: its master's part
      sum[0] += w * share[0], sum[1] += w * share[1], sum[2] += w * share[2];
    }
    for (int c = 0; c < 3; ++c) y[stride * (3L * nodes_[i] + c)] = sum[c];
  }
}

}  // namespace soil
