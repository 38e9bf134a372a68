#include "boundary/infinite_element.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace soil {

FaceMatrix infinite_element_stiffness(const FaceNodes& face, const Eigen::Vector3d& pole,
                                      const ElasticityAt& D) {
  constexpr double corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const double g = 1 / std::sqrt(3.0);
  FaceMatrix K = FaceMatrix::Zero();
  for (double xi : {-g, g})
    for (double eta : {-g, g}) {
      Eigen::Vector4d N, dNxi, dNeta;
      for (int i = 0; i < 4; ++i) {
        const double a = 1 + xi * corner[i][0], b = 1 + eta * corner[i][1];
        N[i] = a * b / 4, dNxi[i] = corner[i][0] * b / 4, dNeta[i] = a * corner[i][1] / 4;
      }
      // w: from the pole to the face point; its derivatives along the face.
      const Eigen::Vector3d w = face.transpose() * N - pole, w_xi = face.transpose() * dNxi,
                            w_eta = face.transpose() * dNeta;
      Eigen::Matrix3d W;  // rows: d w / d xi, d w / d eta, w
      W.row(0) = w_xi, W.row(1) = w_eta, W.row(2) = w;
      const double det_w = W.determinant();
      if (!(det_w > 0))
        throw std::invalid_argument(
            "infinite element: the face is not seen from the pole (or is numbered inward)");
      for (double s : {-g, g}) {
        // With rho = 2 / (1 - s): J = diag(rho, rho, rho^2 / 2) W, det J = rho^4 / 2 det W, and
        // the shape functions' gradients are W^-1 (dN/dxi, dN/deta, -N) / rho^2.
        const double rho = 2 / (1 - s), det_j = std::pow(rho, 4) / 2 * det_w;
        Eigen::Matrix<double, 3, 4> natural;
        natural.row(0) = dNxi.transpose(), natural.row(1) = dNeta.transpose(),
        natural.row(2) = -N.transpose();
        const Eigen::Matrix<double, 3, 4> grad = W.inverse() * natural / (rho * rho);
        const Eigen::Matrix<double, 6, 12> B = strain_matrix<4>(grad);
        K.noalias() += B.transpose() * D(pole + rho * w) * B * det_j;
      }
    }
  return 0.5 * (K + K.transpose());
}

Eigen::SparseMatrix<double> infinite_elements(const HexMesh& mesh, const SoilProfile& site) {
  const ElasticityAt D = [&](const Eigen::Vector3d& p) {
    const Material& m = site.at(p.x(), p.y(), -p.z());
    return isotropic_elasticity(m.lame_lambda(), m.shear_modulus());
  };
  std::vector<Eigen::Triplet<double>> k;
  k.reserve(mesh.border.size() * 144);
  for (const BorderFace& f : mesh.border) {
    // Numbered so that the face's normal points away from the centre.
    std::array<int, 4> n = f.nodes;
    const Eigen::Vector3d a = mesh.nodes[n[2]] - mesh.nodes[n[0]],
                          b = mesh.nodes[n[3]] - mesh.nodes[n[1]],
                          w = mesh.nodes[n[0]] - mesh.centre;
    if (a.cross(b).dot(w) < 0) std::swap(n[1], n[3]);
    FaceNodes x;
    for (int i = 0; i < 4; ++i) x.row(i) = mesh.nodes[n[i]];
    const FaceMatrix K = infinite_element_stiffness(x, mesh.centre, D);
    for (int p = 0; p < 4; ++p)
      for (int q = 0; q < 4; ++q)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            k.emplace_back(3 * n[p] + i, 3 * n[q] + j, K(3 * p + i, 3 * q + j));
  }
  const int dofs = 3 * static_cast<int>(mesh.nodes.size());
  Eigen::SparseMatrix<double> assembled(dofs, dofs);
  assembled.setFromTriplets(k.begin(), k.end());
  return assembled;
}

