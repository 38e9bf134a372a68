#include "mesh/hex8_element.h"

#include <cmath>
#include <stdexcept>

namespace soil {
namespace {

constexpr double corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                 {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

// Shape function values and their derivatives with respect to (xi, eta, zeta).
void shape(double xi, double eta, double zeta, Eigen::Matrix<double, 8, 1>& N,
           Eigen::Matrix<double, 3, 8>& dN) {
  for (int i = 0; i < 8; ++i) {
    const double a = 1 + xi * corner[i][0], b = 1 + eta * corner[i][1], c = 1 + zeta * corner[i][2];
    N[i] = a * b * c / 8;
    dN(0, i) = corner[i][0] * b * c / 8;
    dN(1, i) = a * corner[i][1] * c / 8;
    dN(2, i) = a * b * corner[i][2] / 8;
  }
}

const double gauss = 1 / std::sqrt(3.0);

}  // namespace

Eigen::Matrix<double, 6, 6> isotropic_elasticity(double lambda, double mu) {
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  D.topLeftCorner<3, 3>().setConstant(lambda);
  D.topLeftCorner<3, 3>().diagonal().array() += 2 * mu;
  D.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
  return D;
}

Eigen::Matrix<double, 6, 24> hex8_strain_matrix(const ElementNodes& x, double xi, double eta,
                                                double zeta, double* det_jacobian) {
  Eigen::Matrix<double, 8, 1> N;
  Eigen::Matrix<double, 3, 8> dN;
  shape(xi, eta, zeta, N, dN);
  const Eigen::Matrix3d J = dN * x;  // J(i, j) = d x_j / d natural_i
  const double det = J.determinant();
  if (!(det > 0)) throw std::invalid_argument("hex8: inverted or degenerate element (det J <= 0)");
  if (det_jacobian) *det_jacobian = det;
  const Eigen::Matrix<double, 3, 8> dX = J.inverse() * dN;  // derivatives in x, y, z
  return strain_matrix<8>(dX);
}

ElementMatrix hex8_stiffness(const ElementNodes& nodes, const Eigen::Matrix<double, 6, 6>& D) {
  return hex8_stiffness(nodes, [&](const Eigen::Vector3d&) { return D; });
}

ElementMatrix hex8_stiffness(const ElementNodes& nodes, const ElasticityAt& D) {
  ElementMatrix K = ElementMatrix::Zero();
  Eigen::Matrix<double, 8, 1> N;
  Eigen::Matrix<double, 3, 8> dN;
  for (double xi : {-gauss, gauss})
    for (double eta : {-gauss, gauss})
      for (double zeta : {-gauss, gauss}) {
        double det = 0;
        const Eigen::Matrix<double, 6, 24> B = hex8_strain_matrix(nodes, xi, eta, zeta, &det);
        shape(xi, eta, zeta, N, dN);
        K.noalias() += B.transpose() * D(nodes.transpose() * N) * B * det;
      }
  return K;
}

Eigen::Matrix<double, 8, 1> hex8_lumped_mass(const ElementNodes& nodes, double density) {
  return hex8_lumped_mass(nodes, [&](const Eigen::Vector3d&) { return density; });
}

Eigen::Matrix<double, 8, 1> hex8_lumped_mass(const ElementNodes& nodes, const DensityAt& density) {
  // Row sums of the consistent mass: integral of N_i rho dV, positive for this element.
  Eigen::Matrix<double, 8, 1> m = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Matrix<double, 8, 1> N;
  Eigen::Matrix<double, 3, 8> dN;
  for (double xi : {-gauss, gauss})
    for (double eta : {-gauss, gauss})
      for (double zeta : {-gauss, gauss}) {
        shape(xi, eta, zeta, N, dN);
        m += N * density(nodes.transpose() * N) * (dN * nodes).determinant();
      }
  return m;
}

}  // namespace soil
