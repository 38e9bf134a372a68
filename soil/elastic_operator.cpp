#include "elastic_operator.h"

#include <algorithm>
#include <stdexcept>

#include "spectral_kernel.h"

namespace soil {
namespace {

constexpr int geometry_arrays = 11;

// dN/dx_natural of the trilinear map's shape functions at r.
Eigen::Matrix3d trilinear_jacobian(const SpectralMesh& m, int e, const Eigen::Vector3d& r) {
  static constexpr int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                     {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // J(i, d) = dx_i / dxi_d
  for (int a = 0; a < 8; ++a) {
    const double f[3] = {1 + sign[a][0] * r[0], 1 + sign[a][1] * r[1], 1 + sign[a][2] * r[2]};
    const Eigen::Vector3d dN(0.125 * sign[a][0] * f[1] * f[2], 0.125 * sign[a][1] * f[0] * f[2],
                             0.125 * sign[a][2] * f[0] * f[1]);
    J += m.hex.nodes[m.hex.elements[e][a]] * dN.transpose();
  }
  return J;
}

}  // namespace

ElasticOperator::ElasticOperator(const SpectralMesh& m, const MaterialAt& material) {
  n_ = m.order() + 1, q_ = m.nodes_per_element(), elements_ = m.elements();
  if (!batch_kernel(n_)) throw std::invalid_argument("spectral elements: the order must be 1 to 8");
  element_nodes_ = m.element_nodes;
  batches_ = (elements_ + kernel_lanes - 1) / kernel_lanes;
  // The last batch's spare lanes repeat its last element (computed, never written).
  batch_nodes_.resize(static_cast<std::size_t>(batches_) * kernel_lanes * q_);
  for (int b = 0; b < batches_; ++b)
    for (int l = 0; l < kernel_lanes; ++l) {
      const int e = std::min(b * kernel_lanes + l, elements_ - 1);
      std::copy_n(&element_nodes_[static_cast<std::size_t>(e) * q_], q_,
                  &batch_nodes_[(static_cast<std::size_t>(b) * kernel_lanes + l) * q_]);
    }
  derivative_.resize(n_ * n_);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) derivative_[i * n_ + j] = m.basis.derivative(i, j);
  geometry_.assign(static_cast<std::size_t>(batches_) * kernel_lanes * geometry_arrays * q_, 0.0);
  std::vector<double> scale(static_cast<std::size_t>(batches_) * kernel_lanes * q_, 1.0);
  mass_ = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(m.nodes.size()));
  const auto& x = m.basis.points;
  const auto& w = m.basis.weights;
  for (int e = 0; e < batches_ * kernel_lanes; ++e) {
    const int source = std::min(e, elements_ - 1);
    for (int k = 0; k < n_; ++k)
      for (int j = 0; j < n_; ++j)
        for (int i = 0; i < n_; ++i) {
          const int p = i + n_ * (j + n_ * k);
          const Eigen::Vector3d r(x[i], x[j], x[k]);
          const Eigen::Matrix3d J = trilinear_jacobian(m, source, r);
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
          if (e < elements_)
            mass_.segment<3>(3 * element_nodes_[e * q_ + p]).array() += mat.density * wdet;
        }
  }
  uniform_scale_ = scale.front();
  for (double s : scale)
    if (s != uniform_scale_) {
      scale_ = std::move(scale);
      break;
    }
  // The gather: every node's element points, in element order (a counting sort).
  const int nodes = static_cast<int>(m.nodes.size());
  gather_start_.assign(nodes + 1, 0);
  for (int id : element_nodes_) ++gather_start_[id + 1];
  for (int i = 0; i < nodes; ++i) gather_start_[i + 1] += gather_start_[i];
  gather_points_.resize(element_nodes_.size());
  std::vector<int> fill(gather_start_.begin(), gather_start_.end() - 1);
  for (int p = 0; p < static_cast<int>(element_nodes_.size()); ++p)
    gather_points_[fill[element_nodes_[p]]++] = (p / q_) * 3 * q_ + p % q_;
  element_forces_.resize(static_cast<std::size_t>(batches_) * kernel_lanes * 3 * q_);
}

void ElasticOperator::apply(const double* x, const double* z, double* y, long stride) const {
  const BatchKernel kernel = batch_kernel(n_);
  const double* scale = scale_.empty() ? nullptr : scale_.data();
  const std::size_t batch_geometry = static_cast<std::size_t>(kernel_lanes) * geometry_arrays * q_;
#pragma omp parallel for schedule(static)
  for (int b = 0; b < batches_; ++b)
    kernel({derivative_.data(), &geometry_[b * batch_geometry],
            scale ? scale + static_cast<std::size_t>(b) * kernel_lanes * q_ : nullptr,
            uniform_scale_, &batch_nodes_[static_cast<std::size_t>(b) * kernel_lanes * q_],
            std::min(kernel_lanes, elements_ - b * kernel_lanes), x, z, stride,
            &element_forces_[static_cast<std::size_t>(b) * kernel_lanes * 3 * q_]});
  const int nodes = static_cast<int>(gather_start_.size()) - 1;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nodes; ++i) {
    double sum[3] = {0, 0, 0};
    for (int s = gather_start_[i]; s < gather_start_[i + 1]; ++s) {
      const double* share = &element_forces_[gather_points_[s]];
      sum[0] += share[0], sum[1] += share[q_], sum[2] += share[2 * q_];
    }
    for (int c = 0; c < 3; ++c) y[stride * (3 * i + c)] = sum[c];
  }
}

void ElasticOperator::apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.resize(x.size());
  apply(x.data(), nullptr, y.data(), 1);
}

Eigen::VectorXd ElasticOperator::diagonal() const {
  // K(a c, a c) = sum over the GLL points on the three lines through node a of
  // (lambda + mu) g_c^2 + mu |g|^2 w det J, g = grad N_a there.
  Eigen::VectorXd d = Eigen::VectorXd::Zero(mass_.size());
  const int n = n_, q = q_;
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
          d.segment<3>(3 * element_nodes_[e * q + i + n * (j + n * k)]) += sum;
        }
  }
  return d;
}

double ElasticOperator::operations_per_apply() const {
  // Two sum-factorised passes of 3 components x 3 directions x n^4, and ~60 per point.
  return elements_ * (2.0 * 9 * n_ * q_ + 60.0 * q_);
}

}  // namespace soil
