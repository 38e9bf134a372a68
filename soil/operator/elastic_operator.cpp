#include "operator/elastic_operator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace soil {
namespace {

constexpr int geometry_arrays = 11;

}  // namespace

ElasticOperator::ElasticOperator(const NodalMesh& m, const MaterialAt& material,
                                 const std::vector<int>& owner, int rank,
                                 const PerfectlyMatchedLayer& layer) {
  n_ = m.order() + 1, q_ = m.nodes_per_element();
  if (!batch_kernel(n_)) throw std::invalid_argument("spectral elements: the order must be 1 to 8");
  derivative_.resize(n_ * n_);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) derivative_[i * n_ + j] = m.basis.derivative(i, j);
  take_elements(m, owner, rank);
  const std::vector<double> point_mass = store_geometry(m, material);
  store_layer(m, layer);
  plan_shares(m, owner, rank);
  // The mass, summed like the forces.
  for (int le = 0; le < elements_; ++le)
    for (int p = 0; p < q_; ++p)
      for (int c = 0; c < 3; ++c)
        shares_[3 * (le * q_ + p) + c] = point_mass[std::size_t(le) * q_ + p];
  exchange_shares();
  mass_ = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(m.nodes.size()));
  gather(mass_.data(), 1);
}

void ElasticOperator::take_elements(const NodalMesh& m, const std::vector<int>& owner, int rank) {
  for (int e = 0; e < m.elements(); ++e)
    if ((owner.empty() ? 0 : owner[e]) == rank) elements_list_.push_back(e);
  elements_ = static_cast<int>(elements_list_.size());
  if (elements_ == 0) throw std::invalid_argument("spectral elements: a process without elements");
  for (int e : elements_list_)
    element_nodes_.insert(element_nodes_.end(), m.element_nodes.begin() + std::size_t(e) * q_,
                          m.element_nodes.begin() + std::size_t(e + 1) * q_);
  batches_ = (elements_ + kernel_lanes - 1) / kernel_lanes;
  // The last batch's spare lanes repeat its last element (computed, never written).
  batch_nodes_.resize(static_cast<std::size_t>(batches_) * kernel_lanes * q_);
  for (int b = 0; b < batches_; ++b)
    for (int l = 0; l < kernel_lanes; ++l) {
      const int e = std::min(b * kernel_lanes + l, elements_ - 1);
      std::copy_n(&element_nodes_[static_cast<std::size_t>(e) * q_], q_,
                  &batch_nodes_[(static_cast<std::size_t>(b) * kernel_lanes + l) * q_]);
    }
}

std::vector<double> ElasticOperator::store_geometry(const NodalMesh& m,
                                                    const MaterialAt& material) {
  geometry_.assign(static_cast<std::size_t>(batches_) * kernel_lanes * geometry_arrays * q_, 0.0);
  std::vector<double> scale(static_cast<std::size_t>(batches_) * kernel_lanes * q_, 1.0);
  std::vector<double> point_mass(static_cast<std::size_t>(elements_) * q_);
  const auto& x = m.basis.points;
  const auto& w = m.basis.weights;
  for (int e = 0; e < batches_ * kernel_lanes; ++e) {
    const int source = elements_list_[std::min(e, elements_ - 1)];
    for (int k = 0; k < n_; ++k)
      for (int j = 0; j < n_; ++j)
        for (int i = 0; i < n_; ++i) {
          const int p = i + n_ * (j + n_ * k);
          const Eigen::Vector3d r(x[i], x[j], x[k]);
          const Eigen::Matrix3d J = m.jacobian(source, r);
          const double det = J.determinant();
          if (!(det > 0))
            throw std::invalid_argument("spectral elements: an inverted or degenerate cell");
          const double wdet = w[i] * w[j] * w[k] * det;
          const Eigen::Matrix3d B = wdet * J.inverse();  // B(k, j) = w det J dxi_k / dx_j
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) geometry(e, 3 * a + b, p) = B(a, b);
          // Just inside the cell: a point on a layer interface takes this cell's layer.
          const PointMaterial mat = material(m.position(source, (1 - 1e-9) * r));
          geometry(e, 9, p) = mat.lambda / wdet;
          geometry(e, 10, p) = mat.mu / wdet;
          scale[(static_cast<std::size_t>(e / kernel_lanes) * q_ + p) * kernel_lanes +
                e % kernel_lanes] = mat.damping_scale;
          if (e < elements_) point_mass[std::size_t(e) * q_ + p] = mat.density * wdet;
        }
  }
  uniform_scale_ = scale.front();
  if (std::any_of(scale.begin(), scale.end(), [&](double s) { return s != uniform_scale_; }))
    scale_ = std::move(scale);
  return point_mass;
}

