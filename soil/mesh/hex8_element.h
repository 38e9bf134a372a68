#pragma once
// The trilinear eight-node hexahedron for isotropic linear elasticity: stiffness by 2x2x2
// Gauss integration and a row-sum lumped mass. Nodes in the usual order: the bottom face
// (zeta = -1) counter-clockwise from (-1,-1), then the top face likewise. DOFs node by node
// (ux, uy, uz).
#include <Eigen/Dense>
#include <functional>

namespace soil {

using ElementNodes = Eigen::Matrix<double, 8, 3>;  // node coordinates, one row per node
using ElementMatrix = Eigen::Matrix<double, 24, 24>;

// The isotropic elasticity matrix (Voigt: xx, yy, zz, yz, xz, xy; engineering shear strain).
Eigen::Matrix<double, 6, 6> isotropic_elasticity(double lambda, double mu);

// Material properties at a point, for elements cut by a layer interface: each Gauss point
// takes the material it lies in.
using ElasticityAt = std::function<Eigen::Matrix<double, 6, 6>(const Eigen::Vector3d& point)>;
using DensityAt = std::function<double(const Eigen::Vector3d& point)>;

ElementMatrix hex8_stiffness(const ElementNodes& nodes, const Eigen::Matrix<double, 6, 6>& D);
ElementMatrix hex8_stiffness(const ElementNodes& nodes, const ElasticityAt& D);
Eigen::Matrix<double, 8, 1> hex8_lumped_mass(const ElementNodes& nodes, double density);
Eigen::Matrix<double, 8, 1> hex8_lumped_mass(const ElementNodes& nodes, const DensityAt& density);

// The strain-displacement matrix of shape functions with these gradients (one column per node,
// rows d/dx, d/dy, d/dz): Voigt strains from the DOFs node by node. Nodes may be
// Eigen::Dynamic (the spectral faces' (p+1)^2).
template <int Nodes>
Eigen::Matrix<double, 6, Nodes == Eigen::Dynamic ? Eigen::Dynamic : 3 * Nodes> strain_matrix(
    const Eigen::Matrix<double, 3, Nodes>& grad) {
  const Eigen::Index n = grad.cols();
  Eigen::Matrix<double, 6, Nodes == Eigen::Dynamic ? Eigen::Dynamic : 3 *Nodes>
      B = Eigen::Matrix < double,
      6, Nodes == Eigen::Dynamic ? Eigen::Dynamic : 3 * Nodes > ::Zero(6, 3 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double dx = grad(0, i), dy = grad(1, i), dz = grad(2, i);
    B(0, 3 * i) = dx, B(1, 3 * i + 1) = dy, B(2, 3 * i + 2) = dz;
    B(3, 3 * i + 1) = dz, B(3, 3 * i + 2) = dy;
    B(4, 3 * i) = dz, B(4, 3 * i + 2) = dx;
    B(5, 3 * i) = dy, B(5, 3 * i + 1) = dx;
  }
  return B;
}

// Strain-displacement matrix at natural coordinates (xi, eta, zeta), and det J there.
Eigen::Matrix<double, 6, 24> hex8_strain_matrix(const ElementNodes& nodes, double xi, double eta,
                                                double zeta, double* det_jacobian);

}  // namespace soil
