#include "operator/elastic_operator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace soil {
namespace {

constexpr int geometry_arrays = 11;

// Whether every GLL point of the whole mesh takes one damping scale (the layers' memory
// weights). Decided on the whole mesh, not on a process's part: the kernel's two forms (one
// scale, or one per point) round differently, and a process whose part happens to lie in one
// layer must take the form one process takes (measured: the last digit of a paved site's
// receivers, 1 against 2 processes, by local time stepping).
bool one_damping_scale(const NodalMesh& m, const MaterialAt& material,
                       const std::vector<char>& elastic, const MaterialAt& elastic_material) {
  const auto& x = m.basis.points;
  const int n = static_cast<int>(x.size());
  std::optional<double> first;
  for (int e = 0; e < m.elements(); ++e)
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Eigen::Vector3d inside_cell =
              m.position(e, (1 - 1e-9) * Eigen::Vector3d(x[i], x[j], x[k]));
          const double scale = !elastic.empty() && elastic[e]
                                   ? elastic_material(inside_cell).damping_scale
                                   : material(inside_cell).damping_scale;
          if (!first) first = scale;
          if (scale != *first) return false;
        }
  return true;
}

}  // namespace

ElasticOperator::ElasticOperator(const NodalMesh& m, const MaterialAt& material,
                                 const std::vector<int>& owner, int rank,
                                 const PerfectlyMatchedLayer& layer)
    : ElasticOperator(m, material, owner, rank, layer, {}, nullptr) {}

ElasticOperator::ElasticOperator(const NodalMesh& m, const MaterialAt& material,
                                 const std::vector<int>& owner, int rank,
                                 const PerfectlyMatchedLayer& layer,
                                 const std::vector<char>& elastic,
                                 const MaterialAt& elastic_material) {
  n_ = m.order() + 1, q_ = m.nodes_per_element();
  if (!batch_kernel(n_)) throw std::invalid_argument("spectral elements: the order must be 1 to 8");
  derivative_.resize(n_ * n_);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) derivative_[i * n_ + j] = m.basis.derivative(i, j);
  // Part of the mesh: whole batches of the mesh's (so that every element keeps its lane on any
  // number of processes, and with it its rounding), the elements outside the part among
  // them evaluated with no stiffness and no mass.
  const std::vector<int> batch_owner = whole_batches(owner);
  take_elements(m, batch_owner, rank);
  active_.resize(elements_list_.size());
  for (std::size_t i = 0; i < active_.size(); ++i)
    active_[i] = owner.empty() || owner[elements_list_[i]] >= 0;
  const std::vector<double> point_mass = store_geometry(m, material, elastic, elastic_material);
  store_layer(m, layer);
  plan_ = SharePlan(m, batch_owner, rank, elements_list_, element_nodes_);
  // The mass, summed like the forces.
  double* shares = plan_.own_shares();
  for (int le = 0; le < elements_; ++le)
    for (int p = 0; p < q_; ++p)
      for (int c = 0; c < 3; ++c)
        shares[3 * (le * q_ + p) + c] = point_mass[std::size_t(le) * q_ + p];
  plan_.exchange();
  mass_ = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(m.nodes.size()));
  plan_.gather(mass_.data(), 1);
}

std::vector<int> ElasticOperator::whole_batches(const std::vector<int>& owner) {
  std::vector<int> batch_owner = owner;
  const int elements = static_cast<int>(owner.size());
  for (int first = 0; first < elements; first += kernel_lanes) {
    const int last = std::min(first + kernel_lanes, elements);
    const bool any =
        std::any_of(owner.begin() + first, owner.begin() + last, [](int o) { return o >= 0; });
    for (int e = first; e < last && any; ++e)
      batch_owner[e] = owner[e] >= 0 ? owner[e] : -2 - owner[e];
  }
  return batch_owner;
}