void ElasticOperator::store_layer(const NodalMesh& m, const PerfectlyMatchedLayer& layer) {
  layer_slot_.assign(batches_, -1);
  if (!layer.active()) return;
  const auto& x = m.basis.points;
  const std::size_t block = static_cast<std::size_t>(q_) * kernel_lanes;
  for (int b = 0; b < batches_; ++b) {
    std::vector<PerfectlyMatchedLayer::Point> points(block);
    bool inside = false;
    for (int l = 0; l < kernel_lanes; ++l) {
      const int source = elements_list_[std::min(b * kernel_lanes + l, elements_ - 1)];
      for (int k = 0; k < n_; ++k)
        for (int j = 0; j < n_; ++j)
          for (int i = 0; i < n_; ++i) {
            const Eigen::Vector3d p = m.position(source, Eigen::Vector3d(x[i], x[j], x[k]));
            auto& point = points[std::size_t(i + n_ * (j + n_ * k)) * kernel_lanes + l];
            point = layer.at(p);
            inside = inside || point.d > 0;
          }
    }
    if (!inside) continue;
    layer_slot_[b] = layer_batches();
    for (int a = 0; a < 3; ++a)
      for (const auto& point : points) layer_points_.push_back(point.direction[a]);
    for (const auto& point : points) layer_rates_.push_back(point.d);
    for (const auto& point : points) layer_rates_.push_back(point.a);
  }
}

LayerState ElasticOperator::start_layer(double dt, int cases) const {
  LayerState s;
  s.dt = dt;
  const std::size_t block = static_cast<std::size_t>(q_) * kernel_lanes;
  for (int slot = 0; slot < layer_batches(); ++slot) {
    const double* n = &layer_points_[3 * block * slot];
    const double* rates = &layer_rates_[2 * block * slot];
    s.profile.insert(s.profile.end(), n, n + 3 * block);
    s.profile.insert(s.profile.end(), rates, rates + 2 * block);
    for (int r = 0; r < 2; ++r)
      for (std::size_t p = 0; p < block; ++p)
        s.profile.push_back(std::exp(-rates[r * block + p] * dt));
  }
  s.memory.assign(cases, std::vector<float>(layer_memory_arrays * block * layer_batches(), 0.0f));
  return s;
}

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