Eigen::MatrixXd infinite_element_stiffness(const FaceNodes& face, const Eigen::Vector3d& pole,
                                           const ElasticityAt& D, const GllBasis& basis) {
  const int n = basis.order + 1, nodes = n * n;
  const double g = 1 / std::sqrt(3.0);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * nodes, 3 * nodes);
  std::array<Eigen::Vector3d, 4> corners;
  for (int a = 0; a < 4; ++a) corners[a] = face.row(a).transpose();
  for (int qj = 0; qj < n; ++qj)
    for (int qi = 0; qi < n; ++qi) {
      Eigen::Vector3d w_xi, w_eta;
      const Eigen::Vector3d w =
          bilinear_point(corners, basis.points[qi], basis.points[qj], &w_xi, &w_eta) - pole;
      Eigen::Matrix3d W;
      W.row(0) = w_xi, W.row(1) = w_eta, W.row(2) = w;
      const double det_w = W.determinant();
      if (!(det_w > 0))
        throw std::invalid_argument(
            "infinite element: the face is not seen from the pole (or is numbered inward)");
      // At the quadrature node (qi, qj): N_a = delta, dN_a/dxi = D(qi, i) delta(j, qj), ...
      Eigen::MatrixXd natural = Eigen::MatrixXd::Zero(3, nodes);
      for (int m = 0; m < n; ++m) {
        natural(0, m + n * qj) += basis.derivative(qi, m);
        natural(1, qi + n * m) += basis.derivative(qj, m);
      }
      natural(2, qi + n * qj) = -1;
      const Eigen::Matrix3d W_inverse = W.inverse();
      const double weight = basis.weights[qi] * basis.weights[qj];
      for (double s : {-g, g}) {
        const double rho = 2 / (1 - s), det_j = std::pow(rho, 4) / 2 * det_w;
        const Eigen::Matrix<double, 3, Eigen::Dynamic> grad = W_inverse * natural / (rho * rho);
        const Eigen::MatrixXd B = strain_matrix<Eigen::Dynamic>(grad);
        K.noalias() += B.transpose() * D(pole + rho * w) * B * (det_j * weight);
      }
    }
  return 0.5 * (K + K.transpose());
}

Eigen::SparseMatrix<double> infinite_elements(const NodalMesh& mesh, const SoilProfile& site) {
  const ElasticityAt D = [&](const Eigen::Vector3d& p) {
    const Material& m = site.at(p.x(), p.y(), -p.z());
    return isotropic_elasticity(m.lame_lambda(), m.shear_modulus());
  };
  const int n = mesh.order() + 1;
  std::vector<Eigen::Triplet<double>> k;
  for (std::size_t f = 0; f < mesh.hex.border.size(); ++f) {
    // Numbered so that the face's normal points away from the centre: swapping corners 1 and 3
    // swaps the face's coordinates, so node (i, j) becomes (j, i).
    std::array<int, 4> c = mesh.hex.border[f].nodes;
    const Eigen::Vector3d a = mesh.nodes[c[2]] - mesh.nodes[c[0]],
                          b = mesh.nodes[c[3]] - mesh.nodes[c[1]],
                          w = mesh.nodes[c[0]] - mesh.hex.centre;
    const bool swapped = a.cross(b).dot(w) < 0;
    if (swapped) std::swap(c[1], c[3]);
    FaceNodes x;
    for (int i = 0; i < 4; ++i) x.row(i) = mesh.nodes[c[i]];
    const Eigen::MatrixXd K = infinite_element_stiffness(x, mesh.hex.centre, D, mesh.basis);
    std::vector<int> ids(n * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        ids[i + n * j] = mesh.border_nodes[f][swapped ? j + n * i : i + n * j];
    for (int p = 0; p < n * n; ++p)
      for (int q = 0; q < n * n; ++q)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            k.emplace_back(3 * ids[p] + i, 3 * ids[q] + j, K(3 * p + i, 3 * q + j));
  }
  const int dofs = 3 * static_cast<int>(mesh.nodes.size());
  Eigen::SparseMatrix<double> assembled(dofs, dofs);
  assembled.setFromTriplets(k.begin(), k.end());
  return assembled;
}

}  // namespace soil
