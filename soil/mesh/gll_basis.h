#pragma once
// The one-dimensional basis of the spectral elements: Lagrange polynomials of degree p on the
// p + 1 Gauss-Lobatto-Legendre (GLL) points of [-1, 1]. Quadrature on the same points makes
// the mass matrix diagonal (the reason explicit spectral elements need no solve), and the
// derivative matrix D(i, j) = l_j'(x_i) drives the sum-factorised stiffness.
#include <Eigen/Dense>
#include <vector>

namespace soil {

struct GllBasis {
  int order = 0;                // p
  std::vector<double> points;   // x_0 = -1 < ... < x_p = 1, symmetric to the last bit
  std::vector<double> weights;  // GLL quadrature weights, summing to 2
  Eigen::MatrixXd derivative;   // (p+1) x (p+1): D(i, j) = l_j'(x_i)

  // l_0(x) ... l_p(x) at any x in [-1, 1] (receivers and loads between the nodes).
  Eigen::VectorXd values_at(double x) const;
};

// Throws std::invalid_argument unless 1 <= order <= 10.
GllBasis make_gll_basis(int order);

}  // namespace soil
