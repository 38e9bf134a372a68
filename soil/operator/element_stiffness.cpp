#include "operator/element_stiffness.h"

namespace soil {

namespace {

// The point's material just inside the cell, as the operator takes it (a point on a layer
// interface takes this cell's layer).
PointMaterial material_inside(const NodalMesh& mesh, int e, const Eigen::Vector3d& r,
                              const MaterialAt& material) {
  return material(mesh.position(e, (1 - 1e-9) * r));
}

}  // namespace

Eigen::MatrixXd element_stiffness(const NodalMesh& mesh, int e, const MaterialAt& material) {
  const int n = mesh.order() + 1, q = mesh.nodes_per_element();
  const auto& x = mesh.basis.points;
  const auto& w = mesh.basis.weights;
  const Eigen::MatrixXd& D = mesh.basis.derivative;  // D(i, m) = l_m'(x_i)
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * q, 3 * q);
  // Only the nodes on the three GLL lines through a point have a gradient there.
  std::vector<int> support;
  std::vector<Eigen::Vector3d> gradient;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d r(x[i], x[j], x[k]);
        const Eigen::Matrix3d J = mesh.jacobian(e, r);
        const Eigen::Matrix3d inverse = J.inverse();  // (k, j): dxi_k / dx_j
        const double wdet = w[i] * w[j] * w[k] * J.determinant();
        const PointMaterial m = material_inside(mesh, e, r, material);
        support.clear(), gradient.clear();
        // Natural gradient of node (a, b, c) at (i, j, k), then the physical one.
        auto add = [&](int a, int b, int c, const Eigen::Vector3d& natural) {
          support.push_back(a + n * (b + n * c));
          gradient.push_back(inverse.transpose() * natural);
        };
        for (int a = 0; a < n; ++a) {
          Eigen::Vector3d g(D(i, a), 0, 0);
          if (a == i) g.y() = D(j, j), g.z() = D(k, k);
          add(a, j, k, g);
        }
        for (int b = 0; b < n; ++b)
          if (b != j) add(i, b, k, Eigen::Vector3d(0, D(j, b), 0));
        for (int c = 0; c < n; ++c)
          if (c != k) add(i, j, c, Eigen::Vector3d(0, 0, D(k, c)));
        const double lambda = wdet * m.lambda, mu = wdet * m.mu;
        for (std::size_t s = 0; s < support.size(); ++s)
          for (std::size_t t = 0; t < support.size(); ++t) {
            const Eigen::Vector3d& ga = gradient[s];
            const Eigen::Vector3d& gb = gradient[t];
            Eigen::Matrix3d block = lambda * ga * gb.transpose() + mu * gb * ga.transpose();
            block.diagonal().array() += mu * ga.dot(gb);
            K.block<3, 3>(3 * support[s], 3 * support[t]) += block;
          }
      }
  return K;
}

Eigen::VectorXd element_point_masses(const NodalMesh& mesh, int e, const MaterialAt& material) {
  const int n = mesh.order() + 1;
  const auto& x = mesh.basis.points;
  const auto& w = mesh.basis.weights;
  Eigen::VectorXd mass(mesh.nodes_per_element());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d r(x[i], x[j], x[k]);
        const double wdet = w[i] * w[j] * w[k] * mesh.jacobian(e, r).determinant();
        mass[i + n * (j + n * k)] = material_inside(mesh, e, r, material).density * wdet;
      }
  return mass;
}

}  // namespace soil