void ElasticOperator::plan_shares(const NodalMesh& m, const std::vector<int>& owner, int rank) {
  const int all = m.elements(), node_count = static_cast<int>(m.nodes.size());
  auto owner_of = [&](int e) { return owner.empty() ? 0 : owner[e]; };
  auto node_of = [&](int e, int p) { return m.element_nodes[std::size_t(e) * q_ + p]; };
  const ShareTargets targets(m);
  // Which processes' shares reach each node; this one's nodes (those, and the hanging nodes
  // its elements read).
  std::vector<std::vector<int>> touching(node_count);
  std::vector<char> reads(node_count, 0);
  for (int e = 0; e < all; ++e)
    for (int p = 0; p < q_; ++p) {
      if (owner_of(e) == rank) reads[node_of(e, p)] = 1;
      targets.visit(node_of(e, p), [&](int t, double) {
        auto& who = touching[t];
        if (std::find(who.begin(), who.end(), owner_of(e)) == who.end()) who.push_back(owner_of(e));
      });
    }
  std::vector<int> local(node_count, -1);
  for (int i = 0; i < node_count; ++i)
    if (reads[i] || std::find(touching[i].begin(), touching[i].end(), rank) != touching[i].end())
      local[i] = static_cast<int>(nodes_.size()), nodes_.push_back(i);
  // What goes out: this process's shares that reach nodes a neighbour's shares reach too, its
  // elements ascending and their points ascending.
  std::map<int, Neighbour> neighbours;
  for (int le = 0; le < elements_; ++le)
    for (int p = 0; p < q_; ++p) {
      std::vector<int> to;
      targets.visit(element_nodes_[std::size_t(le) * q_ + p], [&](int t, double) {
        for (int other : touching[t])
          if (other != rank && std::find(to.begin(), to.end(), other) == to.end())
            to.push_back(other);
      });
      for (int other : to)
        neighbours.emplace(other, Neighbour{other, {}, 0})
            .first->second.send.push_back(3 * (le * q_ + p));
    }
  // What comes in: a block per neighbour after this process's own shares, in the order it
  // sends them.
  auto reaches_here = [&](int e, int p) {
    bool here = false;
    targets.visit(node_of(e, p), [&](int t, double) { here = here || local[t] >= 0; });
    return here;
  };
  int received = 3 * elements_ * q_;
  std::map<int, int> receive_count, cursor;
  for (int e = 0; e < all; ++e)
    if (owner_of(e) != rank)
      for (int p = 0; p < q_; ++p)
        if (reaches_here(e, p)) ++receive_count[owner_of(e)];
  for (auto& [r, n] : neighbours) {
    n.receive_at = cursor[r] = received;
    received += 3 * receive_count[r];
    neighbours_.push_back(n);
    buffers_.push_back(
        {r, std::vector<double>(3 * n.send.size()), std::vector<double>(3 * receive_count[r])});
  }
  // Every node's shares, summed in the elements' order.
  std::vector<std::vector<Share>> shares(nodes_.size());
  for (int le = 0; le < elements_; ++le)
    for (int p = 0; p < q_; ++p)
      targets.visit(element_nodes_[std::size_t(le) * q_ + p], [&](int t, double w) {
        shares[local[t]].push_back({elements_list_[le], 3 * (le * q_ + p), w});
      });
  for (int e = 0; e < all; ++e)
    if (owner_of(e) != rank)
      for (int p = 0; p < q_; ++p)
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

void ElasticOperator::exchange_shares() const {
  if (neighbours_.empty()) return;
  for (std::size_t i = 0; i < neighbours_.size(); ++i) {
    const auto& send = neighbours_[i].send;
    double* out = buffers_[i].send.data();
    for (std::size_t s = 0; s < send.size(); ++s)
      for (int c = 0; c < 3; ++c) out[3 * s + c] = shares_[send[s] + c];
  }
  exchange(buffers_);
  for (std::size_t i = 0; i < neighbours_.size(); ++i)
    std::copy(buffers_[i].receive.begin(), buffers_[i].receive.end(),
              shares_.begin() + neighbours_[i].receive_at);
}

void ElasticOperator::gather(double* y, long stride) const {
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

void ElasticOperator::run_kernel(const double* x, const double* z, double* y, long stride,
                                 LayerState* layer, int column) const {
  const BatchKernel kernel = batch_kernel(n_);
  const double* scale = scale_.empty() ? nullptr : scale_.data();
  const std::size_t batch_geometry = static_cast<std::size_t>(kernel_lanes) * geometry_arrays * q_;
  const std::size_t block = static_cast<std::size_t>(kernel_lanes) * q_;
  // Round robin: the absorbing layer's batches, heavier, come last (move_outer_cells_last).
#pragma omp parallel for schedule(static, 1)
  for (int b = 0; b < batches_; ++b) {
    KernelBatch batch{derivative_.data(),
                      &geometry_[b * batch_geometry],
                      scale ? scale + static_cast<std::size_t>(b) * block : nullptr,
                      uniform_scale_,
                      &batch_nodes_[static_cast<std::size_t>(b) * block],
                      std::min(kernel_lanes, elements_ - b * kernel_lanes),
                      x,
                      z,
                      stride,
                      &shares_[static_cast<std::size_t>(b) * 3 * block]};
    if (const int slot = layer_slot_[b]; layer && slot >= 0) {
      batch.layer = &layer->profile[layer_arrays * block * slot];
      batch.memory = &layer->memory[column][layer_memory_arrays * block * slot];
      batch.dt = layer->dt;
    }
    kernel(batch);
  }
  exchange_shares();
  gather(y, stride);
}

void ElasticOperator::apply(const double* x, const double* z, double* y, long stride) const {
  run_kernel(x, z, y, stride, nullptr, 0);
}

void ElasticOperator::apply(const double* x, const double* z, double* y, long stride,
                            LayerState& layer, int column) const {
  run_kernel(x, z, y, stride, &layer, column);
}

void ElasticOperator::apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.resize(x.size());
  apply(x.data(), nullptr, y.data(), 1);
}

Eigen::VectorXd ElasticOperator::diagonal() const {
  if (!neighbours_.empty())
    throw std::logic_error("spectral elements: the diagonal is for one process's whole mesh");
  // K(a c, a c) = sum over the GLL points on the three lines through node a of
  // (lambda + mu) g_c^2 + mu |g|^2 w det J, g = grad N_a there.
  Eigen::VectorXd d = Eigen::VectorXd::Zero(mass_.size());
  const int n = n_;
  for (int e = 0; e < elements_; ++e) {
    auto geo = [&](int a, int p) { return geometry(e, a, p); };
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          Eigen::Vector3d sum = Eigen::Vector3d::Zero();
          auto add = [&](int p, const Eigen::Vector3d& reference) {
            Eigen::Vector3d g;  // w det J grad N_a
            for (int c = 0; c < 3; ++c)
              g[c] = reference[0] * geo(c, p) + reference[1] * geo(3 + c, p) +
                     reference[2] * geo(6 + c, p);
            sum += (geo(9, p) + geo(10, p)) * g.cwiseAbs2() +
                   Eigen::Vector3d::Constant(geo(10, p) * g.squaredNorm());
          };
          const double* D = derivative_.data();
          for (int m = 0; m < n; ++m) {
            if (m != i) add(m + n * (j + n * k), {D[m * n + i], 0, 0});
            if (m != j) add(i + n * (m + n * k), {0, D[m * n + j], 0});
            if (m != k) add(i + n * (j + n * m), {0, 0, D[m * n + k]});
          }
          add(i + n * (j + n * k), {D[i * n + i], D[j * n + j], D[k * n + k]});
          d.segment<3>(3 * element_nodes_[std::size_t(e) * q_ + i + n * (j + n * k)]) += sum;
        }
  }
  return d;
}

double ElasticOperator::operations_per_apply() const {
  // Two sum-factorised passes of 3 components x 3 directions x n^4, and ~60 per point.
  return elements_ * (2.0 * 9 * n_ * q_ + 60.0 * q_);
}

}  // namespace soil