void ElasticOperator::take_elements(const NodalMesh& m, const std::vector<int>& owner, int rank) {
  for (int e = 0; e < m.elements(); ++e)
    if ((owner.empty() ? 0 : owner[e]) == rank) elements_list_.push_back(e);
  elements_ = static_cast<int>(elements_list_.size());
  const bool part_of_mesh = std::any_of(owner.begin(), owner.end(), [](int o) { return o < 0; });
  if (elements_ == 0 && !part_of_mesh)
    throw std::invalid_argument("spectral elements: a process without elements");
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

std::vector<double> ElasticOperator::store_geometry(const NodalMesh& m, const MaterialAt& material,
                                                    const std::vector<char>& elastic,
                                                    const MaterialAt& elastic_material) {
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
          // B(k, j) = w det J dxi_k / dx_j; none outside the part (no forces, no mass).
          const bool inside = active_[std::min(e, elements_ - 1)];
          const Eigen::Matrix3d B =
              inside ? Eigen::Matrix3d(wdet * J.inverse()) : Eigen::Matrix3d::Zero();
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) geometry(e, 3 * a + b, p) = B(a, b);
          // Just inside the cell: a point on a layer interface takes this cell's layer.
          const Eigen::Vector3d inside_cell = m.position(source, (1 - 1e-9) * r);
          const PointMaterial mat = !elastic.empty() && elastic[source]
                                        ? elastic_material(inside_cell)
                                        : material(inside_cell);
          geometry(e, 9, p) = inside ? mat.lambda / wdet : 0.0;
          geometry(e, 10, p) = inside ? mat.mu / wdet : 0.0;
          scale[(static_cast<std::size_t>(e / kernel_lanes) * q_ + p) * kernel_lanes +
                e % kernel_lanes] = mat.damping_scale;
          if (e < elements_)
            point_mass[std::size_t(e) * q_ + p] = inside ? mat.density * wdet : 0.0;
        }
  }
  if (scale.empty()) return point_mass;  // no element here (a part of the mesh)
  uniform_scale_ = scale.front();
  if (!one_damping_scale(m, material, elastic, elastic_material)) scale_ = std::move(scale);
  return point_mass;
}

void ElasticOperator::store_layer(const NodalMesh& m, const PerfectlyMatchedLayer& layer) {
  layer_slot_.assign(batches_, -1);
  if (!layer.active()) return;
  layer_axes_ = layer.axis_aligned();
  layer_shift_ = layer.frequency_shift;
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
            const bool plain = !layer.plain_elements.empty() && layer.plain_elements[source];
            point = plain ? PerfectlyMatchedLayer::Point{Eigen::Vector3d::Zero()} : layer.at(p);
            inside = inside || point.inside();
          }
    }
    if (!inside) continue;
    layer_slot_[b] = layer_batches();
    // A box's layer keeps its three axes' rates where a sphere's keeps its direction.
    for (int a = 0; a < 3; ++a)
      for (const auto& point : points)
        layer_points_.push_back(layer_axes_ ? point.axes[a] : point.direction[a]);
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
    if (layer_axes_) {  // d_x, d_y, d_z, their decays, one array unused
      s.profile.insert(s.profile.end(), n, n + 3 * block);
      for (std::size_t p = 0; p < 3 * block; ++p)
        s.profile.push_back(std::exp(-(n[p] + layer_shift_) * dt));
      s.profile.insert(s.profile.end(), block, 0.0);
      continue;
    }
    s.profile.insert(s.profile.end(), n, n + 3 * block);
    s.profile.insert(s.profile.end(), rates, rates + 2 * block);
    for (int r = 0; r < 2; ++r)
      for (std::size_t p = 0; p < block; ++p)
        s.profile.push_back(std::exp(-rates[r * block + p] * dt));
  }
  s.memory.assign(cases, std::vector<float>(layer_memory_arrays * block * layer_batches(), 0.0f));
  return s;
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
                      plan_.own_shares() + static_cast<std::size_t>(b) * 3 * block};
    if (const int slot = layer_slot_[b]; layer && slot >= 0) {
      batch.layer = &layer->profile[layer_arrays * block * slot];
      batch.memory = &layer->memory[column][layer_memory_arrays * block * slot];
      batch.dt = layer->dt;
      batch.layer_axes = layer_axes_;
      batch.layer_shift = layer_shift_;
    }
    kernel(batch);
  }
  plan_.exchange();
  plan_.gather(y, stride);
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
  if (plan_.shared())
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
